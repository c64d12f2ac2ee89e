# OBJ models on the command line: `info` as text and JSON, the one-line error for a bad
# line, the warning and fallback for a missing map. Models from tests/data/obj_models/.
set(OBJ_MODELS ${CMAKE_SOURCE_DIR}/tests/data/obj_models)

add_test(NAME obj.info_text
         COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=0
                 "-DEXPECT_STDOUT=meshes: 2, primitives: 2, draws: 2, vertices: 17, triangles: 7\n.*tangents generated\n.*\"textured\": phong, maps: diffuse specular normal\n  \\[1\\] \"glass\": phong, maps: none\n.*\"textures/normal.png\": 64x64, linear, file textures/normal.png"
                 -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} info ${OBJ_MODELS}/panel.obj)
add_test(NAME obj.info_json
         COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=0
                 "-DEXPECT_STDOUT=\"maps\": \\[\n +\"diffuse\",\n +\"specular\",\n +\"normal\"\n +\\],\n +\"name\": \"textured\",\n +\"workflow\": \"phong\""
                 -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} info --json ${OBJ_MODELS}/panel.obj)
add_test(NAME obj.bad_index
         COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2 -DEXPECT_NO_FILE=${CMAKE_CURRENT_BINARY_DIR}/obj_bad_index.png
                 "-DEXPECT_STDERR=^error: bad_index.obj: line 5: '4': vertex 4 does not exist \\(the file has 3\\)\n$"
                 -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} render ${OBJ_MODELS}/bad_index.obj --validation
                 -o ${CMAKE_CURRENT_BINARY_DIR}/obj_bad_index.png)
add_test(NAME obj.missing_map
         COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=0
                 "-DEXPECT_STDERR_TEXT=warning: missing_map.mtl: material 'm': map_Kd: cannot read 'textures/nowhere.png'; using a neutral 1x1 image"
                 -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} render ${OBJ_MODELS}/missing_map.obj --size 64x64 --validation
                 -o ${CMAKE_CURRENT_BINARY_DIR}/obj_missing_map.png)
