// Every case of the corpus's MANIFEST.tsv (VKPHONG_CORPUS_DIR) behaves as its `expect` column
// says; new rows are picked up with no code change. Built only when there is a corpus.
#include <chrono>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "scene/import/gltf/loader.h"

namespace {

struct CorpusCase {
    std::string path; // relative to the corpus folder
    std::string expect;
    std::string intent;
    std::string why_not_manifest; // set where this version expects other than the manifest says
};

const std::string CORPUS_DIR = VKPHONG_CORPUS_DIR;

// The manifest is shared and not ours to edit: where the loader has moved on, the new expectation
// and its reason are here.
const std::map<std::string, std::pair<std::string, std::string>> EXPECT_INSTEAD{
    {"valid/aleph_Box_glb/Box.glb",
     {"load", "the manifest rejects it only for want of a Draco decoder, and vkphong decodes "
              "KHR_draco_mesh_compression"}},
    {"valid/aleph_BoxTextured_glb/BoxTextured.glb",
     {"load", "the manifest rejects it only for want of a Draco decoder, and vkphong decodes "
              "KHR_draco_mesh_compression"}},
};

std::vector<CorpusCase> read_manifest() {
    std::vector<CorpusCase> cases;
    std::ifstream in(CORPUS_DIR + "/MANIFEST.tsv");
    std::string line;
    std::getline(in, line); // header
    while (std::getline(in, line)) {
        std::vector<std::string> fields;
        std::stringstream row(line);
        std::string field;
        while (std::getline(row, field, '\t')) {
            fields.push_back(field);
        }
        if (fields.size() >= 3) {
            cases.push_back({fields[0], fields[1], fields[2], ""});
            if (auto it = EXPECT_INSTEAD.find(fields[0]); it != EXPECT_INSTEAD.end()) {
                cases.back().expect = it->second.first;
                cases.back().why_not_manifest = it->second.second;
            }
        }
    }
    return cases;
}

void PrintTo(const CorpusCase& c, std::ostream* os) {
    *os << c.path << " (" << c.expect
        << (c.why_not_manifest.empty() ? "" : ", not the manifest's: " + c.why_not_manifest) << ")";
}

std::string test_name(const testing::TestParamInfo<CorpusCase>& info) {
    std::string name = info.param.path.substr(0, info.param.path.rfind('/'));
    for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) {
            c = '_';
        }
    }
    return name;
}

// Skipping POINTS/LINES is reported as a warning but is not a fallback: `load` cases may have it.
// Nor are the skin weights' tolerant behaviours (scene/import/gltf/skin.h): influences past the eighth
// dropped and the rest renormalised (quad_skin.glb has 12 influences, all at rest in its bind pose).
bool is_fallback_warning(const std::string& warning) {
    return warning.find("POINTS/LINES primitive(s)") == std::string::npos &&
           warning.find("influences (WEIGHTS_2 and above) are ignored") == std::string::npos &&
           warning.find("weights do not sum to one; renormalised") == std::string::npos;
}

class Corpus : public testing::TestWithParam<CorpusCase> {};

TEST_P(Corpus, BehavesAsManifestSays) {
    const CorpusCase& c = GetParam();
    std::filesystem::path file = CORPUS_DIR + "/" + c.path;
    if (!c.why_not_manifest.empty()) {
        std::cout << "  expecting " << c.expect << ": " << c.why_not_manifest << "\n";
    }
    if (c.expect == "reject") {
        try {
            scene::load_gltf(file, scene::LoadOptions{});
            FAIL() << c.path << " loaded but must be rejected";
        } catch (const base::InputError& e) {
            std::string what = e.what();
            std::cout << "  " << what << "\n";
            EXPECT_EQ(what.rfind(file.filename().string() + ": ", 0), 0u) << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << "one line";
        }
    } else {
        scene::Model model = scene::load_gltf(file, scene::LoadOptions{});
        size_t fallbacks = 0;
        for (const std::string& w : model.warnings) {
            fallbacks += is_fallback_warning(w) ? 1 : 0;
        }
        if (c.expect == "load") {
            EXPECT_EQ(fallbacks, 0u) << (model.warnings.empty() ? "" : model.warnings.front());
        } else {
            ASSERT_EQ(c.expect, "load-warn");
            EXPECT_GE(fallbacks, 1u);
        }
        for (const scene::Image& image : model.images) {
            // Images no material slot uses are sized from their header but not decoded.
            bool used = image.used_as_srgb || image.used_as_linear;
            EXPECT_EQ(image.rgba.size(), used ? size_t(image.width) * image.height * 4 : 0) << image.name;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Manifest, Corpus, testing::ValuesIn(read_manifest()), test_name);

scene::Model load_case(const std::string& path) {
    return scene::load_gltf(CORPUS_DIR + "/" + path, scene::LoadOptions{});
}

TEST(CorpusCounts, BoxTextured) {
    for (const char* path : {"valid/assimp_BoxTextured-glTF/BoxTextured.gltf",
                             "valid/assimp_BoxTextured-glTF-Binary/BoxTextured.glb",
                             "valid/assimp_BoxTextured-glTF-Embedded/BoxTextured.gltf",
                             "valid/aleph_BoxTextured_glb/BoxTextured.glb"}) { // the last one Draco
        scene::Model m = load_case(path);
        EXPECT_EQ(m.mesh_count, 1u) << path;
        ASSERT_EQ(m.primitives.size(), 1u) << path;
        EXPECT_EQ(m.primitives[0].vertex_count, 24u) << path;
        EXPECT_EQ(m.primitives[0].index_count / 3, 12u) << path;
        EXPECT_EQ(m.textures.size(), 1u) << path;
        ASSERT_EQ(m.images.size(), 1u) << path;
        EXPECT_TRUE(m.images[0].used_as_srgb);
        EXPECT_FALSE(m.images[0].used_as_linear);
        EXPECT_TRUE(m.materials[0].diffuse.valid());
        EXPECT_EQ(m.draws.size(), 1u);
    }
}

TEST(CorpusCounts, DamagedHelmetImagesDecodedOnce) {
    scene::LoadTimings timings;
    scene::Model m = scene::load_gltf(CORPUS_DIR + "/valid/gdlynx_DamagedHelmet_gltf/DamagedHelmet.gltf",
                                      scene::LoadOptions{}, &timings);
    std::cout << "  DamagedHelmet timings (ms): parse " << timings.parse_ms << ", validate "
              << timings.validate_ms << ", tangents " << timings.tangents_ms << ", decode "
              << timings.decode_ms << "\n";
    ASSERT_EQ(m.images.size(), 5u);
    for (const scene::Image& image : m.images) {
        EXPECT_EQ(image.width, 2048u) << image.name;
        EXPECT_EQ(image.height, 2048u) << image.name;
        EXPECT_NE(image.source, "fallback");
    }
    ASSERT_EQ(m.primitives.size(), 1u);
    EXPECT_TRUE(m.primitives[0].tangents_generated);
    ASSERT_EQ(m.materials.size(), 1u);
    const scene::Material& mat = m.materials[0];
    EXPECT_EQ(mat.workflow, scene::SpecularWorkflow::MetallicRoughness);
    EXPECT_TRUE(mat.diffuse.valid() && mat.specular.valid() && mat.normal.valid() && mat.emissive.valid());
    auto image_of = [&](const scene::TextureRef& r) { return m.textures[size_t(r.texture)].image; };
    EXPECT_TRUE(m.images[image_of(mat.diffuse)].used_as_srgb);
    EXPECT_TRUE(m.images[image_of(mat.normal)].used_as_linear);
    EXPECT_TRUE(m.images[image_of(mat.specular)].used_as_linear);
    EXPECT_TRUE(m.images[image_of(mat.emissive)].used_as_srgb);
    EXPECT_GT(timings.parse_ms + timings.decode_ms, 0.0);
}

TEST(CorpusCounts, DamagedHelmetOcclusionOnlyForPbr) {
    const std::string path = CORPUS_DIR + "/valid/gdlynx_DamagedHelmet_gltf/DamagedHelmet.gltf";
    scene::LoadOptions phong_only;
    phong_only.pbr_maps = false;
    for (const scene::LoadOptions& options : {scene::LoadOptions{}, phong_only}) {
        const scene::Model m = scene::load_gltf(path, options);
        ASSERT_EQ(m.materials.size(), 1u);
        const scene::Material& mat = m.materials[0];
        EXPECT_EQ(mat.occlusion.valid(), options.pbr_maps);
        EXPECT_FLOAT_EQ(mat.occlusion_strength, 1.0f);
        size_t decoded = 0;
        for (const scene::Image& image : m.images) {
            decoded += image.rgba.empty() ? 0 : 1;
        }
        // Phong and Blinn leave the occlusion map undecoded.
        EXPECT_EQ(decoded, options.pbr_maps ? 5u : 4u);
    }
}

TEST(CorpusCounts, HelmetGlbMatchesGltf) {
    scene::Model a = load_case("valid/gdlynx_DamagedHelmet_gltf/DamagedHelmet.gltf");
    scene::Model b = load_case("valid/gdlynx_DamagedHelmet_glb/GLBDamagedHelmet.glb");
    // Same mesh; the GLB snapshot carries no textures, so it needs no generated tangents.
    EXPECT_EQ(a.indices.size(), b.indices.size());
    EXPECT_TRUE(b.images.empty());
    EXPECT_FALSE(b.primitives[0].tangents_generated);
}

TEST(CorpusCounts, RejectMessagesNameTheProblem) {
    auto message = [](const std::string& path) {
        try {
            load_case(path);
        } catch (const base::InputError& e) {
            return std::string(e.what());
        }
        return std::string("(loaded)");
    };
    EXPECT_EQ(message("invalid/assimp_IndexOutOfRange/IndexOutOfRange.gltf"),
              "IndexOutOfRange.gltf: meshes[0].primitives[0].indices: index 255 >= vertex count 24");
    EXPECT_EQ(message("invalid/gen_extension_required_unsupported/extension_required_unsupported.gltf"),
              "extension_required_unsupported.gltf: extensionsRequired: unsupported extension "
              "EXT_corpus_unsupported_required");
    EXPECT_EQ(
        message("invalid/gen_extension_required_draco_no_decoder/extension_required_draco_no_decoder.gltf"),
        "extension_required_draco_no_decoder.gltf: meshes[0].primitives[0].extensions."
        "KHR_draco_mesh_compression: not Draco data: Not a Draco file.");
    EXPECT_NE(message("invalid/gen_uri_path_traversal/uri_path_traversal.gltf").find("buffers[0].uri"),
              std::string::npos);
}

TEST(CorpusCounts, LightsCamerasAndModes) {
    scene::Model lights = load_case("valid/tinygltf_Extensions-overwrite-issue261/issue-261.gltf");
    EXPECT_FALSE(lights.lights.empty());
    scene::Model cameras = load_case("valid/assimp_cameras/Cameras.gltf");
    EXPECT_FALSE(cameras.cameras.empty());
    scene::Model points = load_case("valid/gen_mode_points/mode_points.gltf");
    EXPECT_TRUE(points.primitives.empty());
    EXPECT_EQ(points.warnings.size(), 1u);
    scene::Model strip = load_case("valid/gen_mode_triangle_strip/mode_triangle_strip.gltf");
    ASSERT_EQ(strip.primitives.size(), 1u);
    EXPECT_EQ(strip.primitives[0].index_count, 6u);
}

} // namespace
