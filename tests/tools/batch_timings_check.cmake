# `batch --json` says where each job's time went and what the frames cost in CPU: every job has
# its `timings` (the parts in ms, frames drawn, CPU seconds, frames per CPU second) and so has the
# whole batch, with `beyond_gpu_share`. Counts, not speeds: each job drew its own frames and the
# totals add them up, the GPU time of a drawn frame is above zero; run again with --resume, nothing
# is drawn or loaded and every count is 0.
#   cmake -DVKPHONG=<exe> -DJOBS=<jobs.json> -DOUT=<dir> -P batch_timings_check.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)
file(REMOVE_RECURSE "${OUT}")

# run(REPORT_VAR ARGS...): the batch's JSON report.
function(run report_var)
  run_checked(batch report "${VKPHONG}" batch "${JOBS}" --validation --json --quiet --output-dir "${OUT}" ${ARGN})
  set(${report_var} "${report}" PARENT_SCOPE)
endfunction()

# number(OUT_VAR JSON PATH...): a field that must be a number of at least 0.
function(number out_var json)
  string(JSON value ERROR_VARIABLE error GET "${json}" ${ARGN})
  string(JSON type ERROR_VARIABLE type_error TYPE "${json}" ${ARGN})
  if(error OR NOT type STREQUAL "NUMBER" OR value LESS 0)
    message(FATAL_ERROR "batch report: ${ARGN} = '${value}' is not a number >= 0 (${error})\n${json}")
  endif()
  set(${out_var} ${value} PARENT_SCOPE)
endfunction()

set(fields load_ms setup_ms draw_ms gpu_ms readback_ms encode_write_ms frames_drawn cpu_seconds
           frames_per_cpu_second)
# check(REPORT RESUMED): every job's timings, and the totals that add them up.
function(check report resumed)
  string(JSON jobs LENGTH "${report}" jobs)
  math(EXPR last "${jobs} - 1")
  set(sum 0)
  foreach(i RANGE ${last})
    foreach(field ${fields})
      number(value "${report}" jobs ${i} timings ${field})
    endforeach()
    number(frames "${report}" jobs ${i} frames)
    number(drawn "${report}" jobs ${i} timings frames_drawn)
    number(gpu "${report}" jobs ${i} timings gpu_ms)
    number(rate "${report}" jobs ${i} timings frames_per_cpu_second)
    number(load "${report}" jobs ${i} timings load_ms)
    if(resumed)
      if(NOT drawn EQUAL 0 OR NOT gpu EQUAL 0 OR NOT load EQUAL 0 OR NOT rate EQUAL 0)
        message(FATAL_ERROR "job ${i} kept every file, yet drew ${drawn} frames (GPU ${gpu} ms, load ${load} ms, "
                            "${rate} frames per CPU second)\n${report}")
      endif()
    elseif(NOT drawn EQUAL frames OR NOT gpu GREATER 0 OR NOT rate GREATER 0)
      message(FATAL_ERROR "job ${i}: ${drawn} of ${frames} frames drawn, GPU ${gpu} ms, ${rate} frames per CPU "
                          "second\n${report}")
    endif()
    math(EXPR sum "${sum} + ${drawn}")
  endforeach()
  foreach(field ${fields} beyond_gpu_share)
    number(value "${report}" timings ${field})
  endforeach()
  number(total "${report}" timings frames_drawn)
  if(NOT total EQUAL sum)
    message(FATAL_ERROR "the batch drew ${total} frames by its totals, ${sum} by its jobs\n${report}")
  endif()
  number(share "${report}" timings beyond_gpu_share)
  if(share GREATER 1)
    message(FATAL_ERROR "beyond_gpu_share ${share} is not a share\n${report}")
  endif()
endfunction()

run(first)
check("${first}" OFF)
run(again --resume)
check("${again}" ON)
message(STATUS "PASS: batch --json timings")
