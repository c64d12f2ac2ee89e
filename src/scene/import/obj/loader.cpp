// load_obj: read and scan the OBJ text, let tinyobjloader parse it (MTL files through MtlReader,
// which reads them with the same containment and size rules as glTF buffers), then build
// materials, meshes and images.
#include "scene/import/obj/loader.h"

#include <sstream>

#include <tiny_obj_loader.h>

#include "base/stopwatch.h"
#include "scene/import/image_decode.h"
#include "scene/import/model_folder.h"
#include "scene/import/obj/material.h"
#include "scene/import/obj/mesh.h"
#include "scene/import/obj/scan.h"

namespace scene {

namespace {

// Each non-empty line of a tinyobjloader message.
std::vector<std::string> message_lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (!line.empty()) {
            out.push_back(line);
        }
    }
    return out;
}

// tinyobjloader calls this for each `mtllib` file name; it appends the file's materials.
class MtlReader : public tinyobj::MaterialReader {
public:
    MtlReader(const import::ModelFolder& folder, const LoadOptions& options)
        : folder_(folder), options_(options) {}

    bool operator()(const std::string& written, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* names, std::string* warn, std::string*) override {
        std::optional<std::filesystem::path> path = folder_.resolve(written);
        if (!path) {
            *warn += "mtllib '" + written + "' is outside the model's folder (--allow-external-uris allows it)\n";
            return false;
        }
        import::Context ctx;
        ctx.file_name = path->filename().string();
        std::optional<std::vector<uint8_t>> bytes =
            folder_.read(ctx, "file", *path, options_.limits.max_total_bytes);
        if (!bytes) {
            *warn += "cannot read mtllib '" + written + "'\n";
            return false;
        }
        std::string text(bytes->begin(), bytes->end());
        obj::MtlFile file{ctx.file_name, std::filesystem::path(written).parent_path(), obj::scan_mtl(ctx, text, options_.limits)};
        size_t first = materials->size();
        std::istringstream in(std::move(text));
        std::string mtl_warn;
        tinyobj::LoadMtl(names, materials, &in, &mtl_warn, nullptr);
        if (materials->size() - first != file.statements.size()) {
            ctx.fail("", "tinyobjloader read " + std::to_string(materials->size() - first) + " materials, " +
                             std::to_string(file.statements.size()) + " were expected");
        }
        for (const std::string& line : message_lines(mtl_warn)) {
            *warn += ctx.file_name + ": " + line + "\n";
        }
        files_.push_back(std::move(file));
        return true;
    }

    const std::vector<obj::MtlFile>& files() const { return files_; }

private:
    const import::ModelFolder& folder_;
    const LoadOptions& options_;
    std::vector<obj::MtlFile> files_;
};

// Each map's bytes, or nullopt with a warning (the decoder then uses the neutral 1x1 image); the
// files read are added to bytes_used.
std::vector<std::optional<import::EncodedImage>> fetch_images(import::Context& ctx,
                                                              const std::vector<obj::ImageSource>& sources,
                                                              const import::ModelFolder& folder,
                                                              const LoadOptions& options, uint64_t& bytes_used) {
    std::vector<std::optional<import::EncodedImage>> encoded(sources.size());
    import::ImageFiles files(folder, options.limits, bytes_used);
    for (size_t i = 0; i < sources.size(); ++i) {
        const obj::ImageSource& source = sources[i];
        import::Context mtl_ctx;
        mtl_ctx.file_name = source.mtl;
        if (source.file) {
            encoded[i] = files.read(mtl_ctx, source.use, *source.file);
        }
        if (!encoded[i]) {
            mtl_ctx.warn(source.use, (source.file ? "cannot read '" + source.written + "'"
                                                  : "'" + source.written +
                                                        "' is outside the model's folder (--allow-external-uris "
                                                        "allows it)") +
                                         "; using a neutral 1x1 image");
            ctx.warnings.push_back(std::move(mtl_ctx.warnings.front()));
        }
    }
    return encoded;
}

} // namespace

Model load_obj(const std::filesystem::path& file, const LoadOptions& options, LoadTimings* timings) {
    LoadTimings t;
    base::Stopwatch stage;
    import::ModelFile opened = import::open_model_file(file, options.limits.max_total_bytes);
    import::Context& ctx = opened.ctx;
    std::string text(opened.bytes.begin(), opened.bytes.end());
    std::vector<uint8_t>().swap(opened.bytes);
    obj::ObjSummary summary = obj::scan_obj(ctx, text, options.limits);

    import::ModelFolder folder = import::ModelFolder::of(file, options.allow_external_uris);
    MtlReader reader(folder, options);
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn;
    std::string err;
    std::istringstream in(std::move(text));
    // Triangulated by tinyobjloader (ear clipping for more than four corners); no vertex colours.
    bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &reader, true, false);
    std::vector<std::string> errors = message_lines(err);
    if (!ok) {
        ctx.fail("tinyobjloader", errors.empty() ? "cannot parse the file" : errors.front());
    }
    for (const std::string& line : message_lines(warn + err)) {
        ctx.warnings.push_back(ctx.file_name + ": " + line);
    }
    t.parse_ms = stage.lap_ms();

    Model out;
    out.path = file.string();
    out.source.format = "OBJ";
    std::vector<obj::ImageSource> sources = obj::build_materials(materials, reader.files(), folder, out);
    obj::build_meshes(ctx, attrib, shapes, summary.smoothing_statements, out, t.tangents_ms);
    if (summary.lines_or_points) {
        ctx.warnings.push_back(ctx.file_name + ": l and p statements are not drawn (only faces are)");
    }
    t.validate_ms = stage.lap_ms() - t.tangents_ms;

    uint64_t bytes_used = out.vertices.size() * sizeof(Vertex) + out.indices.size() * sizeof(uint32_t);
    std::vector<std::optional<import::EncodedImage>> encoded =
        fetch_images(ctx, sources, folder, options, bytes_used);
    import::decode_fetched_images(ctx, encoded, options, bytes_used, out);
    t.decode_ms = stage.lap_ms();

    out.warnings = std::move(ctx.warnings);
    if (timings != nullptr) {
        *timings = t;
    }
    return out;
}

} // namespace scene
