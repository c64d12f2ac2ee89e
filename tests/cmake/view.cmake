# The windowed viewer under Xvfb, lavapipe presenting to X11.
set(VIEW_OUT ${CMAKE_CURRENT_BINARY_DIR}/view)
file(MAKE_DIRECTORY ${VIEW_OUT})

# view_matches_render_test(NAME DRIVER [VIEW_ARGS...]): the viewer's last frame, with VIEW_ARGS,
# against the headless render of the same frame (tests/tools/view_matches_render.cmake). With a
# DRIVER (not "", which is lavapipe) the test is DRIVER.NAME, and both renders are that driver's.
function(view_matches_render_test name driver)
  set(view_args)
  if(ARGN)
    string(JOIN "\\;" view_args ${ARGN}) # one -D argument holding a list
    set(view_args "-DVIEW_ARGS=${view_args}")
  endif()
  if(driver)
    set(name ${driver}.${name})
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DOUT=${VIEW_OUT}/${name} ${view_args}
                                -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/view_matches_render.cmake)
  # xvfb-run -a picks a free display number by probing, which races when two start at once.
  set_tests_properties(${name} PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 120)
  vkphong_on_driver("${driver}" ${name})
endfunction()

# Resizes (smaller, then back) and a minimise/restore in the middle of the run: the viewer keeps
# presenting, recreates its swapchain, and the last frame still matches the headless render.
foreach(driver "" ${VKPHONG_TWIN_DRIVERS})
  view_matches_render_test(view.screenshot_matches_render "${driver}")
  view_matches_render_test(view.resize_and_minimise "${driver}" --resize-at=1:200x120 --resize-at=3:333x211
                           --resize-at=5:320x180 --iconify-at=6)
endforeach()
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
# Time frozen and nothing touching it, the viewer presents no frame; a key typed through --key-at
# shows in the very next frame. Without the panel one frame per key, with it the panel's settling
# frames (3: app/viewer.cpp) per event; the start's frames are the same kind, one event's worth.
add_test(NAME view.idle_draws_nothing
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DOUT=${VIEW_OUT}/idle -DPANEL=off -DKEYS=1 -DAFTER=1
          -DMAX_START=2 "-DRENDER_ARGS=--lights;point,spot" -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/view_idle_check.cmake)
add_test(NAME view.idle_draws_nothing_with_panel
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DOUT=${VIEW_OUT}/idle_panel -DPANEL=on -DKEYS=n -DAFTER=3
          -DMAX_START=6 -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/view_idle_check.cmake)
# Timed hooks are checked with the rest of the command line, before any window opens.
foreach(bad "2:F" "x:p" "-1:p" "2" "inf:p" "2:ctrl+")
  string(MAKE_C_IDENTIFIER "${bad}" id)
  vkphong_cli_failure(view_key_at_${id} 2 "error: --key-at: expected SECONDS:KEY, e.g. 2.5:space"
    ${VKPHONG_EXE} view --key-at=${bad})
endforeach()
# A frame hook that does not parse is refused (it would never fire).
vkphong_cli_failure(view_drop_at_without_frame 2 "error: --drop-at: expected FRAME:PATH, e.g. 2:model.gltf"
  ${VKPHONG_EXE} view --drop-at=model.gltf)
vkphong_cli_failure(view_resize_at_zero 2 "error: --resize-at: expected FRAME:WxH, e.g. 3:800x600"
  ${VKPHONG_EXE} view --resize-at=2:0x100)
vkphong_cli_failure(view_quit_after_negative 2 "--quit-after: Value -1 not in range"
  ${VKPHONG_EXE} view --quit-after=-1)
# SIGTERM reaches a viewer asleep in its wait for events.
add_test(NAME view.idle_stops_on_sigterm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/view_signal_check.sh ${VKPHONG_EXE} ${VIEW_OUT}/signal)
set_tests_properties(view.shader_reload view.pbr_matches_render view.environment_matches_render
                     view.idle_draws_nothing view.idle_draws_nothing_with_panel view.idle_stops_on_sigterm
                     PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 120)
if(NOT VKPHONG_SHADER_RELOAD)
  set_tests_properties(view.shader_reload PROPERTIES DISABLED TRUE) # the build has no glslang library
endif()
vkphong_twin(view.shader_reload view.pbr_matches_render view.environment_matches_render
             view.idle_draws_nothing view.idle_draws_nothing_with_panel view.idle_stops_on_sigterm)
