# `vkphong info`: a corpus model as text and JSON, and the exact one-line error (exit 2) for a
# rejected one.
set(INFO_CORPUS ${VKPHONG_SHARED}/corpus)
set(INFO_EXPECT_FAILURE ${CMAKE_CURRENT_SOURCE_DIR}/tools/expect_failure.cmake)

add_test(NAME info.box_textured_text COMMAND ${VKPHONG_EXE} info ${INFO_CORPUS}/valid/assimp_BoxTextured-glTF/BoxTextured.gltf)
set_tests_properties(info.box_textured_text PROPERTIES PASS_REGULAR_EXPRESSION
  "nodes: [0-9]+, meshes: 1, primitives: 1, draws: 1, vertices: 24, triangles: 12\n.*textures: 1\n")

add_test(NAME info.box_textured_json
         COMMAND ${VKPHONG_EXE} info --json ${INFO_CORPUS}/valid/assimp_BoxTextured-glTF/BoxTextured.gltf)
set_tests_properties(info.box_textured_json PROPERTIES PASS_REGULAR_EXPRESSION
  "\"meshes\": 1,.*\"triangles\": 12,.*\"vertices\": 24.*\"maps\": \\[[^]]*\"diffuse\"")

add_test(NAME info.generated_tangents
         COMMAND ${VKPHONG_EXE} info ${INFO_CORPUS}/valid/gen_mirrored_uvs_normalmap_no_tangents/mirrored_uvs_normalmap_no_tangents.gltf)
set_tests_properties(info.generated_tangents PROPERTIES PASS_REGULAR_EXPRESSION "tangents generated")

add_test(NAME info.rejects_out_of_range_index
         COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2
                 "-DEXPECT_STDERR_TEXT=error: IndexOutOfRange.gltf: meshes[0].primitives[0].indices: index 255 >= vertex count 24"
                 -P ${INFO_EXPECT_FAILURE}
                 -- ${VKPHONG_EXE} info ${INFO_CORPUS}/invalid/assimp_IndexOutOfRange/IndexOutOfRange.gltf)

add_test(NAME info.rejects_path_traversal
         COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2 "-DEXPECT_STDERR=^error: uri_path_traversal.gltf: buffers\\[0\\].uri: "
                 -P ${INFO_EXPECT_FAILURE}
                 -- ${VKPHONG_EXE} info ${INFO_CORPUS}/invalid/gen_uri_path_traversal/uri_path_traversal.gltf)
