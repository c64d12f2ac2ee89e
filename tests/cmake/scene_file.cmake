# End-to-end checks of the scene file contract (docs/scene-file.md): a bad scene makes
# `vkphong render` exit 2 with one line naming the file and the key, and write no PNG. The scene
# file is parsed before the model is loaded or a device is opened, so these need no GPU.
set(VKPHONG_BAD_SCENES ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes_bad)

# vkphong_bad_scene_test(NAME MESSAGE): renders with data/scenes_bad/NAME.json, which must fail
# with "error: <that file>: MESSAGE".
function(vkphong_bad_scene_test name message)
  set(scene ${VKPHONG_BAD_SCENES}/${name}.json)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/scene_file_${name}.png)
  add_test(NAME scene_file.${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2 "-DEXPECT_STDERR_TEXT=error: ${scene}: ${message}"
            -DEXPECT_NO_FILE=${output} -P ${VKPHONG_EXPECT}
            -- ${VKPHONG_EXE} render --scene ${scene} -o ${output})
  set_tests_properties(scene_file.${name} PROPERTIES TIMEOUT 60)
endfunction()

vkphong_bad_scene_test(unknown_key "camra: unknown key")
vkphong_bad_scene_test(wrong_type "points[1].linear: expected a number, got string")
# nlohmann reports where it stopped: the end of the key that follows the missing comma.
vkphong_bad_scene_test(invalid_json "invalid JSON at line 4, column 15")
vkphong_bad_scene_test(bad_version "version: must be 1")
vkphong_bad_scene_test(bad_fov "camera.fov_deg: must be > 0 and < 180")
vkphong_bad_scene_test(bad_cone "spot.outer_cutoff_deg: must be >= cutoff_deg")
vkphong_bad_scene_test(bad_shading "shading: expected phong, blinn or pbr")
vkphong_bad_scene_test(bad_vector "background: expected an array of 3 numbers")
vkphong_bad_scene_test(negative_colour "directional.diffuse[1]: must be >= 0")
vkphong_bad_scene_test(deep_nesting "nested deeper than 64 levels")
vkphong_bad_scene_test(too_many_points "points: at most 16 point lights")
# The shadow map's size is checked before anything is allocated.
vkphong_bad_scene_test(bad_shadow_map_size "shadows.map_size: must be a whole number from 16 to 8192")
vkphong_bad_scene_test(bad_shadow_key "shadows.soft: unknown key")
vkphong_bad_scene_test(bad_shadow_filter "shadows.filter_radius: must be <= 8")
vkphong_bad_scene_test(bad_point_shadow_map_size "shadows.point_map_size: must be a whole number from 16 to 1024")
# No such file in data/scenes_bad: the unreadable-file path.
vkphong_bad_scene_test(missing "cannot open file")
