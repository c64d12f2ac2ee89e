# What a validation message looks like in a test's output, written once for the CTest properties
# (tests/CMakeLists.txt) and for the scripts under tests/tools/ that run vkphong themselves.
# vk::Context's messenger prints "validation error: ..." or "validation warning: ..." for every
# message, also for the kinds it does not count towards exit code 3; the layer's own log (before a
# messenger exists) prints "Validation Error: [ VUID-...". Any of them fails the test.
set(VKPHONG_VALIDATION_MESSAGE_REGEX "[Vv]alidation ([Ee]rror|[Ww]arning):|VUID-")

# fail_on_validation_messages(TEXT WHAT): a fatal error naming WHAT when TEXT holds a validation
# message, so that a run with --validation fails on one even when its exit code is 0.
function(fail_on_validation_messages text what)
  if(text MATCHES "${VKPHONG_VALIDATION_MESSAGE_REGEX}")
    message(FATAL_ERROR "${what}: the validation layer reported a message:\n${text}")
  endif()
endfunction()

# run_checked(WHAT OUT_VAR COMMAND...): runs COMMAND; an exit code other than 0 or a validation
# message in its output is a fatal error naming WHAT. OUT_VAR gets its stdout.
function(run_checked what out_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${what} exited ${code}:\n${err}")
  endif()
  fail_on_validation_messages("${out}${err}" "${what}")
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()
