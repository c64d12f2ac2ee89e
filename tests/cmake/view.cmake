# The windowed viewer under Xvfb, lavapipe presenting to X11.
set(VIEW_OUT ${CMAKE_CURRENT_BINARY_DIR}/view)
file(MAKE_DIRECTORY ${VIEW_OUT})

add_test(NAME view.screenshot_matches_render
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DOUT=${VIEW_OUT}/plain
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/view_matches_render.cmake)
# Resizes (smaller, then back) and a minimise/restore in the middle of the run: the viewer keeps
# presenting, recreates its swapchain, and the last frame still matches the headless render.
add_test(NAME view.resize_and_minimise
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DOUT=${VIEW_OUT}/resized
          "-DVIEW_ARGS=--resize-at=1:200x120;--resize-at=3:333x211;--resize-at=5:320x180;--iconify-at=6"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/view_matches_render.cmake)
# Ctrl+R mid-run recompiles the checkout's shaders through the glslang library; the frames after
# it come from the reloaded pipelines and still match the embedded shaders' headless render.
add_test(NAME view.shader_reload
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DOUT=${VIEW_OUT}/reloaded
          "-DVIEW_ARGS=--shader-dir=${CMAKE_SOURCE_DIR}/shaders_glsl;--reload-shaders-at=2"
          -DEXPECT_STDERR=shaders\ reloaded -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/view_matches_render.cmake)
# PBR shading through the swapchain (the viewer reads every map, since B can switch to it): the
# screenshot matches the headless PBR render, and not the Phong one.
add_test(NAME view.pbr_matches_render
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DOUT=${VIEW_OUT}/pbr "-DVIEW_ARGS=--shading=pbr"
          "-DRENDER_ARGS=--shading;pbr" -DPLAIN_MUST_DIFFER=ON
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/view_matches_render.cmake)
# The same lit by an environment: the viewer computes its maps as the headless session does.
set(VIEW_SKY ${CMAKE_CURRENT_SOURCE_DIR}/data/environments/sky.hdr)
add_test(NAME view.environment_matches_render
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DOUT=${VIEW_OUT}/environment
          "-DVIEW_ARGS=--shading=pbr;--environment=${VIEW_SKY}" "-DRENDER_ARGS=--shading;pbr;--environment;${VIEW_SKY}"
          -DPLAIN_MUST_DIFFER=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/view_matches_render.cmake)
add_test(NAME view.no_display
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=4 "-DEXPECT_STDERR_TEXT=vkphong view needs a display"
          -P ${VKPHONG_EXPECT}
          -- ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY ${VKPHONG_EXE} view --frames 1)
# xvfb-run -a picks a free display number by probing, which races when two start at once.
set_tests_properties(view.screenshot_matches_render view.resize_and_minimise view.shader_reload view.pbr_matches_render
                     view.environment_matches_render PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 120)
if(NOT VKPHONG_SHADER_RELOAD)
  set_tests_properties(view.shader_reload PROPERTIES DISABLED TRUE) # the build has no glslang library
endif()
