// load_gltf: the stages in order. Bytes are checked before anything trusts them: the GLB
// container and the JSON (schema.cpp, then meshopt.cpp's plan) before tinygltf parses,
// meshopt-compressed views decoded right after it, accessors before they are read, image
// headers before pixels are allocated.
#include "scene/import/gltf/loader.h"


#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "base/stopwatch.h"
#include "scene/import/gltf/accessor.h"
#include "scene/import/gltf/animation.h"
#include "scene/import/gltf/draco.h"
#include "scene/import/gltf/files.h"
#include "scene/import/gltf/images.h"
#include "scene/import/gltf/material.h"
#include "scene/import/gltf/mesh.h"
#include "scene/import/gltf/meshopt.h"
#include "scene/import/gltf/morph.h"
#include "scene/import/gltf/nodes.h"
#include "scene/import/gltf/rules.h"
#include "scene/import/gltf/schema.h"
#include "scene/import/gltf/skin.h"
#include "scene/import/gltf/source.h"
#include "scene/import/model_folder.h"
#include "scene/json_nesting.h"

namespace scene {

namespace {

constexpr int MAX_JSON_DEPTH = 64;

// tinygltf must never decode: its stb would read bytes nobody has checked. The loader decodes
// images itself after validating their sources (images.cpp).
bool skip_image_decode(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                       const unsigned char*, int, void*) {
    return true;
}

std::string first_line(const std::string& text) {
    std::string line = text.substr(0, text.find('\n'));
    return line.empty() ? "tinygltf could not parse the file" : line;
}

// The parsed document, with whatever byte ranges tinygltf was given.
tinygltf::Model parse(gltf::Context& ctx, const std::vector<uint8_t>& bytes,
                      const std::filesystem::path& file, const import::ModelFolder& folder,
                      const LoadOptions& options, SourceInfo& info) {
    bool glb = gltf::is_glb(bytes) || file.extension() == ".glb";
    gltf::GlbChunks chunks;
    std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (glb) {
        chunks = gltf::split_glb(ctx, bytes);
        text = chunks.json;
    }
    // tinygltf 2.7.0 copies "extras" and "extensions" into its Value type recursively, one native
    // stack frame per level, so a document nested ~50k deep overflowed the stack (fuzz finding,
    // tests/fuzz-regressions/gltf_json/deep_extras.gltf). Real files nest a few levels.
    if (json_nests_deeper_than(text, MAX_JSON_DEPTH)) {
        throw base::InputError(ctx.file_name + ": JSON: nested deeper than " +
                               std::to_string(MAX_JSON_DEPTH) + " levels");
    }
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        // Not only parse_error: a number too large for a double (1e400) is out_of_range.406
        // (fuzz finding, tests/fuzz-regressions/gltf_glb/number_overflow.glb).
        throw base::InputError(ctx.file_name + ": JSON: " + e.what());
    }
    gltf::DocumentSource source{.folder = folder,
                                .glb_bin_length = chunks.bin_length,
                                .is_glb = glb,
                                .max_total_bytes = options.limits.max_total_bytes,
                                .max_nodes = options.limits.max_nodes};
    gltf::VettedFiles files(folder);
    std::vector<std::string> image_uris = gltf::check_document(ctx, doc, source, files);
    info = gltf::describe_source(doc, glb);
    gltf::MeshoptPlan meshopt = gltf::plan_meshopt(ctx, doc, options.limits.max_total_bytes);
    // tinygltf parses an edited document where it would refuse or misread the file as written: it
    // refuses the indices of Draco primitives (accessors without a bufferView) and a whole file over
    // an embedded image it cannot decode, and it would copy a GLB's BIN chunk into meshopt's
    // fallback buffers. A GLB is then parsed as its JSON alone and
    // decode_meshopt attaches its BIN chunk (one copy, as tinygltf makes).
    std::vector<gltf::DetachedIndices> draco_indices = gltf::detach_draco_indices(doc);
    const bool embedded_images = gltf::detach_embedded_images(doc);
    bool edited = !draco_indices.empty() || !meshopt.fallback_buffers.empty() || embedded_images;
    std::string edited_json;
    if (edited) {
        edited_json = gltf::json_with_placeholder_buffers(std::move(doc), meshopt);
        text = edited_json;
        glb = false;
    }

    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&skip_image_decode, nullptr);
    loader.SetFsCallbacks(files.callbacks());
    tinygltf::Model model;
    std::string err;
    std::string warn;
    // base_dir "" so tinygltf asks VettedFiles for exactly the URI strings it vetted.
    bool ok = glb ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                                unsigned(chunks.total_length), "")
                  : loader.LoadASCIIFromString(&model, &err, &warn, text.data(), unsigned(text.size()), "");
    if (!ok) {
        throw base::InputError(ctx.file_name + ": glTF: " + first_line(err));
    }
    gltf::restore_draco_indices(model, draco_indices);
    gltf::decode_meshopt(ctx, meshopt, edited ? chunks.bin : std::span<const uint8_t>(), model);
    // The later stages fetch image bytes themselves, from the URI as written in the file.
    for (size_t i = 0; i < model.images.size() && i < image_uris.size(); ++i) {
        model.images[i].uri = image_uris[i];
    }
    return model;
}

} // namespace

Model load_gltf(const std::filesystem::path& file, const LoadOptions& options, LoadTimings* timings) {
    LoadTimings t;
    base::Stopwatch stage;
    import::ModelFile opened = import::open_model_file(file, options.limits.max_total_bytes);
    gltf::Context& ctx = opened.ctx;
    if (opened.bytes.empty()) {
        throw base::InputError(ctx.file_name + ": the file is empty");
    }
    import::ModelFolder folder = import::ModelFolder::of(file, options.allow_external_uris);
    SourceInfo source_info;
    tinygltf::Model model = parse(ctx, opened.bytes, file, folder, options, source_info);
    std::vector<uint8_t>().swap(opened.bytes); // the parsed model holds what it needs
    t.parse_ms = stage.lap_ms();

    gltf::decode_draco_primitives(ctx, model, options.limits.max_total_bytes);
    t.mesh_decode_ms = stage.lap_ms();

    Model out;
    out.path = file.string();
    out.source = std::move(source_info);
    gltf::validate_accessors(ctx, model, options.limits.max_total_bytes);
    gltf::check_spec_rules(ctx, model);
    gltf::build_materials(ctx, model, options.pbr_maps, out);
    std::vector<std::vector<uint32_t>> meshes = gltf::build_meshes(ctx, model, options, out, t.tangents_ms);
    gltf::build_scene(ctx, model, meshes, options.limits.max_drawn_vertices, out);
    gltf::build_morph_weights(model, out);
    gltf::build_animations(ctx, model, out);
    gltf::build_skins(ctx, model, options.limits, out);
    t.validate_ms = stage.lap_ms() - t.tangents_ms;

    uint64_t buffer_bytes = 0;
    for (const tinygltf::Buffer& buffer : model.buffers) {
        buffer_bytes += buffer.data.size();
    }
    gltf::decode_images(ctx, model, folder, options, buffer_bytes, out);
    t.decode_ms = stage.lap_ms();

    out.warnings = std::move(ctx.warnings);
    if (timings != nullptr) {
        *timings = t;
    }
    return out;
}

} // namespace scene
