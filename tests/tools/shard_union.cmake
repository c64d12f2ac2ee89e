# Sharding: every shard of a batch, or of a `render --frames` sequence, run as separate
# processes in parallel, each told its shard another way (--shard, a Kubernetes Indexed Job's
# JOB_COMPLETION_INDEX, a Slurm array's SLURM_ARRAY_TASK_*). Their outputs together must be the
# unsharded run's, file for file and byte for byte, with no file written by two shards.
#
#   cmake -DVKPHONG_EXE=<vkphong> -DWORK_DIR=<dir> -DMODE=batch|frames [-DJOBS=<jobs.json>]
#         -P tests/tools/shard_union.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/all ${WORK_DIR}/shard0 ${WORK_DIR}/shard1 ${WORK_DIR}/shard2)

# sh runs the three shards at once; each one's exit code is collected with its own `wait`.
if(MODE STREQUAL "batch")
  set(script "
'${VKPHONG_EXE}' batch '${JOBS}' --validation --json --output-dir all > all.json 2> all.err || exit 9
'${VKPHONG_EXE}' batch '${JOBS}' --validation --json --shard 0/3 --output-dir shard0 > shard0.json 2> shard0.err & a=$!
JOB_COMPLETION_INDEX=1 VKPHONG_SHARD_COUNT=3 '${VKPHONG_EXE}' batch '${JOBS}' --validation --json --output-dir shard1 > shard1.json 2> shard1.err & b=$!
SLURM_ARRAY_TASK_ID=7 SLURM_ARRAY_TASK_MIN=5 SLURM_ARRAY_TASK_COUNT=3 '${VKPHONG_EXE}' batch '${JOBS}' --validation --json --output-dir shard2 > shard2.json 2> shard2.err & c=$!
wait $a || exit 10; wait $b || exit 11; wait $c || exit 12")
else()
  set(render "'${VKPHONG_EXE}' render --size 48x32 --frames 10 --fps 7 --validation")
  set(script "
(cd all && ${render} -o f_%03d.png > ../all.out 2> ../all.err) || exit 9
(cd shard0 && ${render} --shard 0/3 -o f_%03d.png > ../shard0.out 2> ../shard0.err) & a=$!
(cd shard1 && JOB_COMPLETION_INDEX=1 ${render} --shard-count 3 -o f_%03d.png > ../shard1.out 2> ../shard1.err) & b=$!
(cd shard2 && SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_STEP=1 SLURM_ARRAY_TASK_COUNT=3 ${render} -o f_%03d.png > ../shard2.out 2> ../shard2.err) & c=$!
wait $a || exit 10; wait $b || exit 11; wait $c || exit 12")
endif()
execute_process(COMMAND sh -c "${script}" WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE code)
set(logs "")
foreach(run all shard0 shard1 shard2)
  foreach(ext err out json)
    if(EXISTS ${WORK_DIR}/${run}.${ext})
      file(READ ${WORK_DIR}/${run}.${ext} text)
      string(APPEND logs "${run}.${ext}:\n${text}\n")
    endif()
  endforeach()
endforeach()
if(NOT code STREQUAL "0")
  message(FATAL_ERROR "a run failed (sh exit ${code}: 9 unsharded, 10-12 shard 0-2)\n${logs}")
endif()
fail_on_validation_messages("${logs}" "shards")

file(GLOB_RECURSE all RELATIVE ${WORK_DIR}/all ${WORK_DIR}/all/*.png)
list(SORT all)
set(union "")
foreach(shard shard0 shard1 shard2)
  file(GLOB_RECURSE files RELATIVE ${WORK_DIR}/${shard} ${WORK_DIR}/${shard}/*.png)
  if(NOT files)
    message(FATAL_ERROR "${shard} wrote nothing\n${logs}")
  endif()
  foreach(file IN LISTS files)
    if(file IN_LIST union)
      message(FATAL_ERROR "${file} was written by two shards")
    endif()
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/${shard}/${file} ${WORK_DIR}/all/${file}
                    RESULT_VARIABLE different)
    if(different)
      message(FATAL_ERROR "${shard}/${file} differs from the unsharded run's")
    endif()
  endforeach()
  list(APPEND union ${files})
endforeach()
list(SORT union)
if(NOT union STREQUAL all)
  message(FATAL_ERROR "the shards wrote ${union}\nthe unsharded run wrote ${all}")
endif()

# Batch: the summaries' job indices, too: each job in exactly one shard.
if(MODE STREQUAL "batch")
  file(READ ${WORK_DIR}/all.json summary)
  string(JSON total GET "${summary}" total_jobs)
  set(seen "")
  foreach(shard shard0 shard1 shard2)
    file(READ ${WORK_DIR}/${shard}.json summary)
    string(JSON count LENGTH "${summary}" jobs)
    math(EXPR last "${count} - 1")
    foreach(i RANGE ${last})
      string(JSON index GET "${summary}" jobs ${i} index)
      string(JSON status GET "${summary}" jobs ${i} status)
      if(index IN_LIST seen OR NOT status STREQUAL "ok")
        message(FATAL_ERROR "job ${index} done twice or not ok (${status})")
      endif()
      list(APPEND seen ${index})
    endforeach()
  endforeach()
  list(LENGTH seen done)
  if(NOT done EQUAL total)
    message(FATAL_ERROR "the shards did ${done} of ${total} jobs: ${seen}")
  endif()
endif()
list(LENGTH all count)
message(STATUS "PASS: 3 shards wrote the unsharded run's ${count} files, each once")
