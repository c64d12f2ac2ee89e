# A viewer with time frozen and nobody touching it draws nothing; a key draws at once. The viewer
# runs `--time 2` for 3 s under Xvfb (validation on); 2 s after its first frame `--key-at` types
# KEYS, then `--quit-after 3` closes it. Counted from its own report, not timed:
# - before the keys it presented only its first frames (at most MAX_START), none for the rest of
#   those 2 s (a viewer that draws every frame presents dozens there);
# - the first frame after the keys shows them (the screenshot P asked for is that frame, and
#   matches `render` with the keys' change given as RENDER_ARGS, not the plain render);
# - after the keys it presented exactly AFTER frames (1 without the panel, its settling frames
#   with it) and then none until it quit.
#   cmake -DVKPHONG=<exe> -DOUT=<dir> -DPANEL=on|off -DKEYS=k1;k2 -DAFTER=<n> -DMAX_START=<n>
#         [-DRENDER_ARGS=a;b] -P view_idle_check.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)
set(size 320x180)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
set(key_args)
foreach(key ${KEYS} p)
  list(APPEND key_args --key-at 2:${key})
endforeach()
execute_process(COMMAND xvfb-run -a "${VKPHONG}" view --validation --size ${size} --samples 4 --panel ${PANEL}
                        --time 2 ${key_args} --quit-after 3
                WORKING_DIRECTORY "${OUT}" RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "view exited ${code}:\n${out}${err}")
endif()
fail_on_validation_messages("${out}${err}" "view")
message(STATUS "${out}")

if(NOT out MATCHES "key p after 2 s: frame ([0-9]+) presented")
  message(FATAL_ERROR "no frame was presented after the keys:\n${out}")
endif()
set(first_after ${CMAKE_MATCH_1})
foreach(key ${KEYS})
  if(NOT out MATCHES "key ${key} after 2 s: frame ${first_after} presented")
    message(FATAL_ERROR "key ${key} did not show in frame ${first_after}, the first after the keys:\n${out}")
  endif()
endforeach()
if(first_after GREATER MAX_START)
  message(FATAL_ERROR "the untouched viewer presented ${first_after} frames in 2 s with time frozen; at most "
                      "its ${MAX_START} first frames were expected:\n${out}")
endif()
if(NOT out MATCHES "quit after 3 s: ([0-9]+) frames presented")
  message(FATAL_ERROR "the viewer did not report its frames on quitting:\n${out}")
endif()
math(EXPR expected "${first_after} + ${AFTER}")
if(NOT CMAKE_MATCH_1 EQUAL expected)
  message(FATAL_ERROR "${CMAKE_MATCH_1} frames presented at the end, ${expected} expected (${first_after} "
                      "before the keys and ${AFTER} for them):\n${out}")
endif()

set(screenshot "${OUT}/vkphong-screenshot-${first_after}.png")
if(NOT EXISTS "${screenshot}")
  message(FATAL_ERROR "P did not capture frame ${first_after} (no ${screenshot}):\n${out}")
endif()
# compare(CODE_VAR OTHER): the screenshot against OTHER, as view_matches_render.cmake compares.
function(compare code_var other)
  execute_process(COMMAND "${VKPHONG}" diff "${screenshot}" "${other}" --threshold 3 --max-bad-share 0.001
                  RESULT_VARIABLE code OUTPUT_VARIABLE diff_out ERROR_VARIABLE diff_err)
  set(${code_var} ${code} PARENT_SCOPE)
  set(diff_output "${diff_out}${diff_err}" PARENT_SCOPE)
endfunction()
if(PANEL STREQUAL "off")
  foreach(kind changed plain)
    set(args)
    if(kind STREQUAL "changed")
      set(args ${RENDER_ARGS})
    endif()
    execute_process(COMMAND "${VKPHONG}" render --validation --size ${size} --samples 4 --time 2
                            -o "${OUT}/${kind}.png" ${args}
                    RESULT_VARIABLE code OUTPUT_VARIABLE render_out ERROR_VARIABLE render_err)
    if(NOT code EQUAL 0)
      message(FATAL_ERROR "render exited ${code}:\n${render_out}${render_err}")
    endif()
    fail_on_validation_messages("${render_out}${render_err}" "render")
  endforeach()
  compare(code "${OUT}/changed.png")
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "the frame after the keys is not the render with ${RENDER_ARGS}:\n${diff_output}")
  endif()
  compare(code "${OUT}/plain.png")
  if(NOT code EQUAL 1)
    message(FATAL_ERROR "the frame after the keys matches the plain render: the keys did not show:\n${diff_output}")
  endif()
endif()
