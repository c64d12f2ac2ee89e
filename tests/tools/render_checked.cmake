# render_checked(LABEL OUTPUT ARGS...): runs `VKPHONG_EXE ARGS... -o OUTPUT` (ARGS start with the
# subcommand); an exit code other than 0 or a validation message in its output is a fatal error
# naming LABEL and the command. Shared by the scripts that render to compare (golden_check.cmake,
# match_check.cmake).
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)

function(render_checked label output)
  file(REMOVE "${output}")
  execute_process(COMMAND "${VKPHONG_EXE}" ${ARGN} -o "${output}"
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(JOIN " " shown "${VKPHONG_EXE}" ${ARGN} -o "${output}")
  if(NOT code STREQUAL "0")
    message(FATAL_ERROR "${label}: render failed (exit ${code})\ncommand: ${shown}\n${out}${err}")
  endif()
  fail_on_validation_messages("${out}${err}" "${label}: ${shown}")
endfunction()
