# The fuzz targets, shared by the libFuzzer build (fuzz/CMakeLists.txt) and the replay tests of the
# normal build (tests/cmake/fuzz.cmake), so both always compile the same target sources.
set(VKPHONG_FUZZ_TARGETS gltf_glb gltf_json scene_file png obj texture)
set(VKPHONG_FUZZ_DIR ${CMAKE_SOURCE_DIR}/fuzz)

# Helpers of all targets: writing the input to a file, loading bytes as a model. Defined once,
# whichever of the two includes comes first.
if(NOT TARGET vkphong_fuzz_support)
  add_library(vkphong_fuzz_support STATIC ${VKPHONG_FUZZ_DIR}/fuzz_input_file.cpp
              ${VKPHONG_FUZZ_DIR}/fuzz_gltf_common.cpp)
  target_include_directories(vkphong_fuzz_support PUBLIC ${VKPHONG_FUZZ_DIR})
  target_link_libraries(vkphong_fuzz_support PUBLIC vkphong_image vkphong_scene)
endif()

# vkphong_fuzz_executable(EXE TARGET [SOURCES...]): target TARGET's entry point plus SOURCES
# (a main(), or none when libFuzzer provides it).
function(vkphong_fuzz_executable exe target)
  add_executable(${exe} ${VKPHONG_FUZZ_DIR}/fuzz_${target}.cpp ${ARGN})
  target_link_libraries(${exe} PRIVATE vkphong_fuzz_support)
endfunction()
