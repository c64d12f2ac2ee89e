# The viewer's panel under Xvfb: drawn only inside its rectangle; its edits saved as a
# scene file that `render` draws as the viewer did; dropped files open (and a bad one keeps the model).
add_executable(panel_rect_check ${CMAKE_CURRENT_SOURCE_DIR}/tools/panel_rect_check.cpp)
target_link_libraries(panel_rect_check PRIVATE vkphong_image)

set(PANEL_OUT ${CMAKE_CURRENT_BINARY_DIR}/panel)
file(MAKE_DIRECTORY ${PANEL_OUT})
add_test(NAME view.panel_only_in_its_rectangle
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DCHECK=$<TARGET_FILE:panel_rect_check> -DOUT=${PANEL_OUT}/rect
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/panel_check.cmake)
add_test(NAME view.panel_only_in_its_rectangle_1_sample
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DCHECK=$<TARGET_FILE:panel_rect_check>
          -DOUT=${PANEL_OUT}/rect_1 -DSAMPLES=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/panel_check.cmake)
# The test edits (lights, attenuation, spot cone, background, shininess, Blinn) after frame 1, saved
# after frame 3; the last frame must match the headless render of the saved file, and not the plain one.
add_test(NAME view.save_scene_round_trip
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DOUT=${PANEL_OUT}/saved -DPLAIN_MUST_DIFFER=ON
          "-DVIEW_ARGS=--panel-edits-at=1;--save-scene-at=3:${PANEL_OUT}/saved.json"
          "-DRENDER_ARGS=--scene;${PANEL_OUT}/saved.json"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/view_matches_render.cmake)
set(PANEL_DROPPED ${CMAKE_SOURCE_DIR}/tests/data/obj_models/panel.gltf)
add_test(NAME view.drop_opens_model
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DOUT=${PANEL_OUT}/dropped -DPLAIN_MUST_DIFFER=ON
          "-DVIEW_ARGS=--drop-at=2:${PANEL_DROPPED}" "-DRENDER_ARGS=${PANEL_DROPPED}" "-DEXPECT_STDERR=opening "
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/view_matches_render.cmake)
add_test(NAME view.drop_bad_file_keeps_model
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DOUT=${PANEL_OUT}/dropped_bad
          "-DVIEW_ARGS=--drop-at=2:${CMAKE_SOURCE_DIR}/README.md"
          "-DEXPECT_STDERR=error: [^\n]*README.md[^\n]*keeping the previous scene"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/view_matches_render.cmake)
set_tests_properties(view.panel_only_in_its_rectangle view.panel_only_in_its_rectangle_1_sample
                     view.save_scene_round_trip view.drop_opens_model
                     view.drop_bad_file_keeps_model PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 120)
vkphong_twin(view.panel_only_in_its_rectangle view.panel_only_in_its_rectangle_1_sample
             view.save_scene_round_trip view.drop_opens_model view.drop_bad_file_keeps_model)
