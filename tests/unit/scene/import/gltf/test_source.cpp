// scene::SourceInfo from a glTF document: the container, the extension lists as written, and
// each compressed encoding found on the objects that carry it (the decoders themselves are
// tested with real files elsewhere; here only what `vkphong info` reports).
#include <gtest/gtest.h>

#include "scene/import/gltf/source.h"

namespace {

using nlohmann::json;
using Names = std::vector<std::string>;

TEST(GltfSource, PlainFileHasNoExtensionsOrCompression) {
    scene::SourceInfo info = scene::gltf::describe_source(json::parse(R"({"asset": {"version": "2.0"}})"), true);
    EXPECT_EQ(info.format, "GLB");
    EXPECT_TRUE(info.extensions_used.empty());
    EXPECT_TRUE(info.extensions_required.empty());
    EXPECT_TRUE(info.compression.empty());
}

TEST(GltfSource, ListsAsWrittenAndEveryEncodingInOrder) {
    json doc = json::parse(R"({
        "asset": {"version": "2.0"},
        "extensionsUsed": ["KHR_texture_basisu", "EXT_texture_webp", "KHR_mesh_quantization",
                           "EXT_meshopt_compression", "KHR_draco_mesh_compression"],
        "extensionsRequired": ["KHR_draco_mesh_compression"],
        "meshes": [{"primitives": [{"attributes": {}},
                                   {"attributes": {}, "extensions": {"KHR_draco_mesh_compression": {}}}]}],
        "bufferViews": [{"extensions": {"EXT_meshopt_compression": {}}}],
        "textures": [{"extensions": {"EXT_texture_webp": {"source": 0}}},
                     {"extensions": {"KHR_texture_basisu": {"source": 1}}}]
    })");
    scene::SourceInfo info = scene::gltf::describe_source(doc, false);
    EXPECT_EQ(info.format, "glTF");
    EXPECT_EQ(info.extensions_used, (Names{"KHR_texture_basisu", "EXT_texture_webp", "KHR_mesh_quantization",
                                           "EXT_meshopt_compression", "KHR_draco_mesh_compression"}));
    EXPECT_EQ(info.extensions_required, Names{"KHR_draco_mesh_compression"});
    EXPECT_EQ(info.compression, (Names{"draco", "meshopt", "quantization", "webp", "basisu"}));
}

TEST(GltfSource, EncodingsComeFromTheObjectsNotTheList) {
    // Listed but carried by no object: not reported; KHR_meshopt_compression counts as meshopt.
    json doc = json::parse(R"({
        "asset": {"version": "2.0"},
        "extensionsUsed": ["KHR_draco_mesh_compression", "EXT_texture_webp", "KHR_meshopt_compression"],
        "bufferViews": [{"buffer": 0}, {"extensions": {"KHR_meshopt_compression": {}}}]
    })");
    EXPECT_EQ(scene::gltf::describe_source(doc, false).compression, Names{"meshopt"});
}

} // namespace
