# The panel is drawn: the viewer's screenshot with it differs from one without it only inside the
# rectangle the viewer reports for it ("panel rectangle X,Y WxH"), and there on at least 10% of the
# pixels. Both at 640x480 and a frozen time, validation on; SAMPLES (optional) is passed as
# --samples (the panel is drawn single-sampled after the resolve, either way). The first frame
# already shows the whole panel: a one-frame run reports the same rectangle as the four-frame one.
#   cmake -DVKPHONG=<exe> -DCHECK=<panel_rect_check> -DOUT=<prefix> [-DSAMPLES=N] -P panel_check.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)

set(samples_args)
if(DEFINED SAMPLES)
  set(samples_args --samples ${SAMPLES})
endif()
foreach(panel on off first)
  set(frames 4)
  set(panel_arg ${panel})
  if(panel STREQUAL "first")
    set(frames 1)
    set(panel_arg on)
  endif()
  execute_process(COMMAND xvfb-run -a "${VKPHONG}" view --validation --size 640x480 --time 2 --frames ${frames}
                          ${samples_args} --panel ${panel_arg} --screenshot "${OUT}_${panel}.png"
                  RESULT_VARIABLE code OUTPUT_VARIABLE out_${panel} ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "view --panel ${panel} exited ${code}:\n${out_${panel}}${err}")
  endif()
  fail_on_validation_messages("${out_${panel}}${err}" "view --panel ${panel}")
endforeach()
if(NOT out_on MATCHES "panel rectangle ([0-9]+),([0-9]+) ([0-9]+)x([0-9]+)")
  message(FATAL_ERROR "the viewer did not report the panel's rectangle:\n${out_on}")
endif()
set(rectangle ${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3} ${CMAKE_MATCH_4})
if(NOT out_first MATCHES "panel rectangle ${CMAKE_MATCH_1},${CMAKE_MATCH_2} ${CMAKE_MATCH_3}x${CMAKE_MATCH_4}\n")
  message(FATAL_ERROR "the first frame's panel is not the fourth's (${rectangle}):\n${out_first}")
endif()
if(out_off MATCHES "panel rectangle")
  message(FATAL_ERROR "--panel off reported a panel:\n${out_off}")
endif()
execute_process(COMMAND "${CHECK}" "${OUT}_on.png" "${OUT}_off.png" ${rectangle}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "panel_rect_check exited ${code}:\n${out}${err}")
endif()
message(STATUS "${out}")
