# `vkphong info`: the container, extensions and compression lines of generated files, then a
# corpus model as text and JSON, and the exact one-line error (exit 2) for a rejected one.
set(INFO_GENERATED ${CMAKE_CURRENT_SOURCE_DIR}/data/spec_rules)
add_test(NAME info.extensions_text
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=0
          "-DEXPECT_STDOUT_TEXT=\nformat: glTF\nextensions used: KHR_mesh_quantization KHR_texture_transform\nextensions required: KHR_mesh_quantization\ncompression: quantization\nnodes: "
          -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} info ${INFO_GENERATED}/quantized_with_extensions.gltf)
add_test(NAME info.extensions_json
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=0
          "-DEXPECT_STDOUT_TEXT=\"compression\": [\n    \"quantization\"\n  ],\n  \"counts\": {"
          -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} info --json ${INFO_GENERATED}/quantized_with_extensions.gltf)
add_test(NAME info.extensions_json_lists
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=0
          "-DEXPECT_STDOUT_TEXT=\"extensions\": {\n    \"required\": [\n      \"KHR_mesh_quantization\"\n    ],\n    \"used\": [\n      \"KHR_mesh_quantization\",\n      \"KHR_texture_transform\"\n    ]\n  },\n  \"format\": \"glTF\","
          -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} info --json ${INFO_GENERATED}/quantized_with_extensions.gltf)
add_test(NAME info.glb_no_extensions
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=0
          "-DEXPECT_STDOUT_TEXT=\nformat: GLB\nextensions used: none\nextensions required: none\ncompression: none\n"
          -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} info ${INFO_GENERATED}/glb.glb)

if(NOT VKPHONG_CORPUS_DIR)
  vkphong_left_out(info.box_textured_* info.generated_tangents info.rejects_*)
  return()
endif()
set(INFO_CORPUS ${VKPHONG_CORPUS_DIR})

# vkphong_info_test(NAME CODE CHECK MODEL [OPTIONS...]): `vkphong info [OPTIONS] MODEL` exits CODE
# and passes CHECK, an expect_run.cmake -D argument.
function(vkphong_info_test name code check model)
  add_test(NAME info.${name}
           COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=${code} "${check}" -P ${VKPHONG_EXPECT}
                   -- ${VKPHONG_EXE} info ${ARGN} ${INFO_CORPUS}/${model})
endfunction()

vkphong_info_test(box_textured_text 0
  "-DEXPECT_STDOUT=nodes: [0-9]+, meshes: 1, primitives: 1, draws: 1, vertices: 24, triangles: 12\n.*textures: 1\n"
  valid/assimp_BoxTextured-glTF/BoxTextured.gltf)
vkphong_info_test(box_textured_json 0
  "-DEXPECT_STDOUT=\"meshes\": 1,.*\"triangles\": 12,.*\"vertices\": 24.*\"maps\": \\[[^]]*\"diffuse\""
  valid/assimp_BoxTextured-glTF/BoxTextured.gltf --json)
vkphong_info_test(generated_tangents 0 "-DEXPECT_STDOUT_TEXT=tangents generated"
  valid/gen_mirrored_uvs_normalmap_no_tangents/mirrored_uvs_normalmap_no_tangents.gltf)
vkphong_info_test(rejects_out_of_range_index 2
  "-DEXPECT_STDERR_TEXT=error: IndexOutOfRange.gltf: meshes[0].primitives[0].indices: index 255 >= vertex count 24"
  invalid/assimp_IndexOutOfRange/IndexOutOfRange.gltf)
vkphong_info_test(rejects_path_traversal 2 "-DEXPECT_STDERR=^error: uri_path_traversal.gltf: buffers\\[0\\].uri: "
  invalid/gen_uri_path_traversal/uri_path_traversal.gltf)
