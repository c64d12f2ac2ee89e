// GLSL to SPIR-V at run time through the glslang library: the viewer's shader hot reload.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace app {

struct CompiledShader {
    bool ok = false;
    std::vector<uint32_t> spirv;
    std::string log; // the compiler's messages (errors name the file and line)
};

// Compiles a .vert or .frag file for Vulkan 1.3; `#include "x"` is looked up beside the file.
CompiledShader compile_shader(const std::filesystem::path& file);

} // namespace app
