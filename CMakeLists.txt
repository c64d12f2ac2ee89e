cmake_minimum_required(VERSION 3.25)
project(vkphong VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Off by default: a newer compiler than CI's may warn where GCC 12 does not, and that must not stop a
# build. tools/setup.sh and tools/test.sh (CI) turn it on.
option(VKPHONG_WERROR "Treat warnings as errors" OFF)
option(VKPHONG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VKPHONG_SHADER_RELOAD "The viewer's Ctrl+R recompiles the GLSL sources (links the glslang library)" ON)

# Warnings for the project's own code, target by target, so third-party code compiled here keeps
# its authors' choices. Vulkan structs are written `VkFooInfo info{VK_STRUCTURE_TYPE_FOO_INFO};`,
# zeroing the rest on purpose; GCC 12's -Wrestrict misfires inside libstdc++'s std::string at -O3
# (GCC bug 105329).
function(vkphong_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict> $<$<BOOL:${VKPHONG_WERROR}>:-Werror>)
endfunction()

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
if(VKPHONG_SHADER_RELOAD)
  find_package(glslang REQUIRED)
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# Compressed glTF (KHR_draco_mesh_compression, EXT_meshopt_compression, EXT_texture_webp) and
# the original program's OBJ models.
find_package(draco REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(tinyobjloader REQUIRED)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)
# Texture decoding: JPEG through libjpeg-turbo, PNG through libspng.
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
# The viewer's panel: Dear ImGui 1.86 and its GLFW backend, as Debian's libimgui-dev builds them.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# --- Shaders: GLSL -> SPIR-V as C arrays in the build tree, embedded in the executable. ---
set(SHADER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/shaders_glsl)
set(SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/shaders)
file(GLOB SHADER_SOURCES CONFIGURE_DEPENDS ${SHADER_DIR}/*.vert ${SHADER_DIR}/*.frag ${SHADER_DIR}/*.comp)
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

# --- Libraries, one per layer, lowest first: base, image, scene, vk, render, app. ---
# A layer's library exposes only its own headers: its public include directory, in the build tree,
# holds one link named after the layer, to src/<layer>. "vk/context.h" is therefore found only by
# code that links vkphong_vk (directly, or through a layer that passes it on), and a layer that
# includes a header of a layer it does not link fails to compile. tests "layers.*" check each pair.
set(VKPHONG_LAYER_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/layer-include)
set(VKPHONG_LAYERS base image scene vk render app)

# vkphong_layer(NAME [EXCLUDE FILE...]): library vkphong_NAME from src/NAME/**/*.cpp (subfolders
# included), less the files given; a layer with no sources is an INTERFACE library of headers.
function(vkphong_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" EXCLUDE)
  set(include_dir ${VKPHONG_LAYER_INCLUDE}/${name})
  file(MAKE_DIRECTORY ${include_dir})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/src/${name} ${include_dir}/${name} SYMBOLIC)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS src/${name}/*.cpp)
  foreach(file ${arg_EXCLUDE})
    list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/${file})
  endforeach()
  if(sources)
    add_library(vkphong_${name} STATIC ${sources})
    target_include_directories(vkphong_${name} PUBLIC ${include_dir})
    vkphong_warnings(vkphong_${name})
  else()
    add_library(vkphong_${name} INTERFACE)
    target_include_directories(vkphong_${name} INTERFACE ${include_dir})
  endif()
endfunction()

# The shader interface (shaders_glsl/interface.h), shared by the shaders, scene and render.
add_library(vkphong_interface INTERFACE)
target_include_directories(vkphong_interface INTERFACE shaders_glsl)

# The input-error type that image, scene and app throw and catch; output files and stop signals.
vkphong_layer(base)

vkphong_layer(image)
target_link_libraries(vkphong_image PUBLIC vkphong_base
                      PRIVATE PkgConfig::STB PkgConfig::WEBP PkgConfig::TURBOJPEG PkgConfig::SPNG ZLIB::ZLIB)

# Uses image only inside (texture decoding), so its users do not see image.
vkphong_layer(scene)
target_link_libraries(vkphong_scene PUBLIC vkphong_base vkphong_interface glm::glm
                      PRIVATE vkphong_image tinygltf nlohmann_json::nlohmann_json Threads::Threads
                              draco::draco meshoptimizer::meshoptimizer tinyobjloader::tinyobjloader)
target_compile_definitions(vkphong_scene PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)

vkphong_layer(vk)
target_link_libraries(vkphong_vk PUBLIC Vulkan::Vulkan PRIVATE vkphong_base)

vkphong_layer(render)
add_dependencies(vkphong_render vkphong_shaders)
target_include_directories(vkphong_render PRIVATE ${SHADER_OUT})
target_link_libraries(vkphong_render PUBLIC vkphong_vk vkphong_scene vkphong_interface)

# Without shader reload the stub compiler answers every Ctrl+R with "this build has no shader
# reload", and glslang is neither found nor linked.
if(VKPHONG_SHADER_RELOAD)
  vkphong_layer(app EXCLUDE main.cpp shader_compiler_stub.cpp)
  target_link_libraries(vkphong_app PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
else()
  vkphong_layer(app EXCLUDE main.cpp shader_compiler.cpp)
endif()
target_link_libraries(vkphong_app PUBLIC vkphong_render vkphong_image vkphong_base glfw CLI11::CLI11
                      nlohmann_json::nlohmann_json PkgConfig::STB Threads::Threads)
# The panel's renderer (app/panel_renderer.cpp) embeds its own shaders.
add_dependencies(vkphong_app vkphong_shaders)
target_include_directories(vkphong_app PRIVATE ${SHADER_OUT})
target_link_libraries(vkphong_app PRIVATE PkgConfig::IMGUI)
# The files that define command-line options (those that include CLI11) spend most of their
# compile time in CLI11's headers and run their own code once per command: -O1 cuts what they
# cost to compile (7.4 s to 4.9 s a file), which a first build pays eleven times over.
file(GLOB VKPHONG_APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
foreach(source ${VKPHONG_APP_SOURCES})
  file(STRINGS ${source} includes_cli REGEX "^#include (<CLI/CLI.hpp>|\"app/commands.h\")" LIMIT_COUNT 1)
  if(includes_cli)
    set_source_files_properties(${source} PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release>:-O1>)
  endif()
endforeach()
target_compile_definitions(vkphong_app PUBLIC VKPHONG_SHADER_RELOAD=$<BOOL:${VKPHONG_SHADER_RELOAD}>)

include(GNUInstallDirs)
# The installed executable finds its assets by this path from its own folder, so an installed tree
# still works after its prefix moved; a build-tree executable falls back to the source checkout.
file(RELATIVE_PATH VKPHONG_ASSETS_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/vkphong/assets)
target_compile_definitions(vkphong_app PRIVATE VKPHONG_VERSION="${PROJECT_VERSION}"
  VKPHONG_SOURCE_ASSET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets"
  VKPHONG_ASSETS_FROM_BINDIR="${VKPHONG_ASSETS_FROM_BINDIR}")

# `vkphong --version` names the commit it was built from; the header is rewritten only when that
# changes, so only app/version.cpp recompiles after a commit.
set(VKPHONG_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(VKPHONG_MAINTAINER "vkphong developers <vkphong@users.noreply.github.com>")
add_custom_target(vkphong_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT_DIR=${VKPHONG_GENERATED}
          -DVERSION=${PROJECT_VERSION} -DMAINTAINER=${VKPHONG_MAINTAINER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/write_revision.cmake
  BYPRODUCTS ${VKPHONG_GENERATED}/vkphong_revision.h ${VKPHONG_GENERATED}/package_version.txt
             ${VKPHONG_GENERATED}/changelog
  VERBATIM)
add_dependencies(vkphong_app vkphong_revision)
target_include_directories(vkphong_app PRIVATE ${VKPHONG_GENERATED})

add_executable(vkphong src/app/main.cpp)
target_link_libraries(vkphong PRIVATE vkphong_app)
vkphong_warnings(vkphong)

include(cmake/packaging.cmake)

# --- Fuzzing: libFuzzer targets in fuzz/, clang only; tools/fuzz.sh builds and runs them.
option(VKPHONG_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(VKPHONG_FUZZ)
  add_subdirectory(fuzz)
endif()
# --- End of fuzzing block.

# Off only for tools/demo.sh's first build, which installs no GoogleTest.
option(VKPHONG_TESTS "Build the tests (needs GoogleTest)" ON)
if(NOT VKPHONG_TESTS)
  return()
endif()
enable_testing()
add_subdirectory(tests)

# The unit tests, replay and fuzz executables are the project's code too; tests/ and fuzz/ define
# them and they get their warnings here. vkphong_fuzz_deps compiles tinygltf's and stb's
# implementations, which are not ours.
set(VKPHONG_TARGET_DIRS tests)
if(VKPHONG_FUZZ)
  list(APPEND VKPHONG_TARGET_DIRS fuzz)
endif()
foreach(dir ${VKPHONG_TARGET_DIRS})
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|OBJECT_LIBRARY)$" AND NOT target STREQUAL "vkphong_fuzz_deps")
      vkphong_warnings(${target})
    endif()
  endforeach()
endforeach()

# layers.NAME: a file compiled with layer NAME's include directories can include a header of each
# layer it may use and of no other (cmake/check_layer_includes.cmake). app may use everything, so
# it has no test.
set(VKPHONG_LAYER_USES_base)
set(VKPHONG_LAYER_USES_image base)
set(VKPHONG_LAYER_USES_scene base image)
set(VKPHONG_LAYER_USES_vk base)
set(VKPHONG_LAYER_USES_render base scene vk)
foreach(layer base image scene vk render)
  set(hidden ${VKPHONG_LAYERS})
  list(REMOVE_ITEM hidden ${layer} ${VKPHONG_LAYER_USES_${layer}})
  add_test(NAME layers.${layer}
    COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/layer-check/${layer}
            "-DINCLUDES=$<TARGET_PROPERTY:vkphong_${layer},INCLUDE_DIRECTORIES>"
            "-DIMPLICIT=${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES}"
            "-DVISIBLE=${layer};${VKPHONG_LAYER_USES_${layer}}" "-DHIDDEN=${hidden}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layer_includes.cmake)
endforeach()
