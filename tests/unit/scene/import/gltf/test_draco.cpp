// KHR_draco_mesh_compression with meshes encoded here by libdraco's encoder: the decoded geometry
// of both encodings and every attribute the extension maps, the conversion to each accessor's
// declared componentType, the fallback rule, and the bad cases with their exact messages.
#include <array>
#include <cmath>
#include <fstream>
#include <map>

#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "scene/import/gltf/accessor.h"
#include "scene/import/gltf/draco.h"
#include "scene/import/gltf/loader.h"

namespace {

using nlohmann::json;
using scene::gltf::DRACO_EXTENSION;

constexpr int UBYTE = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int USHORT = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int FLOAT = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr uint64_t LIMIT = 1u << 20;

// A 3x3 grid of vertices, not flat, two triangles per cell, every vertex used; one value per
// vertex for each attribute glTF maps.
struct Grid {
    static constexpr uint32_t VERTICES = 9;
    std::vector<float> position, normal, texcoord, tangent, weights;
    std::vector<uint8_t> color, joints;
    std::vector<uint32_t> indices;

    Grid() {
        for (uint32_t y = 0; y < 3; ++y) {
            for (uint32_t x = 0; x < 3; ++x) {
                position.insert(position.end(), {0.5f * float(x), 0.25f * float(y), 0.125f * float(x * y)});
                normal.insert(normal.end(), {0.0f, 0.6f, 0.8f});
                texcoord.insert(texcoord.end(), {0.5f * float(x), 1.0f - 0.5f * float(y)});
                tangent.insert(tangent.end(), {1.0f, 0.0f, 0.0f, x % 2 == 0 ? 1.0f : -1.0f});
                weights.insert(weights.end(), {0.5f, 0.25f, 0.25f, 0.0f});
                color.insert(color.end(), {uint8_t(100 * x), uint8_t(100 * y), 50, 255});
                joints.insert(joints.end(), {uint8_t(x), uint8_t(y), 1, 0});
            }
        }
        for (uint32_t y = 0; y < 2; ++y) {
            for (uint32_t x = 0; x < 2; ++x) {
                uint32_t a = y * 3 + x;
                indices.insert(indices.end(), {a, a + 1, a + 3, a + 1, a + 4, a + 3});
            }
        }
    }
};

// One Draco attribute: its glTF name, how the encoder stores it, and the grid's values. TANGENT,
// JOINTS and WEIGHTS are GENERIC, as glTF encoders write them.
struct AttributeSpec {
    const char* name;
    draco::GeometryAttribute::Type type;
    draco::DataType data_type;
    int components;
    bool normalized;
    const void* values;
};

std::vector<AttributeSpec> specs_of(const Grid& g) {
    using draco::GeometryAttribute;
    return {{"POSITION", GeometryAttribute::POSITION, draco::DT_FLOAT32, 3, false, g.position.data()},
            {"NORMAL", GeometryAttribute::NORMAL, draco::DT_FLOAT32, 3, false, g.normal.data()},
            {"TEXCOORD_0", GeometryAttribute::TEX_COORD, draco::DT_FLOAT32, 2, false, g.texcoord.data()},
            {"COLOR_0", GeometryAttribute::COLOR, draco::DT_UINT8, 4, true, g.color.data()},
            {"TANGENT", GeometryAttribute::GENERIC, draco::DT_FLOAT32, 4, false, g.tangent.data()},
            {"JOINTS_0", GeometryAttribute::GENERIC, draco::DT_UINT8, 4, false, g.joints.data()},
            {"WEIGHTS_0", GeometryAttribute::GENERIC, draco::DT_FLOAT32, 4, false, g.weights.data()}};
}

struct Encoded {
    std::vector<uint8_t> bytes;
    std::map<std::string, uint32_t> ids; // glTF name -> Draco unique id
};

// `speed` is libdraco's encoding speed, 5 (its default) to 0 (its most compact: texture coordinates
// then use the orientation predictor).
Encoded encode(const Grid& g, const std::vector<AttributeSpec>& specs, int method, bool quantize, int speed = 5) {
    draco::Mesh mesh;
    mesh.set_num_points(Grid::VERTICES);
    for (size_t i = 0; i < g.indices.size(); i += 3) {
        mesh.AddFace({draco::PointIndex(g.indices[i]), draco::PointIndex(g.indices[i + 1]),
                      draco::PointIndex(g.indices[i + 2])});
    }
    Encoded out;
    for (const AttributeSpec& spec : specs) {
        int64_t stride = draco::DataTypeLength(spec.data_type) * spec.components;
        draco::GeometryAttribute attribute;
        attribute.Init(spec.type, nullptr, uint8_t(spec.components), spec.data_type, spec.normalized, stride,
                       0);
        int id = mesh.AddAttribute(attribute, true, Grid::VERTICES);
        for (uint32_t v = 0; v < Grid::VERTICES; ++v) {
            mesh.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(v),
                                                  static_cast<const uint8_t*>(spec.values) + v * stride);
        }
        out.ids[spec.name] = mesh.attribute(id)->unique_id();
    }
    draco::Encoder encoder;
    encoder.SetEncodingMethod(method);
    encoder.SetSpeedOptions(speed, speed);
    if (quantize) {
        encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 14);
        encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, 10);
        encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, 12);
        encoder.SetAttributeQuantization(draco::GeometryAttribute::GENERIC, 12);
    }
    draco::EncoderBuffer buffer;
    draco::Status status = encoder.EncodeMeshToBuffer(mesh, &buffer);
    EXPECT_TRUE(status.ok()) << status.error_msg_string();
    out.bytes.assign(buffer.data(), buffer.data() + buffer.size());
    return out;
}

Encoded encode_grid(const Grid& g, int method, bool quantize) {
    return encode(g, specs_of(g), method, quantize);
}

std::vector<uint8_t> encode_point_cloud(const Grid& g) {
    draco::PointCloud cloud;
    cloud.set_num_points(Grid::VERTICES);
    draco::GeometryAttribute attribute;
    attribute.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, 12, 0);
    int id = cloud.AddAttribute(attribute, true, Grid::VERTICES);
    for (uint32_t v = 0; v < Grid::VERTICES; ++v) {
        cloud.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(v), &g.position[v * 3]);
    }
    draco::Encoder encoder;
    draco::EncoderBuffer buffer;
    EXPECT_TRUE(encoder.EncodePointCloudToBuffer(cloud, &buffer).ok());
    return {buffer.data(), buffer.data() + buffer.size()};
}

// The accessor each attribute of the grid declares (as gltf-transform writes them: no bufferView).
struct AccessorSpec {
    int component_type;
    int type;
    bool normalized;
};
const std::map<std::string, AccessorSpec> DECLARED{
    {"POSITION", {FLOAT, TINYGLTF_TYPE_VEC3, false}},   {"NORMAL", {FLOAT, TINYGLTF_TYPE_VEC3, false}},
    {"TEXCOORD_0", {FLOAT, TINYGLTF_TYPE_VEC2, false}}, {"COLOR_0", {UBYTE, TINYGLTF_TYPE_VEC4, true}},
    {"TANGENT", {FLOAT, TINYGLTF_TYPE_VEC4, false}},    {"JOINTS_0", {UBYTE, TINYGLTF_TYPE_VEC4, false}},
    {"WEIGHTS_0", {FLOAT, TINYGLTF_TYPE_VEC4, false}}};

// A parsed model as tinygltf leaves it: the Draco bytes in buffer 0, accessor 0 the indices,
// one accessor per attribute, one primitive with the extension.
tinygltf::Model model_of(const Encoded& e) {
    tinygltf::Model model;
    model.buffers.resize(1);
    model.buffers[0].data = e.bytes;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteLength = e.bytes.size();
    model.bufferViews.push_back(view);
    tinygltf::Accessor indices;
    indices.componentType = USHORT;
    indices.type = TINYGLTF_TYPE_SCALAR;
    indices.count = Grid().indices.size();
    model.accessors.push_back(indices);
    tinygltf::Primitive prim;
    prim.indices = 0;
    prim.mode = 4;
    tinygltf::Value::Object ids;
    for (const auto& [name, declared] : DECLARED) {
        tinygltf::Accessor acc;
        acc.componentType = declared.component_type;
        acc.type = declared.type;
        acc.normalized = declared.normalized;
        acc.count = Grid::VERTICES;
        prim.attributes[name] = int(model.accessors.size());
        model.accessors.push_back(acc);
        ids[name] = tinygltf::Value(int(e.ids.at(name)));
    }
    tinygltf::Value::Object ext{{"bufferView", tinygltf::Value(0)}, {"attributes", tinygltf::Value(ids)}};
    prim.extensions[DRACO_EXTENSION] = tinygltf::Value(ext);
    model.meshes.resize(1);
    model.meshes[0].primitives.push_back(prim);
    return model;
}

void set_id(tinygltf::Model& model, const std::string& name, int id) {
    tinygltf::Value& ext = model.meshes[0].primitives[0].extensions[DRACO_EXTENSION];
    tinygltf::Value::Object object = ext.Get<tinygltf::Value::Object>();
    tinygltf::Value::Object ids = object["attributes"].Get<tinygltf::Value::Object>();
    ids[name] = tinygltf::Value(id);
    object["attributes"] = tinygltf::Value(ids);
    ext = tinygltf::Value(object);
}

class DracoStage : public testing::Test {
protected:
    scene::gltf::Context ctx{"t.glb", {}};
    Grid grid;

    // Decodes and checks the rewritten accessors as the later stages will.
    void decode(tinygltf::Model& model, uint64_t limit = LIMIT) {
        scene::gltf::decode_draco_primitives(ctx, model, limit);
        scene::gltf::validate_accessors(ctx, model, limit);
    }
    std::string error_of(tinygltf::Model& model, uint64_t limit = LIMIT) {
        try {
            decode(model, limit);
        } catch (const base::InputError& e) {
            return e.what();
        }
        return "(decoded)";
    }
    std::vector<float> floats(const tinygltf::Model& model, const std::string& name) {
        return scene::gltf::read_floats(ctx, model, model.meshes[0].primitives[0].attributes.at(name), name);
    }
};

TEST_F(DracoStage, SequentialIsExactInEveryAttribute) {
    tinygltf::Model model = model_of(encode_grid(grid, draco::MESH_SEQUENTIAL_ENCODING, false));
    decode(model);
    const tinygltf::Primitive& prim = model.meshes[0].primitives[0];
    EXPECT_EQ(scene::gltf::read_uints(model, prim.indices), grid.indices);
    EXPECT_EQ(floats(model, "POSITION"), grid.position);
    EXPECT_EQ(floats(model, "NORMAL"), grid.normal);
    EXPECT_EQ(floats(model, "TEXCOORD_0"), grid.texcoord);
    EXPECT_EQ(floats(model, "TANGENT"), grid.tangent);
    EXPECT_EQ(floats(model, "WEIGHTS_0"), grid.weights);
    EXPECT_EQ(floats(model, "JOINTS_0"), std::vector<float>(grid.joints.begin(), grid.joints.end()));
    std::vector<float> color = floats(model, "COLOR_0");
    ASSERT_EQ(color.size(), grid.color.size());
    for (size_t i = 0; i < color.size(); ++i) {
        EXPECT_EQ(color[i], float(grid.color[i] / 255.0)) << i;
    }
    // New accessors in a new buffer, declared types kept; the originals are untouched.
    EXPECT_EQ(model.buffers.size(), 2u);
    const tinygltf::Accessor& joints = model.accessors[size_t(prim.attributes.at("JOINTS_0"))];
    EXPECT_EQ(joints.componentType, UBYTE);
    EXPECT_EQ(model.bufferViews[size_t(joints.bufferView)].buffer, 1);
    EXPECT_EQ(model.accessors[size_t(prim.indices)].componentType, USHORT);
    EXPECT_EQ(model.accessors[0].bufferView, -1);
}

// Edgebreaker reorders vertices and quantisation moves them: each decoded vertex must be a grid
// vertex within the quantisation step, with that vertex's other attributes, and each decoded
// triangle one of the grid's with its winding.
TEST_F(DracoStage, EdgebreakerQuantisedMatchesWithinTheSteps) {
    tinygltf::Model model = model_of(encode_grid(grid, draco::MESH_EDGEBREAKER_ENCODING, true));
    decode(model);
    std::vector<float> position = floats(model, "POSITION");
    std::vector<float> normal = floats(model, "NORMAL");
    std::vector<float> texcoord = floats(model, "TEXCOORD_0");
    std::vector<float> tangent = floats(model, "TANGENT");
    std::vector<float> weights = floats(model, "WEIGHTS_0");
    std::vector<float> joints = floats(model, "JOINTS_0");
    std::vector<float> color = floats(model, "COLOR_0");
    ASSERT_EQ(position.size(), grid.position.size());
    auto near = [](const float* a, const float* b, size_t n, float tolerance) {
        for (size_t i = 0; i < n; ++i) {
            if (std::abs(a[i] - b[i]) > tolerance) {
                return false;
            }
        }
        return true;
    };
    std::vector<uint32_t> original_of(Grid::VERTICES);
    for (uint32_t v = 0; v < Grid::VERTICES; ++v) {
        uint32_t match = Grid::VERTICES;
        for (uint32_t o = 0; o < Grid::VERTICES; ++o) {
            match = near(&position[v * 3], &grid.position[o * 3], 3, 1e-4f) ? o : match;
        }
        ASSERT_LT(match, Grid::VERTICES) << "decoded vertex " << v << " is no grid vertex";
        original_of[v] = match;
        EXPECT_TRUE(near(&normal[v * 3], &grid.normal[match * 3], 3, 1e-2f)) << v;
        EXPECT_TRUE(near(&texcoord[v * 2], &grid.texcoord[match * 2], 2, 3e-4f)) << v;
        EXPECT_TRUE(near(&tangent[v * 4], &grid.tangent[match * 4], 4, 1e-3f)) << v;
        EXPECT_TRUE(near(&weights[v * 4], &grid.weights[match * 4], 4, 1e-3f)) << v;
        for (size_t c = 0; c < 4; ++c) {
            EXPECT_EQ(joints[v * 4 + c], float(grid.joints[match * 4 + c])) << v;
            EXPECT_EQ(color[v * 4 + c], float(grid.color[match * 4 + c] / 255.0)) << v;
        }
    }
    auto canonical = [](std::array<uint32_t, 3> t) { // rotation keeps the winding
        while (t[0] != std::min({t[0], t[1], t[2]})) {
            t = {t[1], t[2], t[0]};
        }
        return t;
    };
    std::vector<std::array<uint32_t, 3>> expected, decoded;
    for (size_t i = 0; i < grid.indices.size(); i += 3) {
        expected.push_back(canonical({grid.indices[i], grid.indices[i + 1], grid.indices[i + 2]}));
    }
    std::vector<uint32_t> indices = scene::gltf::read_uints(model, model.meshes[0].primitives[0].indices);
    for (size_t i = 0; i < indices.size(); i += 3) {
        decoded.push_back(
            canonical({original_of[indices[i]], original_of[indices[i + 1]], original_of[indices[i + 2]]}));
    }
    std::sort(expected.begin(), expected.end());
    std::sort(decoded.begin(), decoded.end());
    EXPECT_EQ(decoded, expected);
}

TEST_F(DracoStage, WithoutIndicesAccessorTheFacesStillCount) {
    tinygltf::Model model = model_of(encode_grid(grid, draco::MESH_SEQUENTIAL_ENCODING, false));
    model.meshes[0].primitives[0].indices = -1;
    decode(model);
    const tinygltf::Primitive& prim = model.meshes[0].primitives[0];
    ASSERT_GE(prim.indices, 0);
    EXPECT_EQ(model.accessors[size_t(prim.indices)].componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    EXPECT_EQ(scene::gltf::read_uints(model, prim.indices), grid.indices);
}

TEST_F(DracoStage, ConvertsToTheDeclaredComponentType) {
    tinygltf::Model model = model_of(encode_grid(grid, draco::MESH_SEQUENTIAL_ENCODING, false));
    const tinygltf::Primitive& prim = model.meshes[0].primitives[0];
    tinygltf::Accessor& texcoord = model.accessors[size_t(prim.attributes.at("TEXCOORD_0"))];
    texcoord.componentType = USHORT; // KHR_mesh_quantization storage for Draco's floats
    texcoord.normalized = true;
    model.accessors[size_t(prim.attributes.at("JOINTS_0"))].componentType = USHORT;
    model.accessors[size_t(prim.attributes.at("COLOR_0"))].componentType =
        FLOAT; // Draco's flag says normalized
    model.accessors[size_t(prim.attributes.at("COLOR_0"))].normalized = false;
    decode(model);
    std::vector<float> uv = floats(model, "TEXCOORD_0");
    for (size_t i = 0; i < uv.size(); ++i) {
        EXPECT_EQ(uv[i], float(std::round(grid.texcoord[i] * 65535.0) / 65535.0)) << i;
    }
    EXPECT_EQ(floats(model, "JOINTS_0"), std::vector<float>(grid.joints.begin(), grid.joints.end()));
    std::vector<float> color = floats(model, "COLOR_0");
    for (size_t i = 0; i < color.size(); ++i) {
        EXPECT_EQ(color[i], float(grid.color[i] / 255.0)) << i;
    }
}

TEST_F(DracoStage, ValueThatTheTypeCannotHoldIsRefused) {
    tinygltf::Model model = model_of(encode_grid(grid, draco::MESH_SEQUENTIAL_ENCODING, false));
    model.accessors[size_t(model.meshes[0].primitives[0].attributes.at("POSITION"))].componentType = UBYTE;
    EXPECT_EQ(error_of(model),
              "t.glb: meshes[0].primitives[0].attributes.POSITION: decoded value 0.500000 of "
              "vertex 1 does not fit componentType UNSIGNED_BYTE");
}

TEST_F(DracoStage, CountsMustMatchTheAccessors) {
    tinygltf::Model model = model_of(encode_grid(grid, draco::MESH_EDGEBREAKER_ENCODING, true));
    model.accessors[size_t(model.meshes[0].primitives[0].attributes.at("NORMAL"))].count = 10;
    EXPECT_EQ(error_of(model),
              "t.glb: meshes[0].primitives[0].attributes.NORMAL: accessor 3 has count 10 but "
              "the Draco data decodes to 9 vertices");
    model = model_of(encode_grid(grid, draco::MESH_EDGEBREAKER_ENCODING, true));
    model.accessors[0].count = 21;
    EXPECT_EQ(error_of(model),
              "t.glb: meshes[0].primitives[0].indices: accessor 0 has count 21 but the Draco "
              "data decodes to 8 triangles (24 indices)");
}

TEST_F(DracoStage, AttributeIdsMustExist) {
    tinygltf::Model model = model_of(encode_grid(grid, draco::MESH_EDGEBREAKER_ENCODING, true));
    set_id(model, "NORMAL", 42);
    EXPECT_EQ(error_of(model),
              "t.glb: meshes[0].primitives[0].extensions.KHR_draco_mesh_compression.attributes."
              "NORMAL: attribute id 42 is not in the Draco data");
    model = model_of(encode_grid(grid, draco::MESH_EDGEBREAKER_ENCODING, true));
    set_id(model, "TEXCOORD_1", 0);
    EXPECT_EQ(error_of(model),
              "t.glb: meshes[0].primitives[0].extensions.KHR_draco_mesh_compression.attributes."
              "TEXCOORD_1: the primitive has no TEXCOORD_1 attribute (the extension's "
              "attributes must be a subset of the primitive's)");
    model = model_of(encode_grid(grid, draco::MESH_EDGEBREAKER_ENCODING, true));
    set_id(model, "NORMAL",
           int(encode_grid(grid, draco::MESH_EDGEBREAKER_ENCODING, true).ids.at("TEXCOORD_0")));
    EXPECT_EQ(error_of(model),
              "t.glb: meshes[0].primitives[0].extensions.KHR_draco_mesh_compression.attributes."
              "NORMAL: the Draco attribute has 2 components but accessor 3 has 3");
}

TEST_F(DracoStage, BadBitstreamsAreRefused) {
    Encoded encoded = encode_grid(grid, draco::MESH_EDGEBREAKER_ENCODING, true);
    const std::string ext = "t.glb: meshes[0].primitives[0].extensions.KHR_draco_mesh_compression: ";
    tinygltf::Model model = model_of(encoded);
    model.bufferViews[0].byteLength = encoded.bytes.size() / 2;
    EXPECT_EQ(error_of(model), ext + "Draco decoding failed: Failed to decode point attributes.");
    model = model_of(encoded);
    model.buffers[0].data.assign(encoded.bytes.size(), 'x');
    EXPECT_EQ(error_of(model), ext + "not Draco data: Not a Draco file.");
    model = model_of(encoded);
    model.buffers[0].data = encode_point_cloud(grid);
    model.bufferViews[0].byteLength = model.buffers[0].data.size();
    EXPECT_EQ(error_of(model), ext + "the Draco data is a point cloud, not a triangle mesh");
}

// libdraco sizes its tables from the header's counts before reading the data, so the header is
// read first: a sequential mesh that claims a billion triangles in 60 bytes is refused before
// libdraco sees it.
TEST_F(DracoStage, HeaderCountsAreCheckedBeforeDecoding) {
    Encoded encoded = encode_grid(grid, draco::MESH_SEQUENTIAL_ENCODING, false);
    const size_t header = 11; // "DRACO", version 2.2, mesh, method, flags (no metadata)
    ASSERT_EQ(encoded.bytes[header], grid.indices.size() / 3); // faces and points: one-byte varints
    ASSERT_EQ(encoded.bytes[header + 1], Grid::VERTICES);
    std::vector<uint8_t> huge(encoded.bytes.begin(), encoded.bytes.begin() + header);
    huge.insert(huge.end(), {0x80, 0x94, 0xEB, 0xDC, 0x03}); // 10^9 as a varint
    huge.insert(huge.end(), encoded.bytes.begin() + header + 1, encoded.bytes.end());
    const std::string ext = "t.glb: meshes[0].primitives[0].extensions.KHR_draco_mesh_compression: ";

    tinygltf::Model model = model_of(encoded);
    model.buffers[0].data = huge;
    model.bufferViews[0].byteLength = huge.size();
    EXPECT_EQ(error_of(model),
              "t.glb: meshes[0].primitives[0].indices: accessor 0 has count 24 but the Draco data "
              "decodes to 1000000000 triangles (3000000000 indices)");
    model.meshes[0].primitives[0].indices = -1; // then only the byte limit bounds the faces
    EXPECT_EQ(error_of(model), ext +
                                   "the decoded data (12000000648 bytes) takes the model past the limit of " +
                                   std::to_string(LIMIT) + " bytes");

    model = model_of(encoded);
    model.accessors[size_t(model.meshes[0].primitives[0].attributes.at("POSITION"))].count = 10;
    EXPECT_EQ(error_of(model),
              "t.glb: meshes[0].primitives[0].attributes.POSITION: accessor 4 has count 10 but "
              "the Draco data decodes to 9 vertices");
    model = model_of(encoded);
    model.buffers[0].data[6] = 1;
    EXPECT_EQ(error_of(model), ext + "Draco bitstream version 2.1 (KHR_draco_mesh_compression uses 2.2)");
    model = model_of(encoded);
    model.bufferViews[0].byteLength = header + 1;
    EXPECT_EQ(error_of(model), ext + "the Draco header is cut short");
}

// libdraco sizes a texture-coordinate attribute's orientation table from a 32-bit count in the
// middle of the stream and then fills it bit by bit, whatever data follows (2^31 - 1 bits: seconds
// from a kilobyte). Each four-byte window of an edgebreaker stream set to 2^31 - 1 in turn: the one
// that is that count is refused before the fill: a 256 MiB request against 4 MiB for each of the
// eight streams (seven attributes and the connectivity) and 32 per decoded byte.
TEST_F(DracoStage, CountsInsideTheStreamAreBoundedByTheDeclaredSize) {
    Encoded encoded = encode(grid, specs_of(grid), draco::MESH_EDGEBREAKER_ENCODING, true, 0);
    const std::string orientations =
        "libdraco asked for 268435456 bytes, past the 33576704 that 696 decoded bytes allow";
    int refused_orientations = 0;
    for (size_t at = 0; at + 4 <= encoded.bytes.size(); ++at) {
        tinygltf::Model model = model_of(encoded);
        const uint8_t count[4] = {0xFF, 0xFF, 0xFF, 0x7F};
        std::copy(count, count + 4, model.buffers[0].data.begin() + at);
        std::string error = error_of(model);
        refused_orientations += error.find(orientations) != std::string::npos;
    }
    EXPECT_EQ(refused_orientations, 1);
}

TEST_F(DracoStage, OnlyTrianglesAndWithinTheLimit) {
    tinygltf::Model model = model_of(encode_grid(grid, draco::MESH_SEQUENTIAL_ENCODING, false));
    model.meshes[0].primitives[0].mode = 0;
    EXPECT_EQ(error_of(model), "t.glb: meshes[0].primitives[0].mode: mode 0 with KHR_draco_mesh_compression: "
                               "only TRIANGLES (4) is supported");
    model = model_of(encode_grid(grid, draco::MESH_SEQUENTIAL_ENCODING, false));
    // 48 index bytes and 9 vertices of 3+3+2+1+4+1+4 floats-or-bytes: 48 + 108 + 108 + 72 + 36 + 144 + 36 +
    // 144.
    uint64_t decoded = 696;
    uint64_t limit = model.buffers[0].data.size() + decoded - 1;
    EXPECT_EQ(error_of(model, limit),
              "t.glb: meshes[0].primitives[0].extensions.KHR_draco_mesh_compression: the "
              "decoded data (696 bytes) takes the model past the limit of " +
                  std::to_string(limit) + " bytes");
    model = model_of(encode_grid(grid, draco::MESH_SEQUENTIAL_ENCODING, false));
    EXPECT_EQ(error_of(model, limit + 1), "(decoded)");
}

// Whole files through load_gltf: a GLB whose accessors have no bufferView (as encoders write
// them), the same as .gltf with a .bin file, and a file with an uncompressed fallback.
class DracoFile : public testing::Test {
protected:
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() /
        ("vkphong_draco_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    Grid grid;
    Encoded encoded = encode_grid(grid, draco::MESH_SEQUENTIAL_ENCODING, false);

    void SetUp() override { std::filesystem::create_directories(dir); }
    void TearDown() override { std::filesystem::remove_all(dir); }

    // The grid as glTF JSON: buffer 0 holds the Draco bytes (then `fallback`, when given, which
    // the accessors then point into), node 0 draws mesh 0.
    json document(const std::vector<float>& fallback = {}) {
        json attributes = json::object();
        json ids = json::object();
        json accessors =
            json::array({{{"componentType", USHORT}, {"count", grid.indices.size()}, {"type", "SCALAR"}}});
        for (const char* name : {"POSITION", "NORMAL"}) {
            attributes[name] = accessors.size();
            ids[name] = encoded.ids.at(name);
            accessors.push_back({{"componentType", FLOAT}, {"count", Grid::VERTICES}, {"type", "VEC3"}});
        }
        accessors[1]["min"] = {0.0, 0.0, 0.0}; // POSITION's bounds, which the spec requires
        accessors[1]["max"] = {1.0, 0.5, 0.5};
        json views = json::array({{{"buffer", 0}, {"byteLength", encoded.bytes.size()}}});
        if (!fallback.empty()) {
            views.push_back({{"buffer", 0}, {"byteOffset", padded()}, {"byteLength", fallback.size() * 4}});
            accessors[1]["bufferView"] = 1;
            accessors[2]["bufferView"] = 1;
        }
        json prim = {{"attributes", attributes},
                     {"indices", 0},
                     {"extensions", {{DRACO_EXTENSION, {{"bufferView", 0}, {"attributes", ids}}}}}};
        return {{"asset", {{"version", "2.0"}}},
                {"extensionsUsed", {DRACO_EXTENSION}},
                {"extensionsRequired", {DRACO_EXTENSION}},
                {"buffers", {{{"byteLength", padded() + fallback.size() * 4}}}},
                {"bufferViews", views},
                {"accessors", accessors},
                {"meshes", {{{"primitives", {prim}}}}},
                {"nodes", {{{"mesh", 0}}}},
                {"scenes", {{{"nodes", {0}}}}},
                {"scene", 0}};
    }
    size_t padded() const { return (encoded.bytes.size() + 3) & ~size_t(3); }
    std::vector<uint8_t> bin(const std::vector<float>& fallback = {}) const {
        std::vector<uint8_t> out = encoded.bytes;
        out.resize(padded(), 0);
        const auto* p = reinterpret_cast<const uint8_t*>(fallback.data());
        out.insert(out.end(), p, p + fallback.size() * 4);
        return out;
    }
    std::filesystem::path write_glb(const json& doc, const std::vector<uint8_t>& bin) {
        std::string text = doc.dump();
        text.resize((text.size() + 3) & ~size_t(3), ' ');
        std::vector<uint32_t> header{0x46546C67, 2, uint32_t(12 + 8 + text.size() + 8 + bin.size()),
                                     uint32_t(text.size()), 0x4E4F534A};
        std::filesystem::path file = dir / "grid.glb";
        std::ofstream out(file, std::ios::binary);
        out.write(reinterpret_cast<const char*>(header.data()), 20);
        out << text;
        std::array<uint32_t, 2> bin_header{uint32_t(bin.size()), 0x004E4942};
        out.write(reinterpret_cast<const char*>(bin_header.data()), 8);
        out.write(reinterpret_cast<const char*>(bin.data()), std::streamsize(bin.size()));
        return file;
    }
    static std::string error_of(const std::filesystem::path& file) {
        try {
            scene::load_gltf(file, {});
        } catch (const base::InputError& e) {
            return e.what();
        }
        return "(loaded)";
    }
    // The primitive's vertices are the grid's, scaled.
    void expect_positions(const scene::Model& model, size_t primitive, float scale) {
        const scene::Primitive& prim = model.primitives.at(primitive);
        ASSERT_EQ(prim.vertex_count, Grid::VERTICES);
        for (uint32_t v = 0; v < Grid::VERTICES; ++v) {
            glm::vec3 expected(grid.position[v * 3], grid.position[v * 3 + 1], grid.position[v * 3 + 2]);
            EXPECT_EQ(model.vertices[size_t(prim.vertex_offset) + v].position, scale * expected) << v;
        }
    }
    void expect_grid(const scene::Model& model) {
        expect_positions(model, 0, 1.0f);
        const scene::Primitive& prim = model.primitives.at(0);
        std::vector<uint32_t> indices(model.indices.begin() + prim.first_index,
                                      model.indices.begin() + prim.first_index + prim.index_count);
        EXPECT_EQ(indices, grid.indices);
    }
};

TEST_F(DracoFile, GlbWithoutBufferViewsLoads) {
    scene::LoadTimings timings;
    scene::Model model = scene::load_gltf(write_glb(document(), bin()), {}, &timings);
    expect_grid(model);
    EXPECT_TRUE(model.warnings.empty());
    EXPECT_GT(timings.mesh_decode_ms, 0.0);
}

TEST_F(DracoFile, GltfWithBinFileLoads) {
    json doc = document();
    doc["buffers"][0]["uri"] = "grid.bin";
    std::ofstream(dir / "grid.gltf") << doc.dump();
    std::vector<uint8_t> bytes = bin();
    std::ofstream(dir / "grid.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    expect_grid(scene::load_gltf(dir / "grid.gltf", {}));
}

// Per the extension, the decoded data wins over the accessors' bufferViews (the fallback); a
// primitive without the extension that shares those accessors still reads the fallback.
TEST_F(DracoFile, DecodedDataWinsOverTheFallback) {
    std::vector<float> fallback;
    for (float v : grid.position) {
        fallback.push_back(2.0f * v);
    }
    json doc = document(fallback);
    doc["extensionsRequired"] = json::array();
    json plain = doc["meshes"][0]["primitives"][0];
    plain.erase("extensions");
    plain.erase("indices");
    plain["attributes"].erase("NORMAL");
    doc["meshes"].push_back({{"primitives", {plain}}});
    doc["nodes"].push_back({{"mesh", 1}});
    doc["scenes"][0]["nodes"].push_back(1);
    scene::Model model = scene::load_gltf(write_glb(doc, bin(fallback)), {});
    ASSERT_EQ(model.primitives.size(), 2u);
    expect_grid(model);
    expect_positions(model, 1, 2.0f); // 9 listed vertices: 3 triangles with flat normals
}

TEST_F(DracoFile, SchemaErrorsNameThePath) {
    json doc = document();
    doc["meshes"][0]["primitives"][0]["extensions"][DRACO_EXTENSION].erase("bufferView");
    EXPECT_EQ(error_of(write_glb(doc, bin())),
              "grid.glb: meshes[0].primitives[0].extensions."
              "KHR_draco_mesh_compression: required property 'bufferView' is missing");
    doc = document();
    doc["meshes"][0]["primitives"][0]["extensions"][DRACO_EXTENSION]["attributes"]["NORMAL"] = -1;
    EXPECT_EQ(error_of(write_glb(doc, bin())), "grid.glb: meshes[0].primitives[0].extensions."
                                               "KHR_draco_mesh_compression.attributes.NORMAL: expected a "
                                               "non-negative integer, got -1");
}

} // namespace
