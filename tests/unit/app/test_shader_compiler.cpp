// The viewer's run-time shader compiler on the project's own sources and on a broken one.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "app/shader_compiler.h"

namespace {

const std::filesystem::path shader_dir = std::filesystem::path(VKPHONG_SOURCE_DIR) / "shaders_glsl";
constexpr uint32_t SPIRV_MAGIC = 0x07230203;

class ShaderCompiler : public testing::Test {
protected:
    void SetUp() override {
        if (!VKPHONG_SHADER_RELOAD)
            GTEST_SKIP() << "configured with -DVKPHONG_SHADER_RELOAD=OFF: no glslang library";
    }
};

TEST_F(ShaderCompiler, CompilesTheProjectShadersWithTheirIncludes) {
    for (const char* name : {"phong.vert", "phong.frag", "light_cube.vert", "light_cube.frag", "shadow_depth.frag",
                             "shadow_distance.frag"}) {
        app::CompiledShader shader = app::compile_shader(shader_dir / name);
        ASSERT_TRUE(shader.ok) << name << ": " << shader.log;
        ASSERT_FALSE(shader.spirv.empty());
        EXPECT_EQ(shader.spirv[0], SPIRV_MAGIC);
    }
}

TEST_F(ShaderCompiler, ReportsTheFileAndLineOfAnError) {
    auto dir = std::filesystem::temp_directory_path() / ("vkphong-shader-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "broken.frag")
        << "#version 450\nlayout(location = 0) out vec4 c;\nvoid main() { c = nope; }\n";
    app::CompiledShader shader = app::compile_shader(dir / "broken.frag");
    EXPECT_FALSE(shader.ok);
    EXPECT_NE(shader.log.find("broken.frag:3"), std::string::npos) << shader.log;
    EXPECT_NE(shader.log.find("nope"), std::string::npos) << shader.log;
    std::filesystem::remove_all(dir);
}

TEST_F(ShaderCompiler, MissingFileIsAnErrorNotACrash) {
    app::CompiledShader shader = app::compile_shader(shader_dir / "no_such.frag");
    EXPECT_FALSE(shader.ok);
    EXPECT_NE(shader.log.find("cannot read file"), std::string::npos);
}

} // namespace
