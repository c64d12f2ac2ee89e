# command_after_dashes(OUT SCRIPT): the script's arguments after "--" as a list in OUT (a fatal
# error naming SCRIPT when there are none), for the drivers run as `cmake -P script -- command...`.
# An argument such as "echo a; exit 2" stays one argument instead of becoming a list.
macro(command_after_dashes out script)
  set(${out})
  set(_in_command FALSE)
  math(EXPR _last "${CMAKE_ARGC} - 1")
  foreach(_i RANGE ${_last})
    if(_in_command)
      string(REPLACE ";" "\\;" _argument "${CMAKE_ARGV${_i}}")
      list(APPEND ${out} "${_argument}")
    elseif(CMAKE_ARGV${_i} STREQUAL "--")
      set(_in_command TRUE)
    endif()
  endforeach()
  if(NOT ${out})
    message(FATAL_ERROR "${script}: no command given after --")
  endif()
endmacro()
