# Animation on the command line (the generated models of tests/data/animation): --animation names
# one the model has or is refused with one line, and a frame of a --frames sequence has the bytes
# of the same --time rendered on its own.
set(ANIMATION_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data/animation)
set(ANIMATION_OUT ${CMAKE_CURRENT_BINARY_DIR}/animation)
file(MAKE_DIRECTORY ${ANIMATION_OUT})
add_test(NAME animation.unknown_name
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2
          "-DEXPECT_STDERR_TEXT=error: --animation: no animation named 'walk' (the model has 'slide', 'rise')"
          -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} render ${ANIMATION_DATA}/translate_linear.gltf --animation walk
          --size 8x8 -o ${ANIMATION_OUT}/unknown_name.png)
add_test(NAME animation.index_out_of_range
  COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2
          "-DEXPECT_STDERR_TEXT=error: --animation: index 1 is out of range (the model has 1 animation)"
          -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} render ${ANIMATION_DATA}/rotate_170.gltf --animation 1
          --size 8x8 -o ${ANIMATION_OUT}/index_out_of_range.png)
add_test(NAME animation.frame_in_sequence_matches_alone
  COMMAND ${CMAKE_COMMAND} -DVKPHONG=${VKPHONG_EXE} -DMODEL=${ANIMATION_DATA}/rotate_170.gltf
          -DOUT=${ANIMATION_OUT}/sequence -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/animation_sequence.cmake)
vkphong_twin(animation.frame_in_sequence_matches_alone)
