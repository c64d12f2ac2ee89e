# The viewer presents frames at a frozen time through its swapchain and saves the last one; it must
# match `vkphong render` of the same time and size (same renderer) within 3/255 on 99.9% of the
# pixels. Both at 4 samples (MSAA, the viewer's default where supported): the multisampled path of
# each. Validation is on for both: each must exit 0 and print no validation message.
#   cmake -DVKPHONG=<exe> -DOUT=<prefix> [-DVIEW_ARGS=a;b] [-DEXPECT_STDERR=regex] -P view_matches_render.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/validation_messages.cmake)
set(size 320x180)
execute_process(COMMAND xvfb-run -a "${VKPHONG}" view --validation --size ${size} --samples 4 --time 2 --frames 8
                        --screenshot "${OUT}_view.png" ${VIEW_ARGS}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "view exited ${code}:\n${out}${err}")
endif()
fail_on_validation_messages("${out}${err}" "view")
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "the viewer's stderr does not match '${EXPECT_STDERR}':\n${err}")
endif()
execute_process(COMMAND "${VKPHONG}" render --validation --size ${size} --samples 4 --time 2 -o "${OUT}_render.png"
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "render exited ${code}:\n${out}${err}")
endif()
fail_on_validation_messages("${out}${err}" "render")
execute_process(COMMAND "${VKPHONG}" diff "${OUT}_view.png" "${OUT}_render.png" --threshold 3 --max-bad-share 0.001
                        --heatmap "${OUT}_heatmap.png"
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "viewer screenshot differs from render (heatmap ${OUT}_heatmap.png):\n${out}${err}")
endif()
