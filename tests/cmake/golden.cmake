# Golden images: one test golden.NAME per tests/scenes/NAME.json, rendered with --validation and
# compared with tests/golden/NAME.png (or, for cross-checks, with the golden the descriptor names
# in compare_with; "expect": "differ" ones prove the thresholds catch a real change). The work is
# done by tests/tools/golden_check.cmake, which tools/update-goldens.sh shares.
set(GOLDEN_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/tools/golden_check.cmake)
set(GOLDEN_WORK ${CMAKE_CURRENT_BINARY_DIR}/golden)
file(GLOB GOLDEN_DESCRIPTORS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.json)

# golden_test(TEST_NAME DESCRIPTOR MODE): a descriptor whose model is a corpus model
# ("../shared/corpus/...") is left out when there is no corpus.
function(golden_test test_name descriptor mode)
  file(READ ${descriptor} json)
  string(JSON model ERROR_VARIABLE no_model GET "${json}" model)
  if(NOT no_model AND model MATCHES "^\\.\\./shared/corpus/")
    vkphong_needs_corpus(${test_name})
    if(NOT VKPHONG_CORPUS_DIR)
      return()
    endif()
  endif()
  add_test(NAME ${test_name}
           COMMAND ${CMAKE_COMMAND} -DVKPHONG_EXE=${VKPHONG_EXE} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                   -DCORPUS_DIR=${VKPHONG_CORPUS_DIR} -DDESCRIPTOR=${descriptor}
                   -DWORK_DIR=${GOLDEN_WORK}/${mode} -DMODE=${mode} -P ${GOLDEN_CHECK})
  # Each case is under a second on lavapipe; the margin is for loaded CI machines.
  set_tests_properties(${test_name} PROPERTIES TIMEOUT 120 LABELS golden)
endfunction()

foreach(descriptor ${GOLDEN_DESCRIPTORS})
  get_filename_component(name ${descriptor} NAME_WE)
  golden_test(golden.${name} ${descriptor} check)
endforeach()

# Rendering is deterministic on one Mesa build: the same scene twice gives the same bytes. The
# built-in scene (all three light kinds, three maps) and DamagedHelmet (JPEG textures, mips,
# generated tangents) cover most of the renderer.
foreach(name default_t3 damaged_helmet)
  golden_test(golden.deterministic.${name} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/${name}.json repeat)
endforeach()
