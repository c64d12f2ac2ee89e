# Runs one command and checks it against the command-line contract: its exit code, always, and what
# it printed where it must print it. CTest's PASS_REGULAR_EXPRESSION alone ignores the exit code, so
# every command-line test that looks at output goes through this script instead.
#
# Usage (the command to run goes after "--", so its arguments need no list escaping):
#
#   cmake -DEXPECT_CODE=<n>                  the exit code the command must return (required)
#         [-DEXPECT_STDOUT=<regex>]          stdout must match this regular expression
#         [-DEXPECT_STDOUT_TEXT=<text>]      stdout must contain this text exactly (no regex escaping)
#         [-DEXPECT_STDERR=<regex>]          the same for stderr
#         [-DEXPECT_STDERR_TEXT=<text>]
#         [-DEXPECT_STDERR_LINE=<text>]      stderr must be exactly this one line (empty: nothing)
#         [-DEXPECT_NO_FILE=<path>]          deleted first; the command must not create it
#         [-DEXPECT_FILES=<path>[;<path>]]   deleted first; the command must create each of them
#         -P tests/tools/expect_run.cmake -- <command> [args...]
#
# From CMake:
#
#   add_test(NAME cli.bad_size COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2
#            "-DEXPECT_STDERR_TEXT=error: --size:" -P ${CMAKE_SOURCE_DIR}/tests/tools/expect_run.cmake
#            -- $<TARGET_FILE:vkphong> render --size 0x0 -o out.png)
#
# A crash or a timeout gives a non-numeric result ("Segmentation fault", ...) and fails the check,
# whatever EXPECT_CODE is. A validation message anywhere in the output fails it as well
# (validation_messages.cmake), so a run with --validation must be clean even when the exit code
# the test expects is not 0.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)

if(NOT DEFINED EXPECT_CODE)
  message(FATAL_ERROR "expect_run.cmake: -DEXPECT_CODE=<n> is required")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/command_after_dashes.cmake)
command_after_dashes(command expect_run.cmake)

if(DEFINED EXPECT_NO_FILE)
  file(REMOVE "${EXPECT_NO_FILE}")
endif()
foreach(path IN LISTS EXPECT_FILES)
  file(REMOVE "${path}")
endforeach()

execute_process(COMMAND ${command} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(JOIN " " shown ${command})
set(report "command: ${shown}\nexit code: ${code}\nstdout:\n${out}\nstderr:\n${err}")

if(NOT code STREQUAL "${EXPECT_CODE}")
  message(FATAL_ERROR "expected exit code ${EXPECT_CODE}\n${report}")
endif()
fail_on_validation_messages("${out}${err}" "${shown}")

# expect_output(STREAM TEXT): the -DEXPECT_<STREAM>=regex and -DEXPECT_<STREAM>_TEXT=text checks.
function(expect_output stream text)
  string(TOLOWER "${stream}" name)
  if(DEFINED EXPECT_${stream} AND NOT text MATCHES "${EXPECT_${stream}}")
    message(FATAL_ERROR "${name} does not match the regex '${EXPECT_${stream}}'\n${report}")
  endif()
  if(DEFINED EXPECT_${stream}_TEXT)
    string(FIND "${text}" "${EXPECT_${stream}_TEXT}" found)
    if(found EQUAL -1)
      message(FATAL_ERROR "${name} does not contain '${EXPECT_${stream}_TEXT}'\n${report}")
    endif()
  endif()
endfunction()
expect_output(STDOUT "${out}")
expect_output(STDERR "${err}")
if(DEFINED EXPECT_STDERR_LINE)
  set(line "${EXPECT_STDERR_LINE}\n")
  if(EXPECT_STDERR_LINE STREQUAL "")
    set(line "")
  endif()
  if(NOT err STREQUAL line)
    message(FATAL_ERROR "stderr is not exactly the line '${EXPECT_STDERR_LINE}'\n${report}")
  endif()
endif()

if(DEFINED EXPECT_NO_FILE AND EXISTS "${EXPECT_NO_FILE}")
  message(FATAL_ERROR "the command left ${EXPECT_NO_FILE} behind\n${report}")
endif()
foreach(path IN LISTS EXPECT_FILES)
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "the command did not write ${path}\n${report}")
  endif()
endforeach()
