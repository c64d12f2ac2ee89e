# Runs a command and checks that it fails the way the command-line contract says it must: its
# exit code, a message on stderr, and (optionally) no output file left behind.
#
# Usage (the command to run goes after "--", so its arguments need no list escaping):
#
#   cmake -DEXPECT_CODE=2
#         [-DEXPECT_STDERR=<regex>]        stderr must match this regular expression
#         [-DEXPECT_STDERR_TEXT=<text>]    stderr must contain this text exactly (no regex escaping)
#         [-DEXPECT_NO_FILE=<path>]        deleted first; the command must not create it
#         -P tests/tools/expect_failure.cmake -- <command> [args...]
#
# From CMake:
#
#   add_test(NAME cli.bad_size COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2
#            "-DEXPECT_STDERR_TEXT=error: --size:" -P ${CMAKE_SOURCE_DIR}/tests/tools/expect_failure.cmake
#            -- $<TARGET_FILE:vkphong> render --size 0x0 -o out.png)
#
# A crash or a timeout gives a non-numeric result ("Segmentation fault", ...) and fails the check.
cmake_minimum_required(VERSION 3.25)

if(NOT DEFINED EXPECT_CODE)
  message(FATAL_ERROR "expect_failure.cmake: -DEXPECT_CODE=<n> is required")
endif()

# Everything after "--" is the command.
set(command)
set(in_command FALSE)
math(EXPR last "${CMAKE_ARGC} - 1")
foreach(i RANGE ${last})
  if(in_command)
    # An argument such as "echo a; exit 2" must stay one argument, not become a list.
    string(REPLACE ";" "\\;" argument "${CMAKE_ARGV${i}}")
    list(APPEND command "${argument}")
  elseif(CMAKE_ARGV${i} STREQUAL "--")
    set(in_command TRUE)
  endif()
endforeach()
if(NOT command)
  message(FATAL_ERROR "expect_failure.cmake: no command given after --")
endif()

if(DEFINED EXPECT_NO_FILE)
  file(REMOVE "${EXPECT_NO_FILE}")
endif()

execute_process(COMMAND ${command} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(JOIN " " shown ${command})
set(report "command: ${shown}\nexit code: ${code}\nstdout:\n${out}\nstderr:\n${err}")

if(NOT code STREQUAL "${EXPECT_CODE}")
  message(FATAL_ERROR "expected exit code ${EXPECT_CODE}\n${report}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match the regex '${EXPECT_STDERR}'\n${report}")
endif()
if(DEFINED EXPECT_STDERR_TEXT)
  string(FIND "${err}" "${EXPECT_STDERR_TEXT}" found)
  if(found EQUAL -1)
    message(FATAL_ERROR "stderr does not contain '${EXPECT_STDERR_TEXT}'\n${report}")
  endif()
endif()
if(DEFINED EXPECT_NO_FILE AND EXISTS "${EXPECT_NO_FILE}")
  message(FATAL_ERROR "the command left ${EXPECT_NO_FILE} behind\n${report}")
endif()
