# A setgid copy of vkphong, run by root: its effective group differs from the real one, so the
# kernel starts it in secure mode (AT_SECURE) and glibc drops unsafe environment variables. It must
# start once and print its version. Needs root (to give the copy another group) and a filesystem
# that honours setgid; otherwise the test is skipped (exit 77) with the reason.
#
#   cmake -DVKPHONG=<vkphong> -DWORK_DIR=<scratch folder> -P secure_mode_check.cmake
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT uid STREQUAL "0")
  message("skipped: giving a copy another group needs root")
  cmake_language(EXIT 77)
endif()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(copy ${WORK_DIR}/vkphong)
file(COPY_FILE ${VKPHONG} ${copy})
execute_process(COMMAND chgrp nogroup ${copy} RESULT_VARIABLE chgrp_result)
execute_process(COMMAND chmod g+s ${copy} RESULT_VARIABLE chmod_result)
if(NOT chgrp_result EQUAL 0 OR NOT chmod_result EQUAL 0)
  message(FATAL_ERROR "cannot make ${copy} setgid nogroup")
endif()
# glibc ignores LD_SHOW_AUXV in secure mode; where it prints the auxiliary vector, the filesystem
# (nosuid) or the kernel did not start the copy in secure mode and there is nothing to test.
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_SHOW_AUXV=1 ${copy} --version
                OUTPUT_VARIABLE auxv ERROR_QUIET TIMEOUT 10)
if(auxv MATCHES "AT_SECURE")
  message("skipped: ${WORK_DIR} does not start setgid programs in secure mode")
  cmake_language(EXIT 77)
endif()
execute_process(COMMAND ${copy} --version RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 10)
if(NOT result EQUAL 0 OR NOT out MATCHES "^vkphong [0-9]+\\.[0-9]+\\.[0-9]+ \\(git ([0-9a-f]+(-dirty)?|unknown)\\)\n$" OR NOT err STREQUAL "")
  message(FATAL_ERROR "the secure-mode copy: exit '${result}', stdout '${out}', stderr '${err}'")
endif()
