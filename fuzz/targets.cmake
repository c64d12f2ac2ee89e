# The fuzz targets, shared by the libFuzzer build (fuzz/CMakeLists.txt) and the replay tests of the
# normal build (tests/cmake/fuzz.cmake), so both always compile the same target sources.
set(VKPHONG_FUZZ_TARGETS gltf_glb gltf_json scene_file png obj texture output_pattern folder_diff batch_file hdr)
set(VKPHONG_FUZZ_DIR ${CMAKE_SOURCE_DIR}/fuzz)
# The targets over command code compile only the app files they test: the app library would bring
# the renderer and the window system into every fuzz build.
set(VKPHONG_FUZZ_APP_SOURCES_output_pattern frame_output.cpp)
set(VKPHONG_FUZZ_APP_SOURCES_folder_diff dir_diff.cpp diff_thresholds.cpp)
set(VKPHONG_FUZZ_APP_SOURCES_batch_file batch_jobs.cpp option_values.cpp printable.cpp frame_output.cpp)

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
  list(TRANSFORM VKPHONG_FUZZ_APP_SOURCES_${target} PREPEND ${CMAKE_SOURCE_DIR}/src/app/ OUTPUT_VARIABLE app)
  add_executable(${exe} ${VKPHONG_FUZZ_DIR}/fuzz_${target}.cpp ${app} ${ARGN})
  target_link_libraries(${exe} PRIVATE vkphong_fuzz_support)
  if(app)
    # app headers name vk's types (SceneOptions holds context options): headers only, no device.
    target_include_directories(${exe} PRIVATE ${VKPHONG_LAYER_INCLUDE}/app ${VKPHONG_LAYER_INCLUDE}/vk)
    target_link_libraries(${exe} PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json Vulkan::Headers)
  endif()
endfunction()
