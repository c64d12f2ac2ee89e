# Golden images: one test golden.NAME per tests/scenes/NAME.json, rendered with --validation and
# compared with tests/golden/NAME.png (or, for cross-checks, with the golden the descriptor names
# in compare_with; "expect": "differ" ones prove the thresholds catch a real change). The work is
# done by tests/tools/golden_check.cmake, which tools/update-goldens.sh shares.
set(GOLDEN_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/tools/golden_check.cmake)
set(GOLDEN_WORK ${CMAKE_CURRENT_BINARY_DIR}/golden)
file(GLOB GOLDEN_DESCRIPTORS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.json)

# golden_test(TEST_NAME DESCRIPTOR MODE [DRIVER]): a descriptor whose model is a corpus model
# ("../shared/corpus/...") is left out when there is no corpus. With DRIVER (not lavapipe, whose
# renders the goldens are) the test is DRIVER.TEST_NAME, renders on that driver and is held to the
# case's cross-driver bound.
function(golden_test test_name descriptor mode)
  set(driver_args)
  set(work_dir ${GOLDEN_WORK}/${mode})
  if(ARGC GREATER 3)
    set(test_name ${ARGV3}.${test_name})
    set(driver_args -DCROSS_DRIVER=ON)
    set(work_dir ${GOLDEN_WORK}/${ARGV3}/${mode})
  endif()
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
                   -DWORK_DIR=${work_dir} -DMODE=${mode} ${driver_args} -P ${GOLDEN_CHECK})
  # Each case is under a second on lavapipe; the margin is for loaded CI machines.
  set_tests_properties(${test_name} PROPERTIES TIMEOUT 120 LABELS golden)
  if(ARGC GREATER 3)
    vkphong_on_driver(${ARGV3} ${test_name})
  elseif(EXISTS ${VKPHONG_ICD_lavapipe})
    # The goldens are lavapipe's: a machine with a GPU driver beside it still checks lavapipe.
    set_tests_properties(${test_name} PROPERTIES LABELS "golden;driver.lavapipe"
                         ENVIRONMENT VK_ICD_FILENAMES=${VKPHONG_ICD_lavapipe})
  endif()
endfunction()

foreach(descriptor ${GOLDEN_DESCRIPTORS})
  get_filename_component(name ${descriptor} NAME_WE)
  golden_test(golden.${name} ${descriptor} check)
  foreach(driver ${VKPHONG_TWIN_DRIVERS})
    golden_test(golden.${name} ${descriptor} check ${driver})
  endforeach()
endforeach()

# Rendering is deterministic on one driver build: the same scene twice gives the same bytes. The
# built-in scene (all three light kinds, three maps) and DamagedHelmet (JPEG textures, mips,
# generated tangents) cover most of the renderer.
foreach(name default_t3 damaged_helmet)
  golden_test(golden.deterministic.${name} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/${name}.json repeat)
  foreach(driver ${VKPHONG_TWIN_DRIVERS})
    golden_test(golden.deterministic.${name} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/${name}.json repeat ${driver})
  endforeach()
endforeach()
