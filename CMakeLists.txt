cmake_minimum_required(VERSION 3.25)
project(vkphong VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(VKPHONG_WERROR "Treat warnings as errors" ON)
option(VKPHONG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Vulkan structs are written `VkFooInfo info{VK_STRUCTURE_TYPE_FOO_INFO};`, zeroing the rest on
# purpose; GCC 12's -Wrestrict misfires inside libstdc++'s std::string at -O3 (GCC bug 105329).
add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(VKPHONG_WERROR)
  add_compile_options(-Werror)
endif()
if(VKPHONG_SANITIZE)
  # -fno-sanitize=vptr: Debian's glslang is built without RTTI, so UBSan's vptr check cannot link.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Vulkan REQUIRED)
find_package(glfw3 REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(glslang REQUIRED) # the library, for the viewer's shader hot reload
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# --- Shaders: GLSL -> SPIR-V as C arrays in the build tree, embedded in the executable. ---
set(SHADER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/shaders_glsl)
set(SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/shaders)
file(GLOB SHADER_SOURCES CONFIGURE_DEPENDS ${SHADER_DIR}/*.vert ${SHADER_DIR}/*.frag)
file(GLOB SHADER_HEADERS CONFIGURE_DEPENDS ${SHADER_DIR}/*.h ${SHADER_DIR}/*.glsl)
set(SHADER_SPV_HEADERS)
foreach(src ${SHADER_SOURCES})
  get_filename_component(name ${src} NAME)
  string(REPLACE "." "_" var ${name})
  set(out ${SHADER_OUT}/${name}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SHADER_OUT}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 -I${SHADER_DIR} --vn spv_${var} -o ${out} ${src}
    DEPENDS ${src} ${SHADER_HEADERS}
    COMMENT "glslangValidator ${name}"
    VERBATIM)
  list(APPEND SHADER_SPV_HEADERS ${out})
endforeach()
add_custom_target(vkphong_shaders DEPENDS ${SHADER_SPV_HEADERS})

# --- Libraries, one per layer of the architecture (shared/DESIGN.md). ---
file(GLOB SCENE_SOURCES CONFIGURE_DEPENDS src/scene/*.cpp)
add_library(vkphong_scene STATIC ${SCENE_SOURCES})
target_include_directories(vkphong_scene PUBLIC src shaders_glsl)
target_link_libraries(vkphong_scene PUBLIC glm::glm PRIVATE tinygltf nlohmann_json::nlohmann_json PkgConfig::STB Threads::Threads)
target_compile_definitions(vkphong_scene PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)

file(GLOB IMAGE_SOURCES CONFIGURE_DEPENDS src/image/*.cpp)
add_library(vkphong_image STATIC ${IMAGE_SOURCES})
target_include_directories(vkphong_image PUBLIC src)
target_link_libraries(vkphong_image PUBLIC vkphong_scene PRIVATE PkgConfig::STB ZLIB::ZLIB)

file(GLOB VK_SOURCES CONFIGURE_DEPENDS src/vk/*.cpp)
add_library(vkphong_vk STATIC ${VK_SOURCES})
target_include_directories(vkphong_vk PUBLIC src)
target_link_libraries(vkphong_vk PUBLIC Vulkan::Vulkan)

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS src/render/*.cpp)
add_library(vkphong_render STATIC ${RENDER_SOURCES})
add_dependencies(vkphong_render vkphong_shaders)
target_include_directories(vkphong_render PUBLIC src PRIVATE ${SHADER_OUT})
target_link_libraries(vkphong_render PUBLIC vkphong_vk vkphong_scene)

file(GLOB APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/app/main.cpp)
add_library(vkphong_app STATIC ${APP_SOURCES})
target_include_directories(vkphong_app PUBLIC src)
target_link_libraries(vkphong_app PUBLIC vkphong_render vkphong_image glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits glfw CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::STB Threads::Threads)
target_compile_definitions(vkphong_app PRIVATE VKPHONG_VERSION="${PROJECT_VERSION}"
  VKPHONG_SOURCE_ASSET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets")

add_executable(vkphong src/app/main.cpp)
target_link_libraries(vkphong PRIVATE vkphong_app)

install(TARGETS vkphong RUNTIME DESTINATION bin)
install(DIRECTORY assets/ DESTINATION share/vkphong/assets)

# --- Fuzzing (issue 8): libFuzzer targets in fuzz/, clang only; tools/fuzz.sh builds and runs them.
option(VKPHONG_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(VKPHONG_FUZZ)
  add_subdirectory(fuzz)
endif()
# --- End of fuzzing block.

enable_testing()
add_subdirectory(tests)
