// compile_shader in a build configured with -DVKPHONG_SHADER_RELOAD=OFF, which has no glslang
// library: every Ctrl+R says so and the viewer keeps its running shaders.
#include "app/shader_compiler.h"

namespace app {

CompiledShader compile_shader(const std::filesystem::path&) {
    return {false, {}, "this build has no shader reload (configured with -DVKPHONG_SHADER_RELOAD=OFF)\n"};
}

} // namespace app
