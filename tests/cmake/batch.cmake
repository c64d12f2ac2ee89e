# `vkphong batch`, sharding and `render -o -`. Job files are in tests/data/batch/.
find_package(Python3 COMPONENTS Interpreter)
set(BATCH_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data/batch)
set(BATCH_OUT ${CMAKE_CURRENT_BINARY_DIR}/batch)
file(MAKE_DIRECTORY ${BATCH_OUT})

# On each driver (DRIVER.batch.matches_render for the others), its batch against its render.
foreach(driver "" ${VKPHONG_TWIN_DRIVERS})
  set(prefix "")
  if(driver)
    set(prefix ${driver}.)
  endif()
  add_test(NAME ${prefix}batch.matches_render
           COMMAND ${CMAKE_COMMAND} -DVKPHONG_EXE=${VKPHONG_EXE} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                   -DWORK_DIR=${BATCH_OUT}/${prefix}matches -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/batch_matches_render.cmake)
  add_test(NAME ${prefix}batch.shards_union
           COMMAND ${CMAKE_COMMAND} -DVKPHONG_EXE=${VKPHONG_EXE} -DMODE=batch -DJOBS=${BATCH_DATA}/jobs.json
                   -DWORK_DIR=${BATCH_OUT}/${prefix}shards -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/shard_union.cmake)
  add_test(NAME ${prefix}render.frame_shards_union
           COMMAND ${CMAKE_COMMAND} -DVKPHONG_EXE=${VKPHONG_EXE} -DMODE=frames
                   -DWORK_DIR=${BATCH_OUT}/${prefix}frame_shards -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/shard_union.cmake)
  set_tests_properties(${prefix}batch.matches_render ${prefix}batch.shards_union ${prefix}render.frame_shards_union
                       PROPERTIES PASS_REGULAR_EXPRESSION "PASS: ")
  vkphong_on_driver("${driver}" ${prefix}batch.matches_render ${prefix}batch.shards_union
                    ${prefix}render.frame_shards_union)
endforeach()

# --json's timings per job and in total: counts that add up, nothing drawn on a full --resume.
add_test(NAME batch.json_timings
         COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DJOBS=${BATCH_DATA}/jobs.json -DOUT=${BATCH_OUT}/timings
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/batch_timings_check.cmake)

# A job that fails is reported and the others still run; --fail-fast skips the rest.
add_test(NAME batch.failed_job_others_run
         COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2
                 "-DEXPECT_STDERR_LINE=error: job 1: missing.gltf: cannot open the file"
                 "-DEXPECT_STDOUT=^job 0: ok [0-9.]+ s ${BATCH_OUT}/first.png\njob 1: failed [0-9.]+ s ${BATCH_OUT}/missing.png \\([^\n]*missing.gltf: cannot open the file\\)\njob 2: ok [0-9.]+ s ${BATCH_OUT}/last.png\n3 jobs: 2 ok, 1 failed, 0 skipped, [0-9.]+ s\n$"
                 -DEXPECT_FILES=${BATCH_OUT}/first.png\;${BATCH_OUT}/last.png -P ${VKPHONG_EXPECT}
                 -- ${VKPHONG_EXE} batch ${BATCH_DATA}/one_bad_model.json --output-dir ${BATCH_OUT} --validation)
add_test(NAME batch.fail_fast
         COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2
                 "-DEXPECT_STDOUT=^{\n  \"failed\": 1,\n  \"jobs\": \\[.*\"index\": 1,.*\"status\": \"failed\".*\"error\": null,\n      \"frames\": 1,\n      \"index\": 2,.*\"status\": \"skipped\".*\"ok\": 1,\n  \"pass\": false,.*\"skipped\": 1,"
                 -DEXPECT_NO_FILE=${BATCH_OUT}/fast/last.png -P ${VKPHONG_EXPECT}
                 -- ${VKPHONG_EXE} batch ${BATCH_DATA}/one_bad_model.json --output-dir ${BATCH_OUT}/fast --fail-fast --json)
vkphong_twin(batch.json_timings batch.failed_job_others_run batch.fail_fast)

# Bad job files: one error line naming the file and the place in it, exit 2, nothing rendered.
function(vkphong_bad_batch_test name line)
  add_test(NAME batch.${name}
           COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2 "-DEXPECT_STDERR_LINE=error: ${BATCH_DATA}/${line}"
                   -DEXPECT_NO_FILE=${BATCH_OUT}/bad/a.png -P ${VKPHONG_EXPECT}
                   -- ${VKPHONG_EXE} batch ${BATCH_DATA}/${name}.json --output-dir ${BATCH_OUT}/bad)
endfunction()
vkphong_bad_batch_test(bad_version "bad_version.json: version: must be 1")
vkphong_bad_batch_test(unknown_key "unknown_key.json: jobs[0].colour: unknown key")
vkphong_bad_batch_test(bad_size "bad_size.json: defaults.size: 0x0 is out of range (1x1 to 16384x16384)")
vkphong_bad_batch_test(samples "samples.json: jobs[0].samples: must be 1, 2, 4 or 8")
vkphong_bad_batch_test(bad_shading "bad_shading.json: jobs[0].shading: must be \"phong\", \"blinn\" or \"pbr\"")
vkphong_bad_batch_test(bad_shadows "bad_shadows.json: jobs[0].shadows: unknown light kind 'sun' (expected dir, point, spot)")
# A value of the wrong type, and a file that is not an object, in the wording of every JSON input.
vkphong_bad_batch_test(wrong_type "wrong_type.json: jobs[1].recompute_tangents: expected a boolean, got string")
vkphong_bad_batch_test(not_an_object "not_an_object.json: expected an object, got array")
# JSON that does not parse, and a number past a double (found by fuzz_batch_file: it was exit 4),
# as the scene file words them; nesting deeper than 64 levels is refused before parsing.
vkphong_bad_batch_test(invalid_json "invalid_json.json: invalid JSON at line 2, column 30")
vkphong_bad_batch_test(number_overflow "number_overflow.json: number out of range")
add_test(NAME batch.device_job_file
         COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2 "-DEXPECT_STDERR_LINE=error: /dev/zero: cannot read file"
                 -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} batch /dev/zero --output-dir ${BATCH_OUT}/bad)
vkphong_bad_batch_test(same_output "same_output.json: jobs[1].output: the same as jobs[0]'s")
# Outputs are compared as files: a pattern's frame against a plain name, %d against %01d, names
# that differ only after a NUL byte (which the system would cut off); and the frames a file may list.
vkphong_bad_batch_test(overlap_pattern_plain
  "overlap_pattern_plain.json: jobs[1].output: writes ${BATCH_OUT}/bad/a_1.png, as jobs[0] does (frame 1)")
vkphong_bad_batch_test(overlap_widths
  "overlap_widths.json: jobs[1].output: writes ${BATCH_OUT}/bad/w_0.png (frame 0), as jobs[0] does (frame 0)")
vkphong_bad_batch_test(nul_output "nul_output.json: jobs[0].output: must not contain a NUL byte")
vkphong_bad_batch_test(too_many_frames
  "too_many_frames.json: jobs[1]: the jobs up to here have 1200000 frames, more than a job file may (1000000)")
# A folder reached through a link, and an absolute path against a relative one.
add_test(NAME batch.overlap_through_link
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/batch_overlap_check.sh ${VKPHONG_EXE} ${BATCH_OUT}/overlap)
set_tests_properties(batch.overlap_through_link PROPERTIES PASS_REGULAR_EXPRESSION "PASS: ")
vkphong_bad_batch_test(no_pattern
  "no_pattern.json: jobs[0].output: with --frames 2 the path needs one %d-style frame number, e.g. out_%04d.png")
add_test(NAME batch.bad_shard
         COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2 "-DEXPECT_STDERR_LINE=error: --shard: shard index 3 is not below the shard count 3"
                 -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} batch ${BATCH_DATA}/jobs.json --shard 3/3)
add_test(NAME batch.k8s_needs_count
         COMMAND ${CMAKE_COMMAND} -E env JOB_COMPLETION_INDEX=0
                 ${CMAKE_COMMAND} -DEXPECT_CODE=2
                 "-DEXPECT_STDERR_LINE=error: JOB_COMPLETION_INDEX is set but not the shard count: give --shard-count N or VKPHONG_SHARD_COUNT=N (the Job's completions)"
                 -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} render --frames 2 -o ${BATCH_OUT}/k8s_%d.png)

# -o -: the raw RGBA stream equals the PNG frames' pixels.
if(Python3_Interpreter_FOUND)
  add_test(NAME render.raw_stream_matches_png
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/raw_stream_check.py ${VKPHONG_EXE}
                   ${BATCH_OUT}/raw -- --size 40x30 --frames 3 --fps 2 --validation)
  set_tests_properties(render.raw_stream_matches_png PROPERTIES PASS_REGULAR_EXPRESSION "PASS: 3 frames")
  vkphong_twin(render.raw_stream_matches_png)
  # A closed standard output is named as such, before anything renders.
  add_test(NAME render.raw_stream_stdout_closed
           COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2 "-DEXPECT_STDERR_LINE=error: --output -: standard output is closed"
                   -P ${VKPHONG_EXPECT} -- sh -c "exec \"$0\" render --size 8x8 -o - >&-" ${VKPHONG_EXE})
endif()
