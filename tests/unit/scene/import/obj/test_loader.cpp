// OBJ + MTL input: the mapping to scene::Model (UV flip, computed normals and smoothing
// groups, MTL colours, -bm, d/Tr, maps and their fallbacks) and every refusal with its message.
#include <fstream>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "scene/import/model_loader.h"
#include "scene/import/obj/loader.h"

namespace {

const std::filesystem::path GENERATED = std::filesystem::path(VKPHONG_SOURCE_DIR) / "tests/data/obj_models";

class ObjLoader : public testing::Test {
protected:
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() /
        ("vkphong_obj_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    void SetUp() override {
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir / "model");
    }
    void TearDown() override { std::filesystem::remove_all(dir); }

    std::filesystem::path write(const std::string& name, const std::string& text) {
        std::filesystem::path file = dir / "model" / name;
        std::filesystem::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary) << text;
        return file;
    }
    scene::Model load(const std::string& obj, const std::string& mtl = "", scene::LoadOptions options = {}) {
        if (!mtl.empty()) {
            write("m.mtl", mtl);
        }
        return scene::load_obj(write("m.obj", obj), options);
    }
    std::string error_of(const std::string& obj, const std::string& mtl = "", scene::LoadOptions options = {}) {
        try {
            load(obj, mtl, options);
        } catch (const base::InputError& e) {
            return e.what();
        }
        return "(loaded)";
    }
    // Copies the generated textures beside the test's model.
    void copy_textures() {
        std::filesystem::copy(GENERATED / "textures", dir / "model" / "textures");
    }
};

const std::string TRIANGLE = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

bool has_warning(const scene::Model& m, const std::string& part) {
    for (const std::string& w : m.warnings) {
        if (w.find(part) != std::string::npos) {
            return true;
        }
    }
    return false;
}

TEST_F(ObjLoader, FlipsVSoThatImageTopIsVZero) {
    scene::Model m = load(TRIANGLE + "vt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n");
    ASSERT_EQ(m.vertices.size(), 3u);
    // OBJ v = 0 is the bottom row of the image: the model's (glTF's) v = 1.
    EXPECT_EQ(m.vertices[0].uv0, glm::vec2(0.0f, 1.0f));
    EXPECT_EQ(m.vertices[1].uv0, glm::vec2(1.0f, 1.0f));
    EXPECT_EQ(m.vertices[2].uv0, glm::vec2(0.0f, 0.0f));
}

TEST_F(ObjLoader, PolygonsAreTriangulatedAndNegativeIndicesAreRelative) {
    scene::Model m = load("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.5 1.5 0\nv 0 1 0\nf -5 -4 -3 -2 -1\n");
    ASSERT_EQ(m.primitives.size(), 1u);
    EXPECT_EQ(m.primitives[0].index_count, 9u); // a pentagon: three triangles
    EXPECT_EQ(m.draws.size(), 1u);
    EXPECT_EQ(m.bounds.max, glm::vec3(1.0f, 1.5f, 0.0f));
}

TEST_F(ObjLoader, ComputedNormalsAreSmoothWithoutSmoothingStatements) {
    // Two faces folded along the shared edge 1-2: smooth normals average them at the edge.
    scene::Model m = load("v 0 0 0\nv 0 1 0\nv -1 0 1\nv 1 0 1\nf 1 2 3\nf 2 1 4\n");
    ASSERT_EQ(m.vertices.size(), 4u); // the edge's vertices are shared
    glm::vec3 up_edge = m.vertices[0].normal;
    EXPECT_NEAR(up_edge.x, 0.0f, 1e-6f);
    EXPECT_NEAR(up_edge.z, 1.0f, 1e-6f);
}

TEST_F(ObjLoader, SmoothingOffGivesFlatNormalsPerFace) {
    scene::Model m = load("s off\nv 0 0 0\nv 0 1 0\nv -1 0 1\nv 1 0 1\nf 1 2 3\nf 2 1 4\n");
    ASSERT_EQ(m.vertices.size(), 6u); // every face keeps its own corners
    float s = std::sqrt(0.5f);
    EXPECT_NEAR(m.vertices[0].normal.x, s, 1e-6f);
    EXPECT_NEAR(m.vertices[0].normal.z, s, 1e-6f);
    EXPECT_NEAR(m.vertices[3].normal.x, -s, 1e-6f);
}

TEST_F(ObjLoader, SmoothingGroupsSplitAtTheirBorder) {
    scene::Model m = load("v 0 0 0\nv 0 1 0\nv -1 0 1\nv 1 0 1\ns 1\nf 1 2 3\ns 2\nf 2 1 4\n");
    ASSERT_EQ(m.vertices.size(), 6u);
    EXPECT_GT(m.vertices[0].normal.x, 0.7f);  // face 1 alone
    EXPECT_LT(m.vertices[4].normal.x, -0.7f); // the same position in face 2's group
}

TEST_F(ObjLoader, SmoothNormalsAreAreaWeighted) {
    // At vertex 1, a face of area 8 facing +Z and one of area 0.5 facing -X: weighted by area.
    scene::Model m = load("v 0 0 0\nv 4 0 0\nv 0 4 0\nv 0 0 -1\nv 0 1 0\nf 1 2 3\nf 1 5 4\n");
    glm::vec3 n = m.vertices[0].normal;
    EXPECT_NEAR(n.z / n.x, -16.0f, 1e-4f);
}

TEST_F(ObjLoader, GivenNormalsAreUsedAndNormalised) {
    scene::Model m = load(TRIANGLE + "vn 0 0 2\nf 1//1 2//1 3//1\n");
    EXPECT_EQ(m.vertices[0].normal, glm::vec3(0.0f, 0.0f, 1.0f));
}

TEST_F(ObjLoader, MaterialColoursShininessAndAlpha) {
    scene::Model m = load("mtllib m.mtl\n" + TRIANGLE + "usemtl a\nf 1 2 3\nusemtl b\nf 3 2 1\n",
                          "newmtl a\nKd 0.5 0.25 1\nKs 0.1 0.2 0.3\nNs 200\nd 0.75\n"
                          "newmtl b\nTr 0.25\nNs 0\n");
    ASSERT_EQ(m.materials.size(), 2u);
    const scene::Material& a = m.materials[0];
    EXPECT_EQ(a.workflow, scene::SpecularWorkflow::Phong);
    EXPECT_EQ(a.diffuse_factor, glm::vec4(0.5f, 0.25f, 1.0f, 0.75f));
    EXPECT_EQ(a.specular_factor, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(a.shininess, 200.0f);
    EXPECT_EQ(a.alpha_mode, scene::AlphaMode::Blend);
    const scene::Material& b = m.materials[1];
    EXPECT_EQ(b.diffuse_factor, glm::vec4(1.0f, 1.0f, 1.0f, 0.75f)); // Tr = 1 - d; no Kd: white
    EXPECT_EQ(b.specular_factor, glm::vec3(0.0f));                   // no Ks, no map: no highlight
    EXPECT_EQ(b.shininess, 1.0f);                                    // Ns 0 would light everything
    EXPECT_EQ(m.primitives.size(), 2u);
}

TEST_F(ObjLoader, PbrInputsAreADielectricWithKsAndTheRoughnessOfNs) {
    scene::Model m = load("mtllib m.mtl\n" + TRIANGLE + "usemtl a\nf 1 2 3\n", "newmtl a\nKs 0.1 0.2 0.3\nNs 30\n");
    ASSERT_EQ(m.materials.size(), 1u);
    const scene::Material& a = m.materials[0];
    EXPECT_EQ(a.metallic_factor, 0.0f);
    EXPECT_EQ(a.specular_color, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(a.specular_weight, 1.0f);
    // shininess(r) = 2 / r^4 - 2 gives Ns back: r^4 = 2 / 32.
    EXPECT_FLOAT_EQ(a.roughness_factor, 0.5f);
}

TEST_F(ObjLoader, MapsBumpScaleAndSharedImages) {
    copy_textures();
    scene::Model m = load("mtllib m.mtl\n" + TRIANGLE + "vt 0 0\nvt 1 0\nvt 0 1\nusemtl a\nf 1/1 2/2 3/3\n",
                          "newmtl a\nmap_Kd textures/diffuse.png\nmap_Ks textures\\diffuse.png\n"
                          "bump -bm 0.3 textures/normal.png\n");
    const scene::Material& a = m.materials[0];
    ASSERT_TRUE(a.diffuse.valid() && a.specular.valid() && a.normal.valid());
    EXPECT_EQ(a.diffuse.texture, a.specular.texture); // one file, read once
    EXPECT_FLOAT_EQ(a.normal_scale, 0.3f);
    EXPECT_EQ(a.specular_factor, glm::vec3(1.0f)); // the map alone
    ASSERT_EQ(m.images.size(), 2u);
    EXPECT_EQ(m.images[0].width, 64u);
    EXPECT_TRUE(m.images[0].used_as_srgb);
    EXPECT_TRUE(m.images[1].used_as_linear);
    EXPECT_TRUE(m.primitives[0].tangents_generated);
    // Generated like glTF's: T along +U, B = cross(N, T) * w toward image-up (decreasing model v,
    // which is OBJ's increasing v, +Y here).
    EXPECT_EQ(glm::vec3(m.vertices[0].tangent), glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(m.vertices[0].tangent.w, 1.0f);
    EXPECT_TRUE(m.warnings.empty());
}

TEST_F(ObjLoader, NormKeywordAndItsScale) {
    copy_textures();
    scene::Model m = load("mtllib m.mtl\n" + TRIANGLE + "usemtl a\nf 1 2 3\n",
                          "newmtl a\nnorm -bm 2 textures/normal.png\n");
    EXPECT_TRUE(m.materials[0].normal.valid());
    EXPECT_FLOAT_EQ(m.materials[0].normal_scale, 2.0f);
}

TEST_F(ObjLoader, MissingMapsAndMtlAreWarningsWithFallbacks) {
    scene::Model m = load("mtllib m.mtl\n" + TRIANGLE + "usemtl a\nf 1 2 3\n",
                          "newmtl a\nmap_Kd nowhere.png\nmap_Bump ../outside.png\n");
    ASSERT_EQ(m.images.size(), 2u);
    EXPECT_EQ(m.images[0].source, "fallback");
    EXPECT_EQ(m.images[1].rgba, (base::PixelBytes{128, 128, 255, 255})); // flat normal
    EXPECT_TRUE(has_warning(m, "m.mtl: material 'a': map_Kd: cannot read 'nowhere.png'; using a neutral 1x1 image"));
    EXPECT_TRUE(has_warning(m, "m.mtl: material 'a': map_Bump: '../outside.png' is outside the model's folder"));

    scene::Model no_mtl = scene::load_obj(write("n.obj", "mtllib missing.mtl\n" + TRIANGLE + "f 1 2 3\n"), {});
    EXPECT_TRUE(has_warning(no_mtl, "n.obj: cannot read mtllib 'missing.mtl'"));
    ASSERT_EQ(no_mtl.materials.size(), 1u);
    EXPECT_EQ(no_mtl.materials[0].name, "default");
}

TEST_F(ObjLoader, MapsResolveAgainstTheMtlFolder) {
    std::filesystem::create_directories(dir / "model" / "mats");
    std::filesystem::copy(GENERATED / "textures", dir / "model" / "mats" / "textures");
    write("mats/m.mtl", "newmtl a\nmap_Kd textures/diffuse.png\n");
    scene::Model m = scene::load_obj(write("m.obj", "mtllib mats/m.mtl\n" + TRIANGLE + "usemtl a\nf 1 2 3\n"), {});
    ASSERT_EQ(m.images.size(), 1u);
    EXPECT_EQ(m.images[0].width, 64u);
}

TEST_F(ObjLoader, ExternalMtlNeedsTheOption) {
    std::ofstream(dir / "outside.mtl") << "newmtl a\nKd 1 0 0\n";
    std::string obj = "mtllib ../outside.mtl\n" + TRIANGLE + "usemtl a\nf 1 2 3\n";
    EXPECT_TRUE(has_warning(load(obj), "is outside the model's folder"));
    scene::LoadOptions allow;
    allow.allow_external_uris = true;
    EXPECT_EQ(load(obj, "", allow).materials[0].diffuse_factor, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
}

TEST_F(ObjLoader, LoadModelPicksTheLoaderByExtension) {
    std::filesystem::path file = write("UPPER.OBJ", TRIANGLE + "f 1 2 3\n");
    EXPECT_EQ(scene::load_model(file, {}).vertices.size(), 3u);
}

TEST_F(ObjLoader, GeneratedPanelMatchesItsDescription) {
    scene::Model m = scene::load_model(GENERATED / "panel.obj", {});
    EXPECT_TRUE(m.warnings.empty());
    ASSERT_EQ(m.materials.size(), 2u);
    EXPECT_EQ(m.materials[1].alpha_mode, scene::AlphaMode::Blend);
    EXPECT_FLOAT_EQ(m.materials[1].diffuse_factor.a, 0.6f);
    EXPECT_FLOAT_EQ(m.materials[0].normal_scale, 0.8f);
    ASSERT_EQ(m.primitives.size(), 2u);
    EXPECT_EQ(m.primitives[0].index_count, 12u);
    EXPECT_EQ(m.primitives[1].index_count, 9u);
    // The mirrored right quad gets the opposite handedness.
    bool left_handed = false;
    for (uint32_t i = 0; i < m.primitives[0].vertex_count; ++i) {
        left_handed |= m.vertices[i].tangent.w < 0.0f;
    }
    EXPECT_TRUE(left_handed);
}

struct BadCase {
    const char* name;
    std::string obj;
    std::string mtl;
    std::string message;
};

class ObjBadInput : public ObjLoader, public testing::WithParamInterface<BadCase> {};

TEST_P(ObjBadInput, IsRefusedWithFileAndLine) {
    EXPECT_EQ(error_of(GetParam().obj, GetParam().mtl), GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ObjBadInput,
    testing::Values(
        BadCase{"IndexPastTheEnd", TRIANGLE + "f 1 2 4\n", "",
                "m.obj: line 4: '4': vertex 4 does not exist (the file has 3)"},
        BadCase{"IndexZero", TRIANGLE + "f 0 1 2\n", "", "m.obj: line 4: '0': OBJ indices start at 1 (0 is not an index)"},
        BadCase{"RelativeBeforeTheFirst", TRIANGLE + "f -1 -2 -4\n", "",
                "m.obj: line 4: '-4': vertex -4 reaches before the first (3 defined above this line)"},
        BadCase{"TexcoordPastTheEnd", TRIANGLE + "vt 0 0\nf 1/1 2/2 3/1\n", "",
                "m.obj: line 5: '2/2': texture coordinate 2 does not exist (the file has 1)"},
        BadCase{"NormalPastTheEnd", TRIANGLE + "f 1//1 2//1 3//1\n", "",
                "m.obj: line 4: '1//1': normal 1 does not exist (the file has 0)"},
        BadCase{"IndexOverflowsInt", TRIANGLE + "f 1 2 99999999999999999999\n", "",
                "m.obj: line 4: '99999999999999999999' is not a vertex reference (v, v/vt, v//vn or v/vt/vn)"},
        BadCase{"GarbageCorner", TRIANGLE + "f 1 2 3x\n", "",
                "m.obj: line 4: '3x' is not a vertex reference (v, v/vt, v//vn or v/vt/vn)"},
        BadCase{"FourPartCorner", TRIANGLE + "f 1 2 3/1/1/1\n", "",
                "m.obj: line 4: '3/1/1/1' is not a vertex reference (v, v/vt, v//vn or v/vt/vn)"},
        BadCase{"TwoCornerFace", TRIANGLE + "f 1 2\n", "", "m.obj: line 4: a face needs 3 to 1024 corners, this one has 2"},
        BadCase{"NaNPosition", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "",
                "m.obj: line 2: v: 'nan' is not a finite number"},
        BadCase{"HugeNormal", TRIANGLE + "vn 0 0 1e39\n", "", "m.obj: line 4: vn: '1e39' is not a finite number"},
        BadCase{"ShortVertex", "v 0 0\n", "", "m.obj: line 1: v needs 3 numbers, has 2"},
        BadCase{"CarriageReturnLines", "v 0 0 0\rv 1 0 0\r\nv 0 1 0\rf 1 2 5\r", "",
                "m.obj: line 4: '5': vertex 5 does not exist (the file has 3)"},
        BadCase{"BadSmoothingGroup", TRIANGLE + "s on\n", "", "m.obj: line 4: s needs 'off' or a smoothing group number"},
        BadCase{"MtlNaN", "mtllib m.mtl\n" + TRIANGLE + "f 1 2 3\n", "newmtl a\nKd 1 1 1\nNs nan\n",
                "m.mtl: line 3: Ns: 'nan' is not a finite number"},
        BadCase{"MtlGreyKd", "mtllib m.mtl\n" + TRIANGLE + "f 1 2 3\n", "newmtl a\nKd 0.5\n",
                "m.mtl: line 2: Kd needs 3 numbers, has 1"},
        BadCase{"MtlInfiniteBumpScale", "mtllib m.mtl\n" + TRIANGLE + "f 1 2 3\n",
                "newmtl a\nmap_Bump -bm 1e999 n.png\n", "m.mtl: material 'a': -bm is not a finite number"}),
    [](const testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

TEST_F(ObjLoader, GiganticModelIsRefusedAtTheLineThatCrossesTheLimit) {
    scene::LoadOptions small;
    small.limits.max_total_bytes = 4096;
    std::string obj = TRIANGLE;
    for (int i = 0; i < 100; ++i) {
        obj += "f 1 2 3\n";
    }
    EXPECT_EQ(error_of(obj, "", small), "m.obj: line 14: the model needs more than the limit of 4096 bytes by here");
}

TEST_F(ObjLoader, TagSizesCountTowardTheLimit) {
    // Each line makes tinyobjloader allocate 3 x 8192 values however short it is, and the shape
    // copies them: the first line already needs about 2 MB.
    scene::LoadOptions small;
    small.limits.max_total_bytes = 1u << 20;
    std::string obj = TRIANGLE;
    for (int i = 0; i < 10; ++i) {
        obj += "t crease 8192/8192/8192\n";
    }
    EXPECT_EQ(error_of(obj, "", small), "m.obj: line 4: the model needs more than the limit of 1048576 bytes by here");
    EXPECT_EQ(error_of(TRIANGLE + "t crease 2/x\n"), "m.obj: line 4: t needs its sizes as INTS/REALS/STRINGS, got '2/x'");
}

TEST_F(ObjLoader, TooManyMaterialsAreRefused) {
    scene::LoadOptions small;
    small.limits.max_total_bytes = 4096 * 3;
    EXPECT_EQ(error_of("mtllib m.mtl\n" + TRIANGLE, "newmtl a\nnewmtl b\nnewmtl c\nnewmtl d\n", small),
              "m.mtl: line 4: the materials need more than the limit of 12288 bytes by here");
}

TEST_F(ObjLoader, HugePolygonIsRefused) {
    std::string obj = TRIANGLE + "f";
    for (int i = 0; i < 1025; ++i) {
        obj += " 1";
    }
    EXPECT_EQ(error_of(obj + "\n"), "m.obj: line 4: a face needs 3 to 1024 corners, this one has 1025");
}

} // namespace
