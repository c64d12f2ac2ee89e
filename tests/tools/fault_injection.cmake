# Makes each Vulkan call of a command fail in turn (VKPHONG_FAIL_VK_CALL=N, src/vk/check.h) and
# checks that every run fails cleanly: exit code 4 (or 0 where vkphong recovers, as from a
# rejected pipeline cache), exactly one "error:" line, no validation message (the layer reports
# any object left alive at vkDestroyDevice), no output file, and, in sanitizer builds with
# LeakSanitizer on, no leak (LSan's exit code is neither 0 nor 4). N runs from 1 until a run in
# which no call was failed, which must then succeed.
#
# With -DSHARDS=K -DSHARD=I only the calls N with N % K == I are failed, so that K tests share
# one sweep; -DSAMPLE=S keeps one call in S of those (S = 1: all). Each shard ends with the run
# in which no call was failed.
#
#   cmake -DOUTPUT=<file the command writes> [-DMAX_CALLS=2000] [-DSHARDS=K -DSHARD=I] [-DSAMPLE=S]
#         -P fault_injection.cmake -- <command...>
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)

if(NOT DEFINED OUTPUT)
  message(FATAL_ERROR "fault_injection.cmake: -DOUTPUT=<file> is required")
endif()
if(NOT DEFINED MAX_CALLS)
  set(MAX_CALLS 2000)
endif()
if(NOT DEFINED SHARDS)
  set(SHARDS 1)
  set(SHARD 0)
endif()
if(NOT DEFINED SAMPLE)
  set(SAMPLE 1)
endif()
math(EXPR stride "${SHARDS} * ${SAMPLE}")
set(first ${SHARD}) # the calls are numbered from 1
if(SHARD EQUAL 0)
  set(first ${stride})
endif()

include(${CMAKE_CURRENT_LIST_DIR}/command_after_dashes.cmake)
command_after_dashes(command fault_injection.cmake)
string(JOIN " " shown ${command})

set(failed_runs 0)
set(recovered_runs 0)
foreach(n RANGE ${first} ${MAX_CALLS} ${stride})
  file(REMOVE "${OUTPUT}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env VKPHONG_FAIL_VK_CALL=${n} ${command}
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  set(report "VKPHONG_FAIL_VK_CALL=${n} ${shown}\nexit code: ${code}\nstdout:\n${out}\nstderr:\n${err}")
  fail_on_validation_messages("${out}${err}" "VKPHONG_FAIL_VK_CALL=${n} ${shown}")
  if(NOT err MATCHES "fault injection: failing Vulkan call ${n}\n")
    # The command makes fewer than n calls: this run is the plain one, and it must succeed.
    if(NOT code EQUAL 0 OR NOT EXISTS "${OUTPUT}")
      message(FATAL_ERROR "the run without an injected failure did not succeed\n${report}")
    endif()
    message(STATUS "fewer than ${n} Vulkan calls: ${failed_runs} runs failed cleanly, ${recovered_runs} recovered")
    return()
  endif()
  if(code EQUAL 0)
    math(EXPR recovered_runs "${recovered_runs} + 1")
    continue()
  endif()
  if(NOT code EQUAL 4)
    message(FATAL_ERROR "expected exit code 4 (a crash, a leak report or a hang gives another)\n${report}")
  endif()
  string(REGEX MATCHALL "(^|\n)error: " error_lines "${err}")
  list(LENGTH error_lines error_count)
  if(NOT error_count EQUAL 1)
    message(FATAL_ERROR "expected one error line, got ${error_count}\n${report}")
  endif()
  if(EXISTS "${OUTPUT}")
    message(FATAL_ERROR "a failed run left ${OUTPUT} behind\n${report}")
  endif()
  math(EXPR failed_runs "${failed_runs} + 1")
endforeach()
message(FATAL_ERROR "more than ${MAX_CALLS} Vulkan calls: raise MAX_CALLS")
