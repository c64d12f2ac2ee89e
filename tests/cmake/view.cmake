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
  if(driver)
    set_tests_properties(${name} PROPERTIES LABELS driver.${driver} ENVIRONMENT VK_ICD_FILENAMES=${VKPHONG_ICD_${driver}})
  endif()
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
add_test(NAME view.no_display
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=4 "-DEXPECT_STDERR_TEXT=vkphong view needs a display"
          -P ${VKPHONG_EXPECT}
          -- ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY ${VKPHONG_EXE} view --frames 1)
set_tests_properties(view.shader_reload PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 120)
if(NOT VKPHONG_SHADER_RELOAD)
  set_tests_properties(view.shader_reload PROPERTIES DISABLED TRUE) # the build has no glslang library
endif()
