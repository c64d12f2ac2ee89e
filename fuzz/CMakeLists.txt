# libFuzzer executables fuzz_<target> (VKPHONG_FUZZ=ON; tools/fuzz.sh builds and runs them).
# The libraries they test must carry coverage instrumentation too, which is a compile flag of the
# whole build: tools/fuzz.sh passes -fsanitize=fuzzer-no-link in CMAKE_CXX_FLAGS and turns on
# VKPHONG_SANITIZE for ASan and UBSan.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VKPHONG_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake)
# Compiled once (it is the slowest file of the build) and linked into every target.
add_library(vkphong_fuzz_deps OBJECT instrumented_deps.cpp)
target_link_libraries(vkphong_fuzz_deps PRIVATE tinygltf nlohmann_json::nlohmann_json PkgConfig::STB
                      tinyobjloader::tinyobjloader)
# stb_image's stbi__getn copies zero bytes from a null pointer on an empty IDAT chunk: undefined
# by the letter of memcpy's contract, harmless in practice, and not ours to change. ASan still
# checks every real access in stb.
target_compile_options(vkphong_fuzz_deps PRIVATE -fno-sanitize=nonnull-attribute)
foreach(target ${VKPHONG_FUZZ_TARGETS})
  vkphong_fuzz_executable(fuzz_${target} ${target} $<TARGET_OBJECTS:vkphong_fuzz_deps>)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
