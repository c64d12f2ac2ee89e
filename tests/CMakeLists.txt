find_package(GTest REQUIRED)
include(GoogleTest)

# LeakSanitizer in a process that loads a Vulkan driver (sanitizer builds): lavapipe and the
# validation layer are preloaded, so that the loader's dlclose at vkDestroyInstance does not turn
# their one-time allocations into "<unknown module>" leaks; tests/sanitizers/lsan.supp says why
# each remaining suppression is the driver's, not ours.
set(VKPHONG_LSAN_VULKAN_ENVIRONMENT
  "LD_PRELOAD=/usr/lib/x86_64-linux-gnu/libvulkan_lvp.so /usr/lib/x86_64-linux-gnu/libVkLayer_khronos_validation.so"
  "ASAN_OPTIONS=detect_leaks=1:verify_asan_link_order=0"
  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan.supp")

# Unit tests: one GoogleTest executable per layer (tests/unit/<layer>/*.cpp), each TEST a CTest
# test. Layers link only what they test, so scene tests need no Vulkan.
function(vkphong_unit_tests layer)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${layer}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${layer}_tests ${sources})
  target_link_libraries(${layer}_tests PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${layer}_tests PRIVATE
    VKPHONG_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
    VKPHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set(environment VKPHONG_VALIDATION=1)
  # In sanitizer builds every layer's tests check for leaks; those that load a Vulkan driver
  # with the driver preloaded (above).
  if(VKPHONG_SANITIZE AND layer MATCHES "^(scene|image|interface)$")
    list(APPEND environment ASAN_OPTIONS=detect_leaks=1)
  elseif(VKPHONG_SANITIZE AND layer MATCHES "^(vk|render)$")
    list(APPEND environment ${VKPHONG_LSAN_VULKAN_ENVIRONMENT})
  endif()
  gtest_discover_tests(${layer}_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "${layer}."
    PROPERTIES ENVIRONMENT "${environment}")
endfunction()
vkphong_unit_tests(interface vkphong_scene)
if(TARGET interface_tests)
  target_compile_definitions(interface_tests PRIVATE VKPHONG_GLSLANG="${GLSLANG_VALIDATOR}")
endif()
vkphong_unit_tests(scene vkphong_scene)
vkphong_unit_tests(image vkphong_image)
vkphong_unit_tests(vk vkphong_vk)
vkphong_unit_tests(render vkphong_render)
vkphong_unit_tests(app vkphong_app)

# Command-line and end-to-end tests: each feature keeps its own tests/cmake/*.cmake.
set(VKPHONG_EXE $<TARGET_FILE:vkphong>)
set(VKPHONG_SHARED ${CMAKE_SOURCE_DIR}/../shared)
# Runs a command and checks its exit code and stderr; usage in the script's header.
set(VKPHONG_EXPECT_FAILURE ${CMAKE_CURRENT_SOURCE_DIR}/tools/expect_failure.cmake)
file(GLOB FEATURE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/*.cmake)
foreach(f ${FEATURE_TESTS})
  include(${f})
endforeach()
