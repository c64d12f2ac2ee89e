# Fuzz regressions (issue 8). Every file under tests/fuzz-regressions/<target>/ once crashed or hung
# its fuzz target; each target's replay executable (the fuzz source with a plain main(), so it
# builds with GCC too) feeds them all through the same code path and must return normally. With
# VKPHONG_FUZZ=ON (clang), a short bounded libFuzzer run per target is added as well.
include(${CMAKE_SOURCE_DIR}/fuzz/targets.cmake)
foreach(target ${VKPHONG_FUZZ_TARGETS})
  vkphong_fuzz_executable(fuzz_replay_${target} ${target} ${VKPHONG_FUZZ_DIR}/replay_main.cpp)
  add_test(NAME fuzz.replay.${target}
    COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz-regressions/${target})
  set_tests_properties(fuzz.replay.${target} PROPERTIES TIMEOUT 120)
  if(VKPHONG_FUZZ)
    # tools/fuzz.sh knows each target's seeds (the glTF targets' come from the corpus when this
    # build has one); it runs the fuzzer already built in this tree.
    # A fixed -seed makes the CI run explore the same inputs each time: a landing fails on a real
    # regression, not on the luck of the draw (longer runs outside CI use random seeds).
    add_test(NAME fuzz.run.${target}
      COMMAND ${CMAKE_COMMAND} -E env VKPHONG_FUZZ_BUILD=${CMAKE_BINARY_DIR} VKPHONG_FUZZ_NO_BUILD=1
              VKPHONG_CORPUS_DIR=${VKPHONG_CORPUS_DIR}
              ${CMAKE_SOURCE_DIR}/tools/fuzz.sh ${target} 20 -max_len=65536 -timeout=10 -seed=1)
    set_tests_properties(fuzz.run.${target} PROPERTIES TIMEOUT 120)
  endif()
endforeach()
