# Resource limits and hostile arguments: input that claims more than the loader allows
# (accessor count, image size, node count, nesting depth) and out-of-range command-line values
# must each end in exit 2 with one error line, quickly, never a crash, a hang or a PNG.
set(LIMITS_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data/limits)
set(LIMITS_OUT ${CMAKE_CURRENT_BINARY_DIR}/limits)
file(MAKE_DIRECTORY ${LIMITS_OUT})

# vkphong_limit_test(NAME MESSAGE COMMAND...): COMMAND (vkphong's arguments) must exit 2 with
# MESSAGE on stderr within 30 s (the limits are checked before anything large is allocated, so
# every one of these takes milliseconds).
function(vkphong_limit_test name message)
  add_test(NAME limits.${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2 "-DEXPECT_STDERR_TEXT=${message}"
            -DEXPECT_NO_FILE=${LIMITS_OUT}/${name}.png -P ${VKPHONG_EXPECT} -- ${VKPHONG_EXE} ${ARGN})
  set_tests_properties(limits.${name} PROPERTIES TIMEOUT 30)
endfunction()

# vkphong_model_limit_test(NAME MODEL MESSAGE): both `info` and `render` refuse MODEL.
function(vkphong_model_limit_test name model message)
  vkphong_limit_test(${name}.info "${message}" info ${model})
  vkphong_limit_test(${name}.render "${message}" render ${model} -o ${LIMITS_OUT}/${name}.render.png)
  # render makes the device while the model loads: on every driver it is let go cleanly.
  vkphong_twin(limits.${name}.render)
endfunction()

# 4e9 VEC3 floats (48 GB) over a 36-byte buffer.
vkphong_model_limit_test(accessor_count ${LIMITS_DATA}/huge_accessor_count.gltf
  "error: huge_accessor_count.gltf: accessors[0]: needs 48000000000 bytes")
# 30 million zero positions (an accessor without a bufferView): 360 MB of accessor data, within
# max_total_bytes, but 2.16 GB as vertices; refused before the vertices are allocated.
vkphong_model_limit_test(zero_accessor_vertices ${LIMITS_DATA}/huge_zero_accessor.gltf
  "error: huge_zero_accessor.gltf: meshes[0].primitives[0]: 30000000 vertices and 30000000 indices take the model's vertices and indices over the limit of 2147483648 bytes")
# Three images of 16384x10000 (one 69-byte PNG header, named three times): 1.83 GiB of pixels, under
# the limit, but 2.44 GiB with the mip chain each keeps; refused from the headers, before decoding.
vkphong_model_limit_test(image_mips ${LIMITS_DATA}/three_tall_images.gltf
  "error: three_tall_images.gltf: images[2]: decoded images with their mips, image files and buffers exceed the limit of 2147483648 bytes")
# One mesh of 300,000 zero positions (20 KB of JSON) drawn by 400 nodes: 120 million vertices a
# frame, over max_drawn_vertices; refused while the draws are made, before rendering.
vkphong_model_limit_test(drawn_vertices ${LIMITS_DATA}/instanced_vertices.gltf
  "error: instanced_vertices.gltf: nodes[66].mesh: the scene draws more than 100000000 vertices a frame with this node (a mesh is drawn again by every node that uses it)")
# A 65-byte grayscale PNG whose header says 32768x32768: over max_image_pixels (16384^2), refused
# from the header before any pixel memory is allocated.
vkphong_model_limit_test(image_pixels ${LIMITS_DATA}/huge_gray_image.gltf
  "error: huge_gray_image.gltf: images[0]: 32768x32768 pixels exceed the limit of 268435456")
# 1048577 nodes, one over max_nodes. Written at configure time (3 MB of "{}," is not worth
# keeping in the repository).
set(LIMITS_MANY_NODES ${LIMITS_OUT}/many_nodes.gltf)
if(NOT EXISTS ${LIMITS_MANY_NODES})
  string(REPEAT "{}," 1048576 nodes)
  file(WRITE ${LIMITS_MANY_NODES} "{\"asset\":{\"version\":\"2.0\"},\"nodes\":[${nodes}{}]}\n")
endif()
vkphong_model_limit_test(node_count ${LIMITS_MANY_NODES}
  "error: many_nodes.gltf: nodes: 1048577 nodes, over the limit of 1048576")
# 50000 nested arrays in "extras": tinygltf copies extras recursively and overflowed the stack.
vkphong_model_limit_test(json_depth ${CMAKE_CURRENT_SOURCE_DIR}/fuzz-regressions/gltf_json/deep_extras.gltf
  "error: deep_extras.gltf: JSON: nested deeper than 64 levels")

# The RGBA PNG whose header says 65536x65536: `vkphong diff` refuses it from the header.
vkphong_limit_test(png_header.diff "error: ${LIMITS_DATA}/huge_image.png: image too large (65536x65536"
  diff ${LIMITS_DATA}/huge_image.png ${CMAKE_CURRENT_SOURCE_DIR}/data/diff/reference.png)
# The same PNG as a model's texture: libspng reads the header, and the size is over the loader's
# max_image_pixels, so the model is refused before any pixel memory exists.
vkphong_model_limit_test(png_header.model ${LIMITS_DATA}/huge_image.gltf
  "error: huge_image.gltf: images[0]: 65536x65536 pixels exceed the limit of 268435456")

# Hostile arguments: each is refused by the command line, before a model or a device is touched.
vkphong_limit_test(args.size_zero "error: --size: 0x0 is out of range" render --size 0x0
  -o ${LIMITS_OUT}/args.size_zero.png)
vkphong_limit_test(args.size_huge "error: --size: 100000x100000 is out of range" render --size 100000x100000
  -o ${LIMITS_OUT}/args.size_huge.png)
vkphong_limit_test(args.size_text "error: --size: expected WxH" render --size abc
  -o ${LIMITS_OUT}/args.size_text.png)
vkphong_limit_test(args.time_nan "error: --time:" render --time nan -o ${LIMITS_OUT}/args.time_nan.png)
vkphong_limit_test(args.time_overflow "error: --time:" render --time 1e400
  -o ${LIMITS_OUT}/args.time_overflow.png)
vkphong_limit_test(args.frames_zero "error: --frames:" render --frames 0 -o ${LIMITS_OUT}/args.frames_zero.png)
vkphong_limit_test(args.fps_negative "error: --fps:" render --fps -1 --frames 2
  -o ${LIMITS_OUT}/args.fps_negative.png)
vkphong_limit_test(args.fps_nan "error: --fps:" render --fps nan --frames 2 -o ${LIMITS_OUT}/args.fps_nan.png)

# Memory that grows with references: many images naming one large file read it once.
add_test(NAME limits.image_file_references
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/image_refs_memory.sh ${VKPHONG_EXE} ${LIMITS_OUT}/image_refs)
set_tests_properties(limits.image_file_references PROPERTIES PASS_REGULAR_EXPRESSION "PASS: ")
# A small image whose compressed data inflates without end is decoded as far as its header asks.
add_test(NAME limits.png_inflate_bomb
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/png_bomb_check.sh ${VKPHONG_EXE} ${LIMITS_OUT}/png_bomb)
set_tests_properties(limits.png_inflate_bomb PROPERTIES PASS_REGULAR_EXPRESSION "PASS: ")
# Large textures inside the limits: render peaks under 2x max_total_bytes, and batch frees one
# job's model before the next loads. Release only: under ASan the shadow memory and quarantine are
# not the program's.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND NOT VKPHONG_SANITIZE)
  add_test(NAME limits.texture_memory
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/texture_memory_check.py ${VKPHONG_EXE}
            ${LIMITS_OUT}/texture_memory)
  set_tests_properties(limits.texture_memory PROPERTIES PASS_REGULAR_EXPRESSION "PASS: " TIMEOUT 300 LABELS slow)
endif()
