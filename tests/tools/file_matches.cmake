# Checks that a file a test wrote matches a regular expression.
#
#   cmake -DFILE=<path> -DREGEX=<regex> -P tests/tools/file_matches.cmake
cmake_minimum_required(VERSION 3.25)
if(NOT DEFINED FILE OR NOT DEFINED REGEX)
  message(FATAL_ERROR "file_matches.cmake: -DFILE=<path> and -DREGEX=<regex> are required")
endif()
if(NOT EXISTS "${FILE}")
  message(FATAL_ERROR "${FILE} does not exist")
endif()
file(READ "${FILE}" content)
if(NOT content MATCHES "${REGEX}")
  message(FATAL_ERROR "${FILE} does not match the regex '${REGEX}'\ncontent:\n${content}")
endif()
