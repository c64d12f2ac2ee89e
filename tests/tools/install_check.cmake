# `cmake --install` into PREFIX, then the installed vkphong renders the default scene from
# another working directory.
#   cmake -DBUILD=<build dir> -DPREFIX=<prefix> -P install_check.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${PREFIX}" RESULT_VARIABLE code OUTPUT_QUIET)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${code})")
endif()
file(MAKE_DIRECTORY "${PREFIX}/elsewhere")
execute_process(COMMAND "${PREFIX}/bin/vkphong" render --size 64x36 -o out.png
                WORKING_DIRECTORY "${PREFIX}/elsewhere" RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT EXISTS "${PREFIX}/elsewhere/out.png")
  message(FATAL_ERROR "installed vkphong failed (${code}):\n${err}")
endif()
