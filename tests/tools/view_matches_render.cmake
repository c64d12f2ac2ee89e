# The viewer presents frames at a frozen time through its swapchain and saves the last one; it must
# match `vkphong render` of the same time and size (same renderer) within 3/255 on 99.9% of the
# pixels. Both at 4 samples (MSAA, the viewer's default where supported): the multisampled path of
# each. The panel is off (its own test is panel_check.cmake). Validation is on for both: each must
# exit 0 and print no validation message.
#   cmake -DVKPHONG=<exe> -DOUT=<prefix> [-DVIEW_ARGS=a;b] [-DRENDER_ARGS=a;b] [-DEXPECT_STDERR=regex]
#         [-DPLAIN_MUST_DIFFER=ON] -P view_matches_render.cmake
# RENDER_ARGS name what the render draws (a model, a --scene) where the viewer's hooks changed it;
# PLAIN_MUST_DIFFER: the plain default render must then differ, so the match proves the change.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)
set(size 320x180)
execute_process(COMMAND xvfb-run -a "${VKPHONG}" view --validation --size ${size} --samples 4 --panel off --time 2
                        --frames 8 --screenshot "${OUT}_view.png" ${VIEW_ARGS}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "view exited ${code}:\n${out}${err}")
endif()
fail_on_validation_messages("${out}${err}" "view")
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "the viewer's stderr does not match '${EXPECT_STDERR}':\n${err}")
endif()

# render(OUTPUT ARGS...): the headless frame at the viewer's time, size and sample count.
function(render output)
  execute_process(COMMAND "${VKPHONG}" render --validation --size ${size} --samples 4 --time 2 -o "${output}" ${ARGN}
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "render exited ${code}:\n${out}${err}")
  endif()
  fail_on_validation_messages("${out}${err}" "render")
endfunction()

# compare(CODE_VAR OUTPUT_VAR OTHER): the viewer's screenshot against OTHER.
function(compare code_var output_var other)
  execute_process(COMMAND "${VKPHONG}" diff "${OUT}_view.png" "${other}" --threshold 3 --max-bad-share 0.001
                          --heatmap "${OUT}_heatmap.png"
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${code_var} ${code} PARENT_SCOPE)
  set(${output_var} "${out}${err}" PARENT_SCOPE)
endfunction()

render("${OUT}_render.png" ${RENDER_ARGS})
compare(code out "${OUT}_render.png")
if(NOT code EQUAL 0)
  message(FATAL_ERROR "viewer screenshot differs from render (heatmap ${OUT}_heatmap.png):\n${out}")
endif()
if(PLAIN_MUST_DIFFER)
  render("${OUT}_plain.png")
  compare(code out "${OUT}_plain.png")
  if(NOT code EQUAL 1)
    message(FATAL_ERROR "the viewer's screenshot matches the plain render too, so the match above proves "
                        "nothing (diff exited ${code}):\n${out}")
  endif()
endif()
