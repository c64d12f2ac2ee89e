// EXT_/KHR_meshopt_compression: files whose bytes are made here with libmeshoptimizer's encoders,
// loaded and compared with the values that went in; and each rule of the extension broken once.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

#include <meshoptimizer.h>

#include "model_dir.h"

namespace {

using nlohmann::json;

constexpr int BYTE = 5120;
constexpr int SHORT = 5122;
constexpr int USHORT = 5123;
constexpr int UINT = 5125;
constexpr int FLOAT = 5126;

template <class T> std::vector<uint8_t> bytes_of(const std::vector<T>& values) {
    std::vector<uint8_t> out(values.size() * sizeof(T));
    std::memcpy(out.data(), values.data(), out.size());
    return out;
}

std::vector<uint8_t> encode_attributes(const std::vector<uint8_t>& raw, size_t stride) {
    size_t count = raw.size() / stride;
    std::vector<uint8_t> out(meshopt_encodeVertexBufferBound(count, stride));
    out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), raw.data(), count, stride));
    return out;
}

std::vector<uint8_t> encode_triangles(const std::vector<uint32_t>& indices, size_t vertex_count) {
    std::vector<uint8_t> out(meshopt_encodeIndexBufferBound(indices.size(), vertex_count));
    out.resize(meshopt_encodeIndexBuffer(out.data(), out.size(), indices.data(), indices.size()));
    return out;
}

std::vector<uint8_t> encode_sequence(const std::vector<uint32_t>& indices, size_t vertex_count) {
    std::vector<uint8_t> out(meshopt_encodeIndexSequenceBound(indices.size(), vertex_count));
    out.resize(meshopt_encodeIndexSequence(out.data(), out.size(), indices.data(), indices.size()));
    return out;
}

void pad4(std::vector<uint8_t>& bytes, uint8_t fill) {
    bytes.resize((bytes.size() + 3) / 4 * 4, fill);
}

std::vector<uint8_t> glb(const json& doc, std::vector<uint8_t> bin) {
    std::string text = doc.dump();
    std::vector<uint8_t> json_chunk(text.begin(), text.end());
    pad4(json_chunk, ' ');
    pad4(bin, 0);
    std::vector<uint8_t> out;
    auto u32 = [&](uint32_t v) {
        for (int i = 0; i < 4; ++i) {
            out.push_back(uint8_t(v >> (8 * i)));
        }
    };
    u32(0x46546C67); // "glTF"
    u32(2);
    u32(uint32_t(12 + 8 + json_chunk.size() + 8 + bin.size()));
    u32(uint32_t(json_chunk.size()));
    u32(0x4E4F534A); // JSON
    out.insert(out.end(), json_chunk.begin(), json_chunk.end());
    u32(uint32_t(bin.size()));
    u32(0x004E4942); // BIN
    out.insert(out.end(), bin.begin(), bin.end());
    return out;
}

// The compressed bytes go to buffer 0 (c.bin, or a GLB's BIN chunk); every view's uncompressed
// layout is in buffer 1, a fallback buffer with no data, as gltf-transform writes them.
struct MeshoptDoc {
    std::string extension = "EXT_meshopt_compression";
    json gltf = {{"asset", {{"version", "2.0"}}}};
    std::vector<uint8_t> bin;
    uint64_t fallback_length = 0;

    // A view of `count` elements of `stride` bytes, compressed as `encoded`; vertex views carry
    // byteStride on the parent view too.
    int view(const std::vector<uint8_t>& encoded, size_t count, size_t stride, const char* mode,
             const char* filter = "NONE", bool vertex = true) {
        pad4(bin, 0);
        json ext = {{"buffer", 0},          {"byteOffset", bin.size()}, {"byteLength", encoded.size()},
                    {"byteStride", stride}, {"count", count},           {"mode", mode}};
        if (std::string(filter) != "NONE") {
            ext["filter"] = filter;
        }
        bin.insert(bin.end(), encoded.begin(), encoded.end());
        json view = {{"buffer", 1},
                     {"byteOffset", fallback_length},
                     {"byteLength", count * stride},
                     {"extensions", {{extension, ext}}}};
        if (vertex) {
            view["byteStride"] = stride;
        }
        fallback_length += (count * stride + 3) / 4 * 4;
        gltf["bufferViews"].push_back(view);
        return int(gltf["bufferViews"].size() - 1);
    }
    int accessor(int view, int component_type, const char* type, size_t count, bool normalized = false) {
        gltf["accessors"].push_back(
            {{"bufferView", view}, {"componentType", component_type}, {"count", count}, {"type", type}});
        if (normalized) {
            gltf["accessors"].back()["normalized"] = true;
        }
        return int(gltf["accessors"].size() - 1);
    }
    json& ext(int view) { return gltf["bufferViews"][size_t(view)]["extensions"][extension]; }

    // The document with its buffers: buffer 0 as the file c.bin or (glb) the BIN chunk.
    json finished(bool glb = false) const {
        json doc = gltf;
        doc["extensionsUsed"] = {extension, "KHR_mesh_quantization"};
        doc["extensionsRequired"] = {extension, "KHR_mesh_quantization"};
        json compressed = {{"byteLength", bin.size()}};
        if (!glb) {
            compressed["uri"] = "c.bin";
        }
        doc["buffers"] = {
            compressed,
            {{"byteLength", fallback_length}, {"extensions", {{extension, {{"fallback", true}}}}}}};
        return doc;
    }
};

// The quad both meshes use, and what went into each compressed stream.
const std::vector<int16_t> SHORT_POSITIONS = {0, 0, 0, 0, 100, 0, 0, 0, 100, 200, 0, 0, 0, 200, 0, 0};
const std::vector<float> FLOAT_POSITIONS = {0.1f,  -2.5f, 3.0f, 1.75f, 0.0f, 1e-3f,
                                            -7.0f, 12.5f, 0.5f, 0.0f,  4.0f, -0.25f};
const std::vector<float> NORMALS = {0, 0, 1, 0, 0.6f, 0, 0.8f, 0, 0, -0.6f, 0.8f, 0, -0.48f, 0.6f, 0.64f, 0};
// Unit quaternions whose largest component is positive: the encoder stores q or -q (the same
// rotation), and with these it keeps q.
const std::vector<float> QUATERNIONS = {0,    0,    0,    1,    0.6f, 0,     0, 0.8f,
                                        0.5f, 0.5f, 0.5f, 0.5f, 0,    -0.6f, 0, 0.8f};
const std::vector<uint32_t> QUAD = {0, 1, 2, 0, 2, 3};

struct Filtered {
    std::vector<uint8_t> encoded; // the filter's input, as the attribute codec stores it
    std::vector<uint8_t> decoded; // what the loader must see: the filter applied by the decoder
};

template <class Encode, class Decode>
Filtered filtered(size_t count, size_t stride, Encode encode, Decode decode) {
    Filtered f;
    f.encoded.resize(count * stride);
    encode(f.encoded.data());
    f.decoded = f.encoded;
    decode(f.decoded.data());
    return f;
}

class Meshopt : public ModelDir {
protected:
    // Two meshes over the quad: positions SHORT (no filter) and FLOAT (EXPONENTIAL), normals BYTE
    // normalized (OCTAHEDRAL), texture coordinates SHORT normalized (QUATERNION, read as the
    // quaternions' x and y), indices in TRIANGLES mode as USHORT and INDICES mode as UINT.
    // bufferViews 0..5 are made in this order: the rule tests name them by index.
    MeshoptDoc quad_doc(const char* extension = "EXT_meshopt_compression") {
        MeshoptDoc doc;
        doc.extension = extension;
        normals_ = filtered(
            4, 4, [](uint8_t* out) { meshopt_encodeFilterOct(out, 4, 4, 8, NORMALS.data()); },
            [](uint8_t* out) { meshopt_decodeFilterOct(out, 4, 4); });
        floats_ = filtered(
            4, 12, [](uint8_t* out) { meshopt_encodeFilterExp(out, 4, 12, 15, FLOAT_POSITIONS.data()); },
            [](uint8_t* out) { meshopt_decodeFilterExp(out, 4, 12); });
        quats_ = filtered(
            4, 8, [](uint8_t* out) { meshopt_encodeFilterQuat(out, 4, 8, 12, QUATERNIONS.data()); },
            [](uint8_t* out) { meshopt_decodeFilterQuat(out, 4, 8); });
        // Four vertices of `stride` bytes, compressed in mode ATTRIBUTES with `filter`.
        auto attribute = [&](const std::vector<uint8_t>& raw, size_t stride, const char* filter,
                             int component_type, const char* type, bool normalized) {
            return doc.accessor(doc.view(encode_attributes(raw, stride), 4, stride, "ATTRIBUTES", filter),
                                component_type, type, 4, normalized);
        };
        int pos = attribute(bytes_of(SHORT_POSITIONS), 8, "NONE", SHORT, "VEC3", false);
        int normal = attribute(normals_.encoded, 4, "OCTAHEDRAL", BYTE, "VEC3", true);
        int tri = doc.accessor(doc.view(encode_triangles(QUAD, 4), 6, 2, "TRIANGLES", "NONE", false), USHORT,
                               "SCALAR", 6);
        int fpos = attribute(floats_.encoded, 12, "EXPONENTIAL", FLOAT, "VEC3", false);
        int uv = attribute(quats_.encoded, 8, "QUATERNION", SHORT, "VEC2", true);
        int seq = doc.accessor(doc.view(encode_sequence(QUAD, 4), 6, 4, "INDICES", "NONE", false), UINT,
                               "SCALAR", 6);
        // POSITION's bounds, which the spec requires: of the stored (decoded) values.
        doc.gltf["accessors"][size_t(pos)]["min"] = {0, 0, 0};
        doc.gltf["accessors"][size_t(pos)]["max"] = {100, 200, 0};
        std::vector<float> fxyz(12);
        std::memcpy(fxyz.data(), floats_.decoded.data(), 48);
        for (size_t c = 0; c < 3; ++c) {
            doc.gltf["accessors"][size_t(fpos)]["min"][c] = std::min({fxyz[c], fxyz[3 + c], fxyz[6 + c], fxyz[9 + c]});
            doc.gltf["accessors"][size_t(fpos)]["max"][c] = std::max({fxyz[c], fxyz[3 + c], fxyz[6 + c], fxyz[9 + c]});
        }
        doc.gltf["meshes"] = {
            {{"primitives", {{{"attributes", {{"POSITION", pos}, {"NORMAL", normal}}}, {"indices", tri}}}}},
            {{"primitives",
              {{{"attributes", {{"POSITION", fpos}, {"NORMAL", normal}, {"TEXCOORD_0", uv}}},
                {"indices", seq}}}}}};
        doc.gltf["nodes"] = {{{"mesh", 0}}, {{"mesh", 1}}};
        doc.gltf["scenes"] = {{{"nodes", {0, 1}}}};
        return doc;
    }

    std::filesystem::path write_gltf(const MeshoptDoc& doc) {
        write_bytes("c.bin", doc.bin);
        return write_json("m.gltf", doc.finished());
    }

    // Both primitives hold exactly what the encoders were given, through each filter's decoder.
    void expect_quad(const scene::Model& m) {
        ASSERT_EQ(m.primitives.size(), 2u);
        ASSERT_EQ(m.vertices.size(), 8u);
        for (size_t p = 0; p < 2; ++p) {
            std::vector<uint32_t> indices(m.indices.begin() + m.primitives[p].first_index,
                                          m.indices.begin() + m.primitives[p].first_index + 6);
            EXPECT_EQ(indices, QUAD) << "primitive " << p;
        }
        for (size_t v = 0; v < 4; ++v) {
            const scene::Vertex& a = m.vertices[size_t(m.primitives[0].vertex_offset) + v];
            const scene::Vertex& b = m.vertices[size_t(m.primitives[1].vertex_offset) + v];
            EXPECT_EQ(a.position, glm::vec3(SHORT_POSITIONS[4 * v], SHORT_POSITIONS[4 * v + 1],
                                            SHORT_POSITIONS[4 * v + 2]));
            glm::vec3 exp_position;
            std::memcpy(&exp_position, floats_.decoded.data() + 12 * v, 12);
            EXPECT_EQ(b.position, exp_position) << v;
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(b.position[c], FLOAT_POSITIONS[3 * v + size_t(c)], 1e-3f) << v;
            }
            const auto* n = reinterpret_cast<const int8_t*>(normals_.decoded.data() + 4 * v);
            glm::vec3 exp_normal = glm::normalize(glm::vec3(n[0], n[1], n[2]) / 127.0f);
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(a.normal[c], exp_normal[c], 1e-6f) << v;
                EXPECT_NEAR(a.normal[c], NORMALS[4 * v + size_t(c)], 0.02f) << v;
            }
            int16_t q[4];
            std::memcpy(q, quats_.decoded.data() + 8 * v, 8);
            EXPECT_EQ(b.uv0, glm::vec2(float(q[0] / 32767.0), float(q[1] / 32767.0))) << v;
            EXPECT_NEAR(b.uv0.x, QUATERNIONS[4 * v], 2e-3f) << v;
            EXPECT_NEAR(b.uv0.y, QUATERNIONS[4 * v + 1], 2e-3f) << v;
        }
    }

    Filtered normals_;
    Filtered floats_;
    Filtered quats_;
};

TEST_F(Meshopt, EveryModeAndFilterDecodes) {
    MeshoptDoc doc = quad_doc();
    scene::Model m = scene::load_gltf(write_gltf(doc), {});
    expect_quad(m);
    EXPECT_TRUE(m.warnings.empty());
}

TEST_F(Meshopt, KhrExtensionIsTheSameBitstream) {
    expect_quad(scene::load_gltf(write_gltf(quad_doc("KHR_meshopt_compression")), {}));
}

// In a GLB the fallback buffer is buffer 1 with no uri; it claims more bytes than the file has,
// so reading it (as tinygltf would, from the BIN chunk) would fail.
TEST_F(Meshopt, GlbFallbackBufferIsNeverRead) {
    MeshoptDoc doc = quad_doc();
    json gltf = doc.finished(true);
    gltf["buffers"][1]["byteLength"] = 1u << 20;
    std::vector<uint8_t> file = glb(gltf, doc.bin);
    ASSERT_LT(file.size(), 1u << 20);
    expect_quad(scene::load_gltf(write_bytes("m.glb", file), {}));
}

TEST_F(Meshopt, GltfFallbackBufferWithAFileIsNotOpened) {
    MeshoptDoc doc = quad_doc();
    write_bytes("c.bin", doc.bin);
    json gltf = doc.finished();
    gltf["buffers"][1]["uri"] = "missing.bin";
    expect_quad(scene::load_gltf(write_json("m.gltf", gltf), {}));
}

// KHR_mesh_quantization after the meshopt decoder as without it: a normalized SHORT is value / 32767.
TEST_F(Meshopt, QuantizedAttributesKeepTheirMeaning) {
    MeshoptDoc doc = quad_doc();
    doc.gltf["accessors"][0]["normalized"] = true;
    scene::Model m = scene::load_gltf(write_gltf(doc), {});
    EXPECT_NEAR(m.vertices[2].position.x, 100.0f / 32767.0f, 1e-7f);
    EXPECT_NEAR(m.vertices[2].position.y, 200.0f / 32767.0f, 1e-7f);
}

struct BadCase {
    const char* name;
    std::function<void(json&)> change; // on the finished document
    std::string message;
};

TEST_F(Meshopt, EachRuleIsEnforcedWithItsMessage) {
    const std::string e0 = "m.gltf: bufferViews[0].extensions.EXT_meshopt_compression";
    const std::string e1 = "m.gltf: bufferViews[1].extensions.EXT_meshopt_compression";
    const std::string e2 = "m.gltf: bufferViews[2].extensions.EXT_meshopt_compression";
    const MeshoptDoc reference = quad_doc();
    const std::string bin_size = std::to_string(reference.bin.size());
    const std::string view0_length =
        reference.gltf["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["byteLength"].dump();
    auto ext = [](json& gltf, int view) -> json& {
        return gltf["bufferViews"][size_t(view)]["extensions"]["EXT_meshopt_compression"];
    };
    std::vector<BadCase> cases = {
        {"mode", [&](json& g) { ext(g, 0)["mode"] = "STRIPS"; },
         e0 + ".mode: 'STRIPS' is not ATTRIBUTES, TRIANGLES or INDICES"},
        {"filter", [&](json& g) { ext(g, 0)["filter"] = "COLOR"; },
         e0 + ".filter: 'COLOR' is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL"},
        {"mode type", [&](json& g) { ext(g, 0)["mode"] = 0; }, e0 + ".mode: expected a string, got number"},
        {"count missing", [&](json& g) { ext(g, 0).erase("count"); },
         e0 + ": required property 'count' is missing"},
        {"attribute stride", [&](json& g) { ext(g, 0)["byteStride"] = 6; },
         e0 + ".byteStride: byteStride 6 is not a multiple of 4 in 4..256 (mode ATTRIBUTES)"},
        {"parent stride", [&](json& g) { g["bufferViews"][0]["byteStride"] = 12; },
         e0 + ".byteStride: 8 differs from the bufferView's byteStride 12"},
        {"byteLength", [&](json& g) { ext(g, 0)["count"] = 3; },
         e0 + ": count 3 * byteStride 8 is not the bufferView's byteLength 32"},
        {"index stride", [&](json& g) { ext(g, 2)["byteStride"] = 1; },
         e2 + ".byteStride: byteStride 1 is not 2 or 4 (mode TRIANGLES)"},
        {"triangle count", [&](json& g) { ext(g, 2)["count"] = 4; },
         e2 + ".count: 4 is not a multiple of 3 (mode TRIANGLES)"},
        {"index filter", [&](json& g) { ext(g, 2)["filter"] = "OCTAHEDRAL"; },
         e2 + ".filter: mode TRIANGLES takes no filter"},
        {"octahedral stride",
         [&](json& g) {
             ext(g, 0)["filter"] = "OCTAHEDRAL";
             ext(g, 0)["byteStride"] = 12;
         },
         e0 + ".byteStride: byteStride 12 is not 4 or 8 (filter OCTAHEDRAL)"},
        {"quaternion stride", [&](json& g) { ext(g, 1)["filter"] = "QUATERNION"; },
         e1 + ".byteStride: byteStride 4 is not 8 (filter QUATERNION)"},
        {"range", [&](json& g) { ext(g, 0)["byteOffset"] = reference.bin.size(); },
         e0 + ": byteOffset " + bin_size + " + byteLength " + view0_length + " is outside the buffer (" +
             bin_size + " bytes)"},
        {"source is fallback", [&](json& g) { ext(g, 0)["buffer"] = 1; },
         e0 + ".buffer: buffer 1 is a fallback buffer, which holds no data"},
        {"plain view on fallback", [&](json& g) { g["bufferViews"][0].erase("extensions"); },
         "m.gltf: bufferViews[0].buffer: buffer 1 is a meshopt fallback buffer, which holds no data; only a "
         "meshopt-compressed bufferView may use it"},
        {"fallback type",
         [&](json& g) { g["buffers"][1]["extensions"]["EXT_meshopt_compression"]["fallback"] = "yes"; },
         "m.gltf: buffers[1].extensions.EXT_meshopt_compression.fallback: expected a boolean, got string"},
        {"both extensions",
         [&](json& g) { g["bufferViews"][0]["extensions"]["KHR_meshopt_compression"] = ext(g, 0); },
         "m.gltf: bufferViews[0].extensions: EXT_ and KHR_meshopt_compression must not both compress one "
         "bufferView"},
        {"truncated", [&](json& g) { ext(g, 0)["byteLength"] = 6; },
         e0 + ": the compressed data does not decode as mode ATTRIBUTES (libmeshoptimizer error -2)"},
    };
    for (const BadCase& c : cases) {
        MeshoptDoc doc = quad_doc();
        json gltf = doc.finished();
        c.change(gltf);
        write_bytes("c.bin", doc.bin);
        EXPECT_EQ(error_of(write_json("m.gltf", gltf)), c.message) << c.name;
    }
}

TEST_F(Meshopt, AttributeBitstreamVersionOneIsNamed) {
    MeshoptDoc doc = quad_doc();
    ASSERT_EQ(doc.bin[0], 0xa0);
    doc.bin[0] = 0xa1;
    EXPECT_EQ(error_of(write_gltf(doc)),
              "m.gltf: bufferViews[0].extensions.EXT_meshopt_compression: attribute "
              "bitstream version 1 needs a newer libmeshoptimizer than 0.18");
}

TEST_F(Meshopt, KhrColourFilterIsNamed) {
    MeshoptDoc doc;
    doc.extension = "KHR_meshopt_compression";
    doc.view(encode_attributes(std::vector<uint8_t>(16, 7), 4), 4, 4, "ATTRIBUTES", "COLOR");
    EXPECT_EQ(error_of(write_gltf(doc)), "m.gltf: bufferViews[0].extensions.KHR_meshopt_compression.filter: "
                                         "'COLOR' needs a newer libmeshoptimizer than 0.18");
}

// The decoded size is checked before anything is allocated: a view that claims 1 TiB (inside a
// fallback buffer that claims as much) fails at once.
TEST_F(Meshopt, DecodedSizeIsCheckedAgainstTheLimit) {
    MeshoptDoc doc = quad_doc();
    json gltf = doc.finished();
    const uint64_t tera = 1ull << 40;
    gltf["buffers"][1]["byteLength"] = tera;
    gltf["bufferViews"][0]["byteLength"] = tera;
    gltf["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["count"] = tera / 8;
    write_bytes("c.bin", doc.bin);
    EXPECT_EQ(error_of(write_json("m.gltf", gltf)),
              "m.gltf: bufferViews[0].extensions.EXT_meshopt_compression: decoding 1099511627776 bytes takes "
              "the buffers and decoded views over the limit of 2147483648 bytes");
    // The quad decodes 32 + 16 + 12 + 48 + 32 + 24 bytes; with its compressed buffer, a limit
    // just under that total fails on the last view. (The padding keeps the limit above the
    // .gltf file's own size, which is checked against it too.)
    doc.bin.resize(doc.bin.size() + 65536);
    scene::LoadOptions options;
    options.limits.max_total_bytes = doc.bin.size() + 32 + 16 + 12 + 48 + 32 + 24 - 1;
    EXPECT_EQ(
        error_of(write_gltf(doc), options),
        "m.gltf: bufferViews[5].extensions.EXT_meshopt_compression: decoding 24 bytes takes the buffers "
        "and decoded views over the limit of " +
            std::to_string(options.limits.max_total_bytes) + " bytes");
    options.limits.max_total_bytes += 1;
    EXPECT_EQ(error_of(write_gltf(doc), options), "(loaded)");
}

} // namespace
