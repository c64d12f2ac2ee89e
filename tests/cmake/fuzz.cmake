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

# Compressed input (tools/fuzz.sh gltf_glb:SEEDS): the .glb target seeded with the Draco, meshopt and
# WebP files of corpus-ext, 20 s each. -max_len keeps each set's seeds whole but for the helmets
# (megabytes of textures, which would only slow every run): 2CylinderEngine is 244 KiB as Draco and
# 434 KiB as meshopt. Without corpus-ext, Draco starts from the corpus's two Draco boxes and the
# others are left out.
if(VKPHONG_FUZZ)
  set(seeded_runs draco:262144 meshopt:458752 webp:65536)
  set(left_out_runs)
  foreach(run ${seeded_runs})
    string(REPLACE ":" ";" run "${run}")
    list(GET run 0 seeds)
    list(GET run 1 max_len)
    if(NOT VKPHONG_CORPUS_EXT_DIR AND NOT (seeds STREQUAL "draco" AND VKPHONG_CORPUS_DIR))
      list(APPEND left_out_runs fuzz.run.gltf_glb.${seeds})
      continue()
    endif()
    add_test(NAME fuzz.run.gltf_glb.${seeds}
      COMMAND ${CMAKE_COMMAND} -E env VKPHONG_FUZZ_BUILD=${CMAKE_BINARY_DIR} VKPHONG_FUZZ_NO_BUILD=1
              VKPHONG_CORPUS_DIR=${VKPHONG_CORPUS_DIR} VKPHONG_CORPUS_EXT_DIR=${VKPHONG_CORPUS_EXT_DIR}
              ${CMAKE_SOURCE_DIR}/tools/fuzz.sh gltf_glb:${seeds} 20 -max_len=${max_len} -timeout=10 -seed=1)
    set_tests_properties(fuzz.run.gltf_glb.${seeds} PROPERTIES TIMEOUT 120)
  endforeach()
  if(left_out_runs)
    string(JOIN ", " left_out_runs ${left_out_runs})
    message(NOTICE "No corpus-ext (compressed glTF beside the corpus), so these seeded fuzz runs are left out: "
                   "${left_out_runs}")
  endif()
endif()
