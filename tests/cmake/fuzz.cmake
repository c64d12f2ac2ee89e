# Fuzz regressions. Every file under tests/fuzz-regressions/<target>/ once crashed or hung its fuzz
# target; each target's replay executable (the fuzz source with a plain main(), so it builds with
# GCC too) feeds them all through the same code path and must return normally. The findings kept
# beside the corpus (../shared/fuzz-findings/<target>_*, inputs made from third-party models) are
# replayed too where they exist. With VKPHONG_FUZZ=ON (clang), a bounded libFuzzer run per target
# is added as well.
include(${CMAKE_SOURCE_DIR}/fuzz/targets.cmake)
set(fuzz_findings_dir "")
if(VKPHONG_CORPUS_DIR AND IS_DIRECTORY ${VKPHONG_CORPUS_DIR}/../fuzz-findings)
  get_filename_component(fuzz_findings_dir ${VKPHONG_CORPUS_DIR}/../fuzz-findings ABSOLUTE)
else()
  message(NOTICE "No fuzz-findings folder beside the corpus, so fuzz.replay.* replays tests/fuzz-regressions only")
endif()
# How many inputs each target's deterministic run feeds (tools/fuzz.sh check): 10 to 20 s each on
# CI's 2-core machine with the other core busy, measured with the fuzz build.
set(VKPHONG_FUZZ_RUNS_gltf_glb 5000)
set(VKPHONG_FUZZ_RUNS_gltf_json 5000)
set(VKPHONG_FUZZ_RUNS_scene_file 60000)
set(VKPHONG_FUZZ_RUNS_png 5000)
set(VKPHONG_FUZZ_RUNS_obj 4000)
set(VKPHONG_FUZZ_RUNS_texture 5000)
set(VKPHONG_FUZZ_RUNS_output_pattern 100000)
set(VKPHONG_FUZZ_RUNS_folder_diff 1500)
set(VKPHONG_FUZZ_RUNS_batch_file 40000)
set(VKPHONG_FUZZ_RUNS_hdr 5000)
foreach(target ${VKPHONG_FUZZ_TARGETS})
  vkphong_fuzz_executable(fuzz_replay_${target} ${target} ${VKPHONG_FUZZ_DIR}/replay_main.cpp)
  set(findings)
  if(fuzz_findings_dir)
    file(GLOB findings ${fuzz_findings_dir}/${target}_*)
  endif()
  add_test(NAME fuzz.replay.${target}
    COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz-regressions/${target} ${findings})
  set_tests_properties(fuzz.replay.${target} PROPERTIES TIMEOUT 120 LABELS fuzz)
  if(VKPHONG_FUZZ)
    # tools/fuzz.sh knows each target's seeds (the glTF targets' come from the corpus when this
    # build has one); it runs the fuzzer already built in this tree. `check` is deterministic (a
    # fixed seed, a fixed number of inputs, a fresh corpus), so the suite fails on a regression,
    # never on what a time-bounded run happened to reach; exploring is tools/fuzz.sh's other mode.
    add_test(NAME fuzz.run.${target}
      COMMAND ${CMAKE_COMMAND} -E env VKPHONG_FUZZ_BUILD=${CMAKE_BINARY_DIR} VKPHONG_FUZZ_NO_BUILD=1
              VKPHONG_CORPUS_DIR=${VKPHONG_CORPUS_DIR}
              ${CMAKE_SOURCE_DIR}/tools/fuzz.sh check ${target} ${VKPHONG_FUZZ_RUNS_${target}}
              -max_len=65536 -timeout=10)
    set_tests_properties(fuzz.run.${target} PROPERTIES TIMEOUT 180 LABELS fuzz)
  endif()
endforeach()

# Compressed input (tools/fuzz.sh gltf_glb:SEEDS): the .glb target seeded with the Draco, meshopt and
# WebP files of corpus-ext, 10 to 20 s each. -max_len keeps each set's seeds whole but for the helmets
# (megabytes of textures, which would only slow every run): 2CylinderEngine is 244 KiB as Draco and
# 434 KiB as meshopt. Without corpus-ext, Draco starts from the corpus's two Draco boxes and the
# others are left out.
if(VKPHONG_FUZZ)
  set(seeded_runs draco:262144:2000 meshopt:458752:4000 webp:65536:4000)
  set(left_out_runs)
  foreach(run ${seeded_runs})
    string(REPLACE ":" ";" run "${run}")
    list(GET run 0 seeds)
    list(GET run 1 max_len)
    list(GET run 2 runs)
    if(NOT VKPHONG_CORPUS_EXT_DIR AND NOT (seeds STREQUAL "draco" AND VKPHONG_CORPUS_DIR))
      list(APPEND left_out_runs fuzz.run.gltf_glb.${seeds})
      continue()
    endif()
    add_test(NAME fuzz.run.gltf_glb.${seeds}
      COMMAND ${CMAKE_COMMAND} -E env VKPHONG_FUZZ_BUILD=${CMAKE_BINARY_DIR} VKPHONG_FUZZ_NO_BUILD=1
              VKPHONG_CORPUS_DIR=${VKPHONG_CORPUS_DIR} VKPHONG_CORPUS_EXT_DIR=${VKPHONG_CORPUS_EXT_DIR}
              ${CMAKE_SOURCE_DIR}/tools/fuzz.sh check gltf_glb:${seeds} ${runs} -max_len=${max_len} -timeout=10)
    set_tests_properties(fuzz.run.gltf_glb.${seeds} PROPERTIES TIMEOUT 180 LABELS fuzz)
  endforeach()
  if(left_out_runs)
    string(JOIN ", " left_out_runs ${left_out_runs})
    message(NOTICE "No corpus-ext (compressed glTF beside the corpus), so these seeded fuzz runs are left out: "
                   "${left_out_runs}")
  endif()
endif()
