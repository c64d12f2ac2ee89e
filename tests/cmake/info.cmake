# `vkphong info`: a corpus model as text and JSON, and the exact one-line error (exit 2) for a
# rejected one. Every model here is from the corpus.
if(NOT VKPHONG_CORPUS_DIR)
  vkphong_left_out(info.*)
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
