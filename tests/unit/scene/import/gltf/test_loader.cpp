// Hand-built glTF documents (buffers as data: URIs or files in a temp folder) for what the
// corpus does not isolate: hierarchy limits, mode conversion, sparse data, URIs.
#include <cmath>
#include <fstream>

#include <sys/stat.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "scene/import/gltf/loader.h"
#include "scene/import/gltf/material.h"
#include "scene/import/model_folder.h"

namespace {

using nlohmann::json;

constexpr int FLOAT = 5126;
constexpr int UBYTE = 5121;
constexpr int SHORT = 5122;

std::string base64(const std::vector<uint8_t>& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        uint32_t chunk = uint32_t(bytes[i]) << 16;
        chunk |= i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0;
        chunk |= i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0;
        size_t group = std::min<size_t>(3, bytes.size() - i); // n input bytes give n + 1 symbols
        for (size_t k = 0; k < 4; ++k) {
            out += k <= group ? table[(chunk >> (18 - 6 * k)) & 63] : '=';
        }
    }
    return out;
}

// A document under construction: one binary buffer plus JSON.
struct Doc {
    json gltf = {{"asset", {{"version", "2.0"}}}};
    std::vector<uint8_t> bin;

    template <class T> int view(const std::vector<T>& data) {
        while (bin.size() % 4 != 0) {
            bin.push_back(0);
        }
        size_t offset = bin.size();
        const auto* p = reinterpret_cast<const uint8_t*>(data.data());
        bin.insert(bin.end(), p, p + data.size() * sizeof(T));
        gltf["bufferViews"].push_back(
            {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", data.size() * sizeof(T)}});
        return int(gltf["bufferViews"].size() - 1);
    }
    template <class T>
    int accessor(const std::vector<T>& data, int component_type, const char* type, size_t components,
                 bool normalized = false) {
        json acc = {{"bufferView", view(data)},
                    {"componentType", component_type},
                    {"count", data.size() / components},
                    {"type", type}};
        if (normalized) {
            acc["normalized"] = true;
        }
        gltf["accessors"].push_back(acc);
        return int(gltf["accessors"].size() - 1);
    }
    // A mesh with one primitive; returns the mesh index.
    int mesh(json attributes, int indices = -1, int mode = 4) {
        json prim = {{"attributes", attributes}, {"mode", mode}};
        if (indices >= 0) {
            prim["indices"] = indices;
        }
        gltf["meshes"].push_back({{"primitives", json::array({prim})}});
        return int(gltf["meshes"].size() - 1);
    }
    int triangle_mesh() {
        return mesh(
            {{"POSITION", accessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, FLOAT, "VEC3", 3)}});
    }
    void embed_buffer() {
        gltf["buffers"] = json::array(
            {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
    }
};

class GltfLoader : public testing::Test {
protected:
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() /
        ("vkphong_gltf_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    void SetUp() override {
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir / "model");
    }
    void TearDown() override { std::filesystem::remove_all(dir); }

    std::filesystem::path write(Doc& doc, bool embed = true, const char* name = "m.gltf") {
        if (embed && !doc.bin.empty()) {
            doc.embed_buffer();
        }
        std::filesystem::path file = dir / "model" / name;
        std::ofstream(file) << doc.gltf.dump();
        return file;
    }
    void write_bytes(const std::filesystem::path& file, const std::vector<uint8_t>& bytes) {
        std::ofstream out(file, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    }
    static std::string error_of(const std::filesystem::path& file, scene::LoadOptions options = {}) {
        try {
            scene::load_gltf(file, options);
        } catch (const base::InputError& e) {
            return e.what();
        }
        return "(loaded)";
    }
};

TEST_F(GltfLoader, HundredThousandDeepChainLoads) {
    Doc doc;
    const int depth = 100000;
    int mesh = doc.triangle_mesh();
    doc.gltf["scenes"] = {{{"nodes", {0}}}};
    doc.embed_buffer();
    // Written as text: building 100,000 json objects would dominate the test's time.
    std::string text = doc.gltf.dump();
    text.pop_back();
    text += ",\"nodes\":[";
    for (int i = 0; i < depth; ++i) {
        text += i + 1 < depth ? "{\"translation\":[0.001,0,0],\"children\":[" + std::to_string(i + 1) + "]},"
                              : "{\"translation\":[0.001,0,0],\"mesh\":" + std::to_string(mesh) + "}]}";
    }
    std::filesystem::path file = dir / "model" / "chain.gltf";
    std::ofstream(file) << text;
    scene::Model m = scene::load_gltf(file, {});
    EXPECT_EQ(m.node_count, uint32_t(depth));
    ASSERT_EQ(m.draws.size(), 1u);
    EXPECT_NEAR(m.draws[0].world[3].x, 100.0f, 0.05f);
    EXPECT_NEAR(m.bounds.min.x, 100.0f, 0.05f);
}

TEST_F(GltfLoader, CycleRejected) {
    Doc doc;
    doc.gltf["nodes"] = {{{"children", {1}}}, {{"children", {0}}}};
    EXPECT_EQ(error_of(write(doc)), "m.gltf: nodes[0]: is part of a cycle in the node hierarchy");
}

TEST_F(GltfLoader, TwoParentsRejected) {
    Doc doc;
    doc.gltf["nodes"] = {{{"children", {2}}}, {{"children", {2}}}, json::object()};
    EXPECT_EQ(error_of(write(doc)), "m.gltf: nodes[2]: has two parents (nodes 0 and 1)");
}

TEST_F(GltfLoader, StripAndFanBecomeLists) {
    std::vector<float> five = {0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0};
    for (int mode : {5, 6}) {
        Doc doc;
        doc.gltf["nodes"] = {
            {{"mesh", doc.mesh({{"POSITION", doc.accessor(five, FLOAT, "VEC3", 3)},
                                {"NORMAL", doc.accessor(std::vector<float>(15, 0.0f), FLOAT, "VEC3", 3)}},
                               -1, mode)}}};
        scene::Model m = scene::load_gltf(write(doc), {});
        ASSERT_EQ(m.primitives.size(), 1u);
        std::vector<uint32_t> expected = mode == 5 ? std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}
                                                   : std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0};
        EXPECT_EQ(m.indices, expected) << "mode " << mode;
    }
}

TEST_F(GltfLoader, SparseAccessorSubstitutes) {
    Doc doc;
    int base = doc.accessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, FLOAT, "VEC3", 3);
    doc.gltf["accessors"][size_t(base)]["sparse"] = {
        {"count", 1},
        {"indices", {{"bufferView", doc.view(std::vector<uint8_t>{2})}, {"componentType", UBYTE}}},
        {"values", {{"bufferView", doc.view(std::vector<float>{5, 6, 7})}}}};
    doc.gltf["nodes"] = {{{"mesh", doc.mesh({{"POSITION", base}})}}};
    scene::Model m = scene::load_gltf(write(doc), {});
    ASSERT_EQ(m.primitives.size(), 1u);
    // No NORMAL: flat shading splits per face, order is kept.
    EXPECT_EQ(m.vertices[2].position, glm::vec3(5, 6, 7));
    EXPECT_EQ(m.vertices[1].position, glm::vec3(1, 0, 0));
}

TEST_F(GltfLoader, UnsignedByteIndicesAndFlatNormals) {
    Doc doc;
    int pos = doc.accessor(std::vector<float>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, FLOAT, "VEC3", 3);
    int idx = doc.accessor(std::vector<uint8_t>{0, 1, 2, 0, 2, 3}, UBYTE, "SCALAR", 1);
    doc.gltf["nodes"] = {{{"mesh", doc.mesh({{"POSITION", pos}}, idx)}}};
    scene::Model m = scene::load_gltf(write(doc), {});
    ASSERT_EQ(m.primitives.size(), 1u);
    EXPECT_EQ(m.primitives[0].index_count, 6u);
    EXPECT_EQ(m.primitives[0].vertex_count, 6u); // split per face
    for (const scene::Vertex& v : m.vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
    }
    EXPECT_EQ(m.materials.size(), 1u); // the default material
}

TEST_F(GltfLoader, IndexOutOfRangeMessage) {
    Doc doc;
    int idx = doc.accessor(std::vector<uint8_t>{0, 1, 9}, UBYTE, "SCALAR", 1);
    int pos = doc.accessor(std::vector<float>(9, 0.0f), FLOAT, "VEC3", 3);
    doc.gltf["nodes"] = {{{"mesh", doc.mesh({{"POSITION", pos}}, idx)}}};
    EXPECT_EQ(error_of(write(doc)), "m.gltf: meshes[0].primitives[0].indices: index 9 >= vertex count 3");
}

TEST_F(GltfLoader, MirroredWorldMatrix) {
    Doc doc;
    int mesh = doc.triangle_mesh();
    doc.gltf["nodes"] = {{{"mesh", mesh}}, {{"mesh", mesh}, {"scale", {-1.0, 1.0, 1.0}}}};
    scene::Model m = scene::load_gltf(write(doc), {});
    ASSERT_EQ(m.draws.size(), 2u);
    EXPECT_EQ(m.primitives.size(), 1u); // one primitive, instanced twice
    EXPECT_EQ(m.draws[0].mirrored, m.draws[0].node == 1);
    EXPECT_EQ(m.draws[1].mirrored, m.draws[1].node == 1);
    EXPECT_FLOAT_EQ(m.bounds.min.x, -1.0f);
    EXPECT_FLOAT_EQ(m.bounds.max.x, 1.0f);
}

TEST_F(GltfLoader, QuantizedAttributesAndColor) {
    Doc doc;
    int pos = doc.accessor(std::vector<int16_t>{0, 0, 0, 0, 32767, 0, 0, 0, 0, 32767, 0, 0}, SHORT, "VEC3", 4,
                           true);
    doc.gltf["accessors"][size_t(pos)]["type"] = "VEC3";
    doc.gltf["bufferViews"][size_t(doc.gltf["accessors"][size_t(pos)]["bufferView"])]["byteStride"] = 8;
    doc.gltf["accessors"][size_t(pos)]["count"] = 3;
    int uv = doc.accessor(std::vector<uint8_t>{0, 0, 255, 0, 0, 255}, UBYTE, "VEC2", 2, true);
    int color = doc.accessor(std::vector<uint8_t>{255, 0, 0, 0, 255, 0, 0, 0, 255}, UBYTE, "VEC3", 3, true);
    doc.gltf["nodes"] = {{{"mesh", doc.mesh({{"POSITION", pos}, {"TEXCOORD_0", uv}, {"COLOR_0", color}})}}};
    scene::Model m = scene::load_gltf(write(doc), {});
    ASSERT_EQ(m.vertices.size(), 3u);
    EXPECT_EQ(m.vertices[1].position, glm::vec3(1, 0, 0));
    EXPECT_EQ(m.vertices[2].position, glm::vec3(0, 1, 0));
    EXPECT_EQ(m.vertices[1].uv0, glm::vec2(1, 0));
    EXPECT_EQ(m.vertices[2].color, glm::vec4(0, 0, 1, 1));
}

TEST_F(GltfLoader, PathTraversalNeedsTheOption) {
    Doc doc;
    doc.gltf["nodes"] = {{{"mesh", doc.triangle_mesh()}}};
    write_bytes(dir / "outside.bin", doc.bin);
    doc.gltf["buffers"] = {{{"byteLength", doc.bin.size()}, {"uri", "../outside.bin"}}};
    std::filesystem::path file = write(doc, false);
    EXPECT_EQ(error_of(file), "m.gltf: buffers[0].uri: '../outside.bin' points outside the model's folder "
                              "(allow with --allow-external-uris)");
    scene::LoadOptions allow;
    allow.allow_external_uris = true;
    EXPECT_EQ(scene::load_gltf(file, allow).vertices.size(), 3u);
    doc.gltf["buffers"][0]["uri"] = (dir / "outside.bin").string();
    EXPECT_NE(error_of(write(doc, false)).find("outside the model's folder"), std::string::npos);
    EXPECT_EQ(scene::load_gltf(write(doc, false), allow).vertices.size(), 3u);
}

// Containment by resolved path: a link in the folder is followed before the check, so
// one that leads out is refused like "../", and a model folder reached through a link works.
constexpr const char* OUTSIDE_PNG = VKPHONG_SOURCE_DIR "/assets/default_scene/crate_diffuse.png";

TEST_F(GltfLoader, SymlinkOutOfTheFolderIsRefusedLikeDotDot) {
    Doc doc;
    doc.gltf["nodes"] = {{{"mesh", doc.triangle_mesh()}}};
    write_bytes(dir / "outside.bin", doc.bin);
    std::filesystem::create_symlink("../outside.bin", dir / "model" / "data.bin");
    doc.gltf["buffers"] = {{{"byteLength", doc.bin.size()}, {"uri", "data.bin"}}};
    std::filesystem::path file = write(doc, false);
    EXPECT_EQ(error_of(file), "m.gltf: buffers[0].uri: 'data.bin' points outside the model's folder "
                              "(allow with --allow-external-uris)");
    scene::LoadOptions allow;
    allow.allow_external_uris = true;
    EXPECT_EQ(scene::load_gltf(file, allow).vertices.size(), 3u);

    // An image: the same message, and with the option the file outside is read.
    std::filesystem::create_symlink(OUTSIDE_PNG, dir / "model" / "tex.png");
    std::filesystem::remove(dir / "model" / "data.bin"); // the buffer now inside, as a plain file
    write_bytes(dir / "model" / "data.bin", doc.bin);
    doc.gltf["images"] = {{{"uri", "tex.png"}}};
    doc.gltf["textures"] = {{{"source", 0}}};
    doc.gltf["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    doc.gltf["meshes"][0]["primitives"][0]["material"] = 0;
    file = write(doc, false);
    EXPECT_EQ(error_of(file), "m.gltf: images[0].uri: 'tex.png' points outside the model's folder "
                              "(allow with --allow-external-uris)");
    scene::Model m = scene::load_gltf(file, allow);
    ASSERT_EQ(m.images.size(), 1u);
    EXPECT_EQ(m.images[0].width, 512u);
    EXPECT_EQ(m.images[0].rgba.size(), 512u * 512u * 4u); // decoded, not the 1x1 fallback
}

TEST_F(GltfLoader, SymlinkedModelFolderAndLinksInsideItLoad) {
    Doc doc;
    doc.gltf["nodes"] = {{{"mesh", doc.triangle_mesh()}}};
    std::filesystem::create_directories(dir / "model" / "sub");
    write_bytes(dir / "model" / "sub" / "data.bin", doc.bin);
    std::filesystem::create_symlink("sub/data.bin", dir / "model" / "data.bin"); // stays inside
    doc.gltf["buffers"] = {{{"byteLength", doc.bin.size()}, {"uri", "data.bin"}}};
    write(doc, false);
    std::filesystem::create_symlink(dir / "model", dir / "linked");
    EXPECT_EQ(scene::load_gltf(dir / "linked" / "m.gltf", {}).vertices.size(), 3u);
    // Relative to a working folder that is itself reached through the link.
    std::filesystem::path previous = std::filesystem::current_path();
    std::filesystem::current_path(dir / "linked");
    EXPECT_EQ(scene::load_gltf("m.gltf", {}).vertices.size(), 3u);
    std::filesystem::current_path(previous);
}

// The model folder checks the file it opened, not the path: the guard against a link swapped in
// after resolve looked at it.
TEST_F(GltfLoader, ReadFileChecksTheOpenFile) {
    std::filesystem::create_symlink(OUTSIDE_PNG, dir / "model" / "swapped.png");
    scene::import::Context ctx;
    ctx.file_name = "m.gltf";
    try {
        scene::import::ModelFolder(dir / "model", false)
            .read(ctx, "images[0].uri", dir / "model" / "swapped.png", 1u << 30);
        FAIL() << "read a file outside the folder";
    } catch (const base::InputError& e) {
        EXPECT_EQ(std::string(e.what()), "m.gltf: images[0].uri: 'swapped.png' points outside the model's "
                                         "folder (allow with --allow-external-uris)");
    }
    // A file the user names is read wherever it is.
    EXPECT_FALSE(scene::import::open_model_file(dir / "model" / "swapped.png", 1u << 30).bytes.empty());
    // A FIFO is not a file to read: refused at once, without blocking on the open.
    ASSERT_EQ(::mkfifo((dir / "model" / "fifo.png").c_str(), 0600), 0);
    try {
        scene::import::open_model_file(dir / "model" / "fifo.png", 1u << 30);
        FAIL() << "opened a FIFO";
    } catch (const base::InputError& e) {
        EXPECT_EQ(std::string(e.what()), "fifo.png: cannot open the file");
    }
}

TEST_F(GltfLoader, PercentEncodedAndRawSpaces) {
    Doc doc;
    doc.gltf["nodes"] = {{{"mesh", doc.triangle_mesh()}}};
    write_bytes(dir / "model" / "my data.bin", doc.bin);
    for (const char* uri : {"my%20data.bin", "my data.bin"}) {
        doc.gltf["buffers"] = {{{"byteLength", doc.bin.size()}, {"uri", uri}}};
        EXPECT_EQ(scene::load_gltf(write(doc, false), {}).vertices.size(), 3u) << uri;
    }
    doc.gltf["buffers"][0]["uri"] = "my%2";
    EXPECT_EQ(error_of(write(doc, false)), "m.gltf: buffers[0].uri: 'my%2' has a bad percent-encoding");
}

TEST_F(GltfLoader, UnsupportedRequiredExtensionNamed) {
    Doc doc;
    doc.gltf["extensionsRequired"] = {"KHR_texture_transform", "KHR_techniques_webgl"};
    EXPECT_EQ(error_of(write(doc, true, "x.gltf")),
              "x.gltf: extensionsRequired: unsupported extension KHR_techniques_webgl");
}

TEST_F(GltfLoader, NodeLimit) {
    Doc doc;
    doc.gltf["nodes"] = {json::object(), json::object(), json::object()};
    scene::LoadOptions options;
    options.limits.max_nodes = 2;
    EXPECT_EQ(error_of(write(doc), options), "m.gltf: nodes: 3 nodes, over the limit of 2");
}

// The vertices and indices the loader builds are charged to max_total_bytes before they are
// allocated, across primitives: a small file can name one accessor from any number of them.
// Each primitive here is 3 vertices (72 bytes each) and 3 indices (4 bytes each): 228 bytes.
TEST_F(GltfLoader, GeometryLimitCountsEveryPrimitiveThatSharesAnAccessor) {
    Doc doc;
    json attributes = {
        {"POSITION", doc.accessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, FLOAT, "VEC3", 3)},
        {"NORMAL", doc.accessor(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}, FLOAT, "VEC3", 3)}};
    json prim = {{"attributes", attributes}};
    doc.gltf["meshes"] = {{{"primitives", {prim, prim, prim}}}};
    doc.gltf["nodes"] = {{{"mesh", 0}}};
    std::filesystem::path file = write(doc);
    scene::LoadOptions options;
    options.limits.max_total_bytes = 3 * 228;
    EXPECT_EQ(scene::load_gltf(file, options).primitives.size(), 3u);
    options.limits.max_total_bytes = 3 * 228 - 1;
    EXPECT_EQ(error_of(file, options), "m.gltf: meshes[0].primitives[2]: 3 vertices and 3 indices take the "
                                       "model's vertices and indices over the limit of 683 bytes");
}

// Without NORMAL each triangle corner becomes a vertex of its own (flat normals): charged too.
TEST_F(GltfLoader, GeometryLimitCountsFlatShadedCorners) {
    Doc doc;
    doc.gltf["nodes"] = {{{"mesh", doc.triangle_mesh()}}};
    std::filesystem::path file = write(doc);
    scene::LoadOptions options;
    options.limits.max_total_bytes = 228 + 3 * 72;
    EXPECT_EQ(scene::load_gltf(file, options).primitives.size(), 1u);
    options.limits.max_total_bytes = 228 + 3 * 72 - 1;
    EXPECT_EQ(error_of(file, options), "m.gltf: meshes[0].primitives[0]: 3 flat-shaded corners take the "
                                       "model's vertices and indices over the limit of 443 bytes");
}

TEST(TextureTransform, RowsAreTranslateRotateScale) {
    glm::vec3 r0;
    glm::vec3 r1;
    scene::gltf::texture_transform_rows({0.5f, 0.25f}, float(M_PI / 2), {2.0f, 3.0f}, r0, r1);
    // (u, v) = (1, 0): scale -> (2, 0); rotate by +90 deg in glTF's sense -> (0, -2); offset -> (0.5, -1.75).
    glm::vec3 uv(1.0f, 0.0f, 1.0f);
    EXPECT_NEAR(glm::dot(r0, uv), 0.5f, 1e-6f);
    EXPECT_NEAR(glm::dot(r1, uv), -1.75f, 1e-6f);
    EXPECT_NEAR(r0.y, 3.0f, 1e-6f);
}

} // namespace
