# Runs a long vkphong command with VKPHONG_MEMORY_REPORT=1 (a "memory: frame N rss_kib R peak_kib P"
# line on stderr after every frame) and checks that memory stays flat: the peak (VmHWM) at the end
# may exceed the peak after frame FROM by less than LIMIT_KIB. Prints one summary line. Used by the
# suite's short soaks (tests/cmake/soak.cmake) and by tools/soak.sh for the long ones.
#
#   cmake -DEXPECT_CODE=<n> [-DFROM=100] [-DLIMIT_KIB=5120|none] [-DWORK_DIR=<dir>] -DNAME=<label>
#         [-DEXPECT_OUTPUT=<regex>[;<regex>]] -P memory_growth.cmake -- <command> [args...]
#
# Each EXPECT_OUTPUT regex must match somewhere in stdout or stderr (that the soak did its work).
# EXPECT_CODE is 0, or 143 for a run that `timeout -s TERM` ends (the viewer closes cleanly on it).
# A validation message anywhere in the output fails the check. LIMIT_KIB=none only reports the
# growth (tools/soak.sh's validated viewer run: the layer's own bookkeeping grows, BENCHMARKS.md).
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/command_after_dashes.cmake)
command_after_dashes(command memory_growth.cmake)
if(NOT DEFINED FROM)
  set(FROM 100)
endif()
if(NOT DEFINED LIMIT_KIB)
  set(LIMIT_KIB 5120)
endif()
if(NOT DEFINED WORK_DIR)
  set(WORK_DIR .)
endif()

execute_process(COMMAND ${CMAKE_COMMAND} -E env VKPHONG_MEMORY_REPORT=1 ${command}
                WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(JOIN " " shown ${command})
string(REGEX REPLACE "memory: [^\n]*\n" "" err_without_reports "${err}")
string(LENGTH "${err_without_reports}" length)
if(length GREATER 4000) # a long soak repeats its reload lines thousands of times
  math(EXPR start "${length} - 4000")
  string(SUBSTRING "${err_without_reports}" ${start} -1 err_without_reports)
  set(err_without_reports "...${err_without_reports}")
endif()
set(report "command: ${shown}\nexit code: ${code}\nstderr (less the memory lines):\n${err_without_reports}")
if(NOT code STREQUAL "${EXPECT_CODE}")
  message(FATAL_ERROR "${NAME}: expected exit code ${EXPECT_CODE}\n${report}")
endif()
fail_on_validation_messages("${out}${err}" "${NAME}")
foreach(regex IN LISTS EXPECT_OUTPUT)
  if(NOT "${out}${err}" MATCHES "${regex}")
    message(FATAL_ERROR "${NAME}: nothing in the output matches '${regex}'\n${report}")
  endif()
endforeach()

string(REGEX MATCHALL "memory: frame [0-9]+ rss_kib [0-9]+ peak_kib [0-9]+" lines "${err}")
set(from_line)
foreach(line IN LISTS lines)
  string(REGEX MATCH "frame ([0-9]+)" _ "${line}")
  if(NOT from_line AND CMAKE_MATCH_1 GREATER_EQUAL FROM)
    set(from_line "${line}")
  endif()
  set(last_line "${line}")
endforeach()
if(NOT from_line)
  message(FATAL_ERROR "${NAME}: no memory report for frame ${FROM} or later\n${report}")
endif()
foreach(which from last)
  string(REGEX MATCH "frame ([0-9]+) rss_kib ([0-9]+) peak_kib ([0-9]+)" _ "${${which}_line}")
  set(${which}_frame ${CMAKE_MATCH_1})
  set(${which}_rss ${CMAKE_MATCH_2})
  set(${which}_peak ${CMAKE_MATCH_3})
endforeach()
math(EXPR growth "${last_peak} - ${from_peak}")
math(EXPR rss_change "${last_rss} - ${from_rss}")
message("${NAME}: ${last_frame} frames; peak ${from_peak} KiB after frame ${from_frame}, ${last_peak} KiB "
        "after frame ${last_frame} (growth ${growth} KiB, limit ${LIMIT_KIB}); "
        "RSS ${from_rss} -> ${last_rss} KiB (${rss_change})")
if(NOT LIMIT_KIB STREQUAL "none" AND growth GREATER_EQUAL LIMIT_KIB)
  message(FATAL_ERROR "${NAME}: peak memory grew by ${growth} KiB from frame ${from_frame} to ${last_frame}\n${report}")
endif()
