#include "app/shader_compiler.h"

#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

namespace app {
namespace {

bool read_text(const std::filesystem::path& path, std::string& text) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return false;
    std::ostringstream contents;
    contents << in.rdbuf();
    text = contents.str();
    return true;
}

// Resolves #include "name" in one folder, as glslangValidator -I does at build time.
class FolderIncluder : public glslang::TShader::Includer {
public:
    explicit FolderIncluder(std::filesystem::path folder) : folder_(std::move(folder)) {}

    IncludeResult* includeLocal(const char* name, const char*, size_t depth) override {
        auto text = std::make_unique<std::string>();
        if (depth > 16 || !read_text(folder_ / name, *text))
            return nullptr;
        auto* result = new IncludeResult(name, text->data(), text->size(), text.get());
        text.release(); // owned by the result until releaseInclude
        return result;
    }
    IncludeResult* includeSystem(const char* name, const char* includer, size_t depth) override {
        return includeLocal(name, includer, depth);
    }
    void releaseInclude(IncludeResult* result) override {
        if (result) {
            delete static_cast<std::string*>(result->userData);
            delete result;
        }
    }

private:
    std::filesystem::path folder_;
};

} // namespace

CompiledShader compile_shader(const std::filesystem::path& file) {
    static std::once_flag initialised;
    std::call_once(initialised, [] { glslang::InitializeProcess(); });

    CompiledShader compiled;
    std::string source;
    if (!read_text(file, source)) {
        compiled.log = file.string() + ": cannot read file";
        return compiled;
    }
    EShLanguage stage = file.extension() == ".vert" ? EShLangVertex : EShLangFragment;
    glslang::TShader shader(stage);
    const char* text = source.c_str();
    std::string name = file.string();
    const char* names = name.c_str();
    shader.setStringsWithLengthsAndNames(&text, nullptr, &names, 1);
    shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
    auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
    FolderIncluder includer(file.parent_path());
    if (!shader.parse(GetDefaultResources(), 450, false, messages, includer)) {
        compiled.log = shader.getInfoLog();
        return compiled;
    }
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages)) {
        compiled.log = program.getInfoLog();
        return compiled;
    }
    glslang::GlslangToSpv(*program.getIntermediate(stage), compiled.spirv);
    compiled.ok = true;
    return compiled;
}

} // namespace app
