# Compressed glTF (../shared/corpus-ext/compressed, made with gltf-transform from corpus models):
# each compressed.NAME test renders the compressed file and its original at the same settings and
# requires them to match (tests/tools/match_check.cmake: PSNR >= 40 dB, SSIM >= 0.99). Left out
# without corpus-ext.

# One row per case: NAME|file under corpus-ext/compressed|its original under corpus/valid.
set(VKPHONG_COMPRESSED_MATCHES
  "DamagedHelmet_draco|DamagedHelmet_draco.glb|gdlynx_DamagedHelmet_gltf/DamagedHelmet.gltf"
  "BoxTextured_draco|BoxTextured_draco.glb|assimp_BoxTextured-glTF/BoxTextured.gltf"
  "2CylinderEngine_draco|2CylinderEngine_draco.glb|assimp_2CylinderEngine-glTF-Binary/2CylinderEngine.glb"
  "DamagedHelmet_meshopt|DamagedHelmet_meshopt.glb|gdlynx_DamagedHelmet_gltf/DamagedHelmet.gltf"
  "BoxTextured_meshopt|BoxTextured_meshopt.glb|assimp_BoxTextured-glTF/BoxTextured.gltf"
  "2CylinderEngine_meshopt_high|2CylinderEngine_meshopt_high.glb|assimp_2CylinderEngine-glTF-Binary/2CylinderEngine.glb"
  "AnimatedMorphCube_meshopt|AnimatedMorphCube_meshopt.glb|assimp_AnimatedMorphCube/AnimatedMorphCube.gltf"
  "DamagedHelmet_webp|DamagedHelmet_webp.glb|gdlynx_DamagedHelmet_gltf/DamagedHelmet.gltf"
  "BoxTextured_webp|BoxTextured_webp.glb|assimp_BoxTextured-glTF/BoxTextured.gltf"
)

set(names)
foreach(row ${VKPHONG_COMPRESSED_MATCHES})
  string(REPLACE "|" ";" fields "${row}")
  list(GET fields 0 name)
  list(APPEND names compressed.${name})
endforeach()
vkphong_needs_corpus(${names}) # without a corpus, named in the one "No test corpus" line
if(NOT VKPHONG_CORPUS_DIR)
  return()
endif()
if(NOT VKPHONG_CORPUS_EXT_DIR)
  list(LENGTH names count)
  string(JOIN ", " names ${names})
  message(NOTICE "No corpus-ext (${VKPHONG_CORPUS_DIR}/../corpus-ext has no MANIFEST.tsv), so these ${count} "
                 "compressed-vs-original tests are left out: ${names}")
  return()
endif()

foreach(row ${VKPHONG_COMPRESSED_MATCHES})
  string(REPLACE "|" ";" fields "${row}")
  list(GET fields 0 name)
  list(GET fields 1 compressed)
  list(GET fields 2 original)
  add_test(NAME compressed.${name}
           COMMAND ${CMAKE_COMMAND} -DVKPHONG_EXE=${VKPHONG_EXE} -DNAME=${name}
                   -DCOMPRESSED=${VKPHONG_CORPUS_EXT_DIR}/compressed/${compressed}
                   -DORIGINAL=${VKPHONG_CORPUS_DIR}/valid/${original}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/compressed -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/match_check.cmake)
  set_tests_properties(compressed.${name} PROPERTIES TIMEOUT 120 LABELS corpus_ext)
  vkphong_twin(compressed.${name})
endforeach()
