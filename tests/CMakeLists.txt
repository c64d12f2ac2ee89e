find_package(GTest REQUIRED)
include(GoogleTest)
include(${CMAKE_CURRENT_SOURCE_DIR}/tools/validation_messages.cmake)

# Third-party test models (the corpus: MANIFEST.tsv and the models it lists) are not part of the
# repository. The tests that read them are added only when this names a corpus folder; without
# one, configure says in one line which tests are left out, and the rest of the suite stands alone.
set(default_corpus "")
if(EXISTS ${CMAKE_SOURCE_DIR}/../shared/corpus/MANIFEST.tsv)
  get_filename_component(default_corpus ${CMAKE_SOURCE_DIR}/../shared/corpus ABSOLUTE)
endif()
set(VKPHONG_CORPUS_DIR "${default_corpus}" CACHE PATH
    "Folder of the third-party test models (MANIFEST.tsv); empty: leave out the tests that need them")
if(VKPHONG_CORPUS_DIR AND NOT EXISTS ${VKPHONG_CORPUS_DIR}/MANIFEST.tsv)
  message(FATAL_ERROR "VKPHONG_CORPUS_DIR=${VKPHONG_CORPUS_DIR} has no MANIFEST.tsv; "
                      "name a corpus folder, or set it empty to leave out the tests that need one")
endif()
# CI runs everything: with this on (or VKPHONG_REQUIRE_CORPUS=1 in the environment of the first
# configure) a missing corpus is an error instead of a shorter suite.
option(VKPHONG_REQUIRE_CORPUS "Fail to configure when there is no test corpus" "$ENV{VKPHONG_REQUIRE_CORPUS}")
if(VKPHONG_REQUIRE_CORPUS AND NOT VKPHONG_CORPUS_DIR)
  message(FATAL_ERROR "VKPHONG_REQUIRE_CORPUS is on but VKPHONG_CORPUS_DIR is empty "
                      "(and ${CMAKE_SOURCE_DIR}/../shared/corpus has no MANIFEST.tsv)")
endif()
# corpus-ext (compressed glTF made from corpus models) sits beside the corpus; empty without it.
set(VKPHONG_CORPUS_EXT_DIR "")
if(VKPHONG_CORPUS_DIR AND EXISTS ${VKPHONG_CORPUS_DIR}/../corpus-ext/MANIFEST.tsv)
  get_filename_component(VKPHONG_CORPUS_EXT_DIR ${VKPHONG_CORPUS_DIR}/../corpus-ext ABSOLUTE)
endif()
# vkphong_left_out(NAME...): tests that need the corpus and are not added without one.
function(vkphong_left_out)
  set_property(GLOBAL APPEND PROPERTY VKPHONG_LEFT_OUT_TESTS ${ARGN})
endfunction()
# vkphong_needs_corpus(NAME...): command-line tests (names, or globs with *) that read the corpus:
# labelled `corpus` with one, left out (vkphong_left_out) without.
function(vkphong_needs_corpus)
  if(VKPHONG_CORPUS_DIR)
    set_property(GLOBAL APPEND PROPERTY VKPHONG_CORPUS_TESTS ${ARGN})
  else()
    vkphong_left_out(${ARGN})
  endif()
endfunction()

# LeakSanitizer in a process that loads a Vulkan driver (sanitizer builds): lavapipe and the
# validation layer are preloaded, so that the loader's dlclose at vkDestroyInstance does not turn
# their one-time allocations into "<unknown module>" leaks; tests/sanitizers/lsan.supp says why
# each remaining suppression is the driver's, not ours. The loader comes first: with the layer
# (which exports vkGetInstanceProcAddr too) preloaded before it, GLFW takes the layer for the loader
# and finds no Vulkan.
set(VKPHONG_LSAN_VULKAN_ENVIRONMENT
  "LD_PRELOAD=/usr/lib/x86_64-linux-gnu/libvulkan.so.1 /usr/lib/x86_64-linux-gnu/libvulkan_lvp.so /usr/lib/x86_64-linux-gnu/libVkLayer_khronos_validation.so"
  "ASAN_OPTIONS=detect_leaks=1:verify_asan_link_order=0"
  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan.supp")

# The Vulkan drivers the rendering tests run on (docs/drivers.md), each chosen by pointing the
# loader's VK_ICD_FILENAMES at its ICD file. lavapipe renders the goldens and runs the whole suite;
# each other driver runs a twin of every test that renders, presents or validates on the GPU side
# (docs/drivers.md lists them), named DRIVER.TEST and labelled driver.DRIVER. "auto": every driver whose ICD file is installed.
set(VKPHONG_ICD_lavapipe /usr/share/vulkan/icd.d/lvp_icd.${CMAKE_SYSTEM_PROCESSOR}.json)
set(VKPHONG_ICD_swiftshader /usr/lib/chromium/vk_swiftshader_icd.json) # Debian's chromium package
set(VKPHONG_TEST_DRIVERS auto CACHE STRING "Vulkan drivers to test on: auto, or a list of lavapipe and swiftshader")
set(test_drivers ${VKPHONG_TEST_DRIVERS})
if(test_drivers STREQUAL "auto")
  set(test_drivers)
  foreach(driver lavapipe swiftshader)
    if(EXISTS ${VKPHONG_ICD_${driver}})
      list(APPEND test_drivers ${driver})
    endif()
  endforeach()
endif()
set(VKPHONG_TWIN_DRIVERS ${test_drivers})
list(REMOVE_ITEM VKPHONG_TWIN_DRIVERS lavapipe)
if(VKPHONG_SANITIZE AND VKPHONG_TWIN_DRIVERS)
  # The leak suppressions and preloads are lavapipe's, and the other drivers are not built with
  # the sanitizers: the sanitizer pass runs on lavapipe, the Release pass on every driver.
  set(VKPHONG_TWIN_DRIVERS)
endif()
foreach(driver ${VKPHONG_TWIN_DRIVERS})
  if(NOT DEFINED VKPHONG_ICD_${driver} OR NOT EXISTS ${VKPHONG_ICD_${driver}})
    message(FATAL_ERROR "VKPHONG_TEST_DRIVERS names ${driver}, whose ICD file ${VKPHONG_ICD_${driver}} is not installed")
  endif()
endforeach()

# vkphong_on_driver(DRIVER TEST...): with a DRIVER (not "", which is lavapipe's default run) the
# tests run with the loader pointed at it and carry its label, driver.DRIVER.
function(vkphong_on_driver driver)
  if(driver)
    set_tests_properties(${ARGN} PROPERTIES LABELS driver.${driver} ENVIRONMENT VK_ICD_FILENAMES=${VKPHONG_ICD_${driver}})
  endif()
endfunction()

# Unit tests: one GoogleTest executable per layer (tests/unit/<layer>/, subfolders as in src/<layer>/),
# each TEST a CTest test. Layers link only what they test, so scene tests need no Vulkan.
function(vkphong_unit_tests layer)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${layer}/*.cpp)
  # test_corpus*.cpp files test the corpus and nothing else; single tests elsewhere that need it
  # are compiled only where VKPHONG_CORPUS_DIR is defined.
  if(NOT VKPHONG_CORPUS_DIR)
    foreach(source ${sources})
      if(source MATCHES "/test_corpus[^/]*\\.cpp$")
        list(REMOVE_ITEM sources ${source})
        file(RELATIVE_PATH file ${CMAKE_SOURCE_DIR} ${source})
        vkphong_left_out(${file})
      endif()
    endforeach()
  endif()
  if(NOT sources)
    return()
  endif()
  add_library(${layer}_test_objects OBJECT ${sources})
  target_link_libraries(${layer}_test_objects PUBLIC ${ARGN} GTest::gtest)
  target_compile_definitions(${layer}_test_objects PRIVATE VKPHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(VKPHONG_CORPUS_DIR)
    target_compile_definitions(${layer}_test_objects PRIVATE VKPHONG_CORPUS_DIR="${VKPHONG_CORPUS_DIR}")
  endif()
  add_executable(${layer}_tests)
  target_link_libraries(${layer}_tests PRIVATE ${layer}_test_objects GTest::gtest_main)
  # In sanitizer builds every layer's tests but app's check for leaks; those that load a Vulkan
  # driver with the driver preloaded (above). gtest_discover_tests hands its PROPERTIES on as one
  # flat list, so an ENVIRONMENT of more than one variable would lose all but the first: the
  # variables are set by running each test through `cmake -E env` instead.
  if(VKPHONG_SANITIZE AND layer MATCHES "^(base|scene|image|interface)$")
    set_target_properties(${layer}_tests PROPERTIES
      CROSSCOMPILING_EMULATOR "${CMAKE_COMMAND};-E;env;ASAN_OPTIONS=detect_leaks=1")
  elseif(VKPHONG_SANITIZE AND layer MATCHES "^(vk|render)$")
    set_target_properties(${layer}_tests PROPERTIES
      CROSSCOMPILING_EMULATOR "${CMAKE_COMMAND};-E;env;${VKPHONG_LSAN_VULKAN_ENVIRONMENT}")
  endif()
  # The tests count validation messages in-process and expect none; a message line in the output
  # fails the test as well, which also catches the kinds the counter leaves out.
  gtest_discover_tests(${layer}_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "${layer}."
    PROPERTIES LABELS unit ENVIRONMENT VKPHONG_VALIDATION=1
               FAIL_REGULAR_EXPRESSION "${VKPHONG_VALIDATION_MESSAGE_REGEX}")
  # The layers that reach a Vulkan device once more per other driver: the same objects linked into
  # DRIVER's own executable, whose tests run with the loader pointed at that driver.
  if(layer MATCHES "^(vk|render|app)$")
    foreach(driver ${VKPHONG_TWIN_DRIVERS})
      add_executable(${layer}_tests_${driver})
      target_link_libraries(${layer}_tests_${driver} PRIVATE ${layer}_test_objects GTest::gtest_main)
      set_target_properties(${layer}_tests_${driver} PROPERTIES
        CROSSCOMPILING_EMULATOR "${CMAKE_COMMAND};-E;env;VK_ICD_FILENAMES=${VKPHONG_ICD_${driver}}")
      gtest_discover_tests(${layer}_tests_${driver} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${driver}.${layer}."
        PROPERTIES LABELS driver.${driver} ENVIRONMENT VKPHONG_VALIDATION=1
                   FAIL_REGULAR_EXPRESSION "${VKPHONG_VALIDATION_MESSAGE_REGEX}")
    endforeach()
  endif()
endfunction()
vkphong_unit_tests(interface vkphong_scene)
if(TARGET interface_test_objects)
  target_compile_definitions(interface_test_objects PRIVATE VKPHONG_GLSLANG="${GLSLANG_VALIDATOR}")
endif()
vkphong_unit_tests(scene vkphong_scene)
# The compressed-glTF tests make their files with the codecs' encoders (and PNGs with image's writer).
target_link_libraries(scene_test_objects PUBLIC vkphong_image meshoptimizer::meshoptimizer PkgConfig::WEBP)
if(NOT VKPHONG_CORPUS_DIR)
  vkphong_left_out(scene.Tangents.AgreeWithSuppliedOnCorpusModels) # under #ifdef VKPHONG_CORPUS_DIR
endif()
vkphong_unit_tests(base vkphong_base)
vkphong_unit_tests(image vkphong_image)
# The texture-codec tests make their JPEGs with libjpeg-turbo's encoder.
target_link_libraries(image_test_objects PUBLIC PkgConfig::TURBOJPEG)
vkphong_unit_tests(vk vkphong_vk)
vkphong_unit_tests(render vkphong_render)
# The lighting quad is written as glTF (nlohmann's JSON) with PNG textures (image's writer).
target_link_libraries(render_test_objects PUBLIC vkphong_image nlohmann_json::nlohmann_json)
vkphong_unit_tests(app vkphong_app)
target_link_libraries(app_test_objects PUBLIC PkgConfig::IMGUI) # the panel's clear planning reads ImGui draw lists

# add_test, as CMake's, that also keeps each test's arguments (bracket-quoted, so they come back
# exactly) for vkphong_twin: CTest cannot read a test's command back. Only the NAME form.
function(add_test)
  if(NOT ARGV0 STREQUAL "NAME")
    message(FATAL_ERROR "add_test: use the add_test(NAME name COMMAND ...) form")
  endif()
  set(arguments "")
  math(EXPR last "${ARGC} - 1")
  foreach(i RANGE 2 ${last})
    string(APPEND arguments " [==[${ARGV${i}}]==]")
  endforeach()
  set_property(GLOBAL PROPERTY VKPHONG_TEST_ARGUMENTS_${ARGV1} "${arguments}")
  cmake_language(EVAL CODE "_add_test(NAME [==[${ARGV1}]==]${arguments})")
endfunction()

# vkphong_twin(TEST...): each command-line TEST (one that draws, presents or validates) again on
# every other driver as DRIVER.TEST: the same command and properties, the loader pointed at the
# driver, labelled driver.DRIVER. A twin runs after its test, since the two share output paths.
# Call it after the tests' own set_tests_properties.
function(vkphong_twin)
  foreach(test ${ARGN})
    get_property(arguments GLOBAL PROPERTY VKPHONG_TEST_ARGUMENTS_${test})
    if(NOT arguments)
      message(FATAL_ERROR "vkphong_twin: no test ${test}")
    endif()
    foreach(driver ${VKPHONG_TWIN_DRIVERS})
      set(twin ${driver}.${test})
      cmake_language(EVAL CODE "_add_test(NAME [==[${twin}]==]${arguments})")
      foreach(property ENVIRONMENT RESOURCE_LOCK TIMEOUT PASS_REGULAR_EXPRESSION WILL_FAIL SKIP_RETURN_CODE
                       DISABLED FIXTURES_REQUIRED)
        get_test_property(${test} ${property} value)
        if(NOT value STREQUAL "NOTFOUND")
          set_property(TEST ${twin} PROPERTY ${property} "${value}")
        endif()
      endforeach()
      set_property(TEST ${twin} APPEND PROPERTY ENVIRONMENT VK_ICD_FILENAMES=${VKPHONG_ICD_${driver}})
      set_property(TEST ${twin} PROPERTY DEPENDS ${test})
      set_property(TEST ${twin} PROPERTY LABELS driver.${driver})
    endforeach()
  endforeach()
endfunction()

# Command-line and end-to-end tests: each feature keeps its own tests/cmake/*.cmake.
set(VKPHONG_EXE $<TARGET_FILE:vkphong>)
# Runs a command and checks its exit code, its stdout and stderr, and the files it writes; usage in
# the script's header. Every command-line test that looks at output goes through it.
set(VKPHONG_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/tools/expect_run.cmake)
file(GLOB FEATURE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/*.cmake)
foreach(f ${FEATURE_TESTS})
  include(${f})
endforeach()

# Whatever a test runs, a validation message in its output fails it (the scripts under tools/
# check the output of the runs they make themselves, which CTest does not see).
get_property(command_line_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${command_line_tests} PROPERTIES FAIL_REGULAR_EXPRESSION "${VKPHONG_VALIDATION_MESSAGE_REGEX}")

# CTest labels, one kind each (`ctest -L unit`, `tools/test.sh --quick`): unit (GoogleTest), golden,
# fuzz, corpus_ext and corpus (reading ../shared's models), slow (the fault-injection sweeps, the
# soaks and the memory peaks of large inputs), slurm (the runs on a local Slurm cluster,
# tests/cmake/slurm.cmake) and cli for every other command-line, viewer and tool test.
get_property(corpus_tests GLOBAL PROPERTY VKPHONG_CORPUS_TESTS)
set(corpus_regex "")
foreach(pattern ${corpus_tests})
  string(REPLACE "." "[.]" pattern "${pattern}")
  string(REPLACE "*" ".*" pattern "${pattern}")
  list(APPEND corpus_regex "^${pattern}$")
endforeach()
string(JOIN "|" corpus_regex ${corpus_regex})
foreach(test ${command_line_tests})
  get_test_property(${test} LABELS labels)
  if(test MATCHES "^(fault_injection|soak)[.]")
    set_property(TEST ${test} APPEND PROPERTY LABELS slow)
  elseif(corpus_regex AND test MATCHES "${corpus_regex}")
    set_property(TEST ${test} APPEND PROPERTY LABELS corpus)
  elseif(NOT labels)
    set_property(TEST ${test} APPEND PROPERTY LABELS cli)
  endif()
endforeach()

get_property(left_out GLOBAL PROPERTY VKPHONG_LEFT_OUT_TESTS)
if(left_out)
  list(LENGTH left_out count)
  string(JOIN ", " left_out ${left_out})
  # NOTICE (stderr), not STATUS: tools/setup.sh and tools/test.sh keep configure's stdout quiet.
  message(NOTICE "No test corpus (VKPHONG_CORPUS_DIR is empty; it defaults to ../shared/corpus where that "
                 "exists), so these ${count} that read its third-party models are left out: ${left_out}")
endif()
