// EXT_texture_webp and KHR_texture_basisu: which image a texture shows, WebP decoding (files made
// here with libwebp's encoder), and what happens when the image cannot be decoded.
#include <webp/encode.h>

#include "image/image_file.h"
#include "model_dir.h"

namespace {

using nlohmann::json;

// A side x side image whose every pixel differs, so that a lossless file is long enough to
// truncate behind its header.
std::vector<uint8_t> pattern(uint32_t side, uint8_t blue) {
    std::vector<uint8_t> rgba;
    for (uint32_t i = 0; i < side * side; ++i) {
        rgba.insert(rgba.end(), {uint8_t(i), uint8_t(255 - i), blue, 255});
    }
    return rgba;
}

std::vector<uint8_t> encode_webp(const std::vector<uint8_t>& rgba) {
    uint8_t* out = nullptr;
    size_t size = WebPEncodeLosslessRGBA(rgba.data(), 16, 16, 16 * 4, &out);
    std::vector<uint8_t> bytes(out, out + size);
    WebPFree(out);
    return bytes;
}

const std::vector<uint8_t> KTX2_MAGIC = {0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB, '\r', '\n', 0x1A, '\n'};

class TextureExtensions : public ModelDir {
protected:
    const std::vector<uint8_t> png_pixels = pattern(8, 0);
    const std::vector<uint8_t> webp_pixels = pattern(16, 200);

    void SetUp() override {
        ModelDir::SetUp();
        image::write_png(dir / "plain.png", {8, 8, png_pixels});
        write_bytes("pic.webp", encode_webp(webp_pixels));
        write_bytes("pic.ktx2", KTX2_MAGIC);
    }

    // One material whose base colour is texture 0, over images plain.png (0) and `second` (1).
    static json doc(const json& texture, const std::string& second, const char* extension) {
        return {{"asset", {{"version", "2.0"}}},
                {"extensionsUsed", {extension}},
                {"images", {{{"uri", "plain.png"}}, {{"uri", second}}}},
                {"textures", {texture}},
                {"materials", {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}}}};
    }
    static json webp_doc(const json& texture, const std::string& webp = "pic.webp") {
        return doc(texture, webp, "EXT_texture_webp");
    }
    static json basisu_doc(const json& texture) { return doc(texture, "pic.ktx2", "KHR_texture_basisu"); }

    static const scene::Image& shown(const scene::Model& m) { return m.images[m.textures.at(0).image]; }
    static std::vector<uint8_t> shown_pixels(const scene::Model& m) {
        const base::PixelBytes& rgba = shown(m).rgba;
        return {rgba.begin(), rgba.end()};
    }
    static std::vector<uint8_t> white() { return {255, 255, 255, 255}; }
};

TEST_F(TextureExtensions, WebpIsPreferredToTheFallbackSource) {
    json texture = {{"source", 0}, {"extensions", {{"EXT_texture_webp", {{"source", 1}}}}}};
    scene::Model m = scene::load_gltf(write_json("m.gltf", webp_doc(texture)), {});
    EXPECT_EQ(m.textures.at(0).image, 1u);
    EXPECT_EQ(shown(m).width, 16u);
    EXPECT_EQ(shown_pixels(m), webp_pixels);
    EXPECT_TRUE(m.warnings.empty());
}

// gltf-transform's `webp` writes textures with no plain source at all.
TEST_F(TextureExtensions, WebpWithoutFallbackSource) {
    json texture = {{"extensions", {{"EXT_texture_webp", {{"source", 1}}}}}};
    json gltf = webp_doc(texture);
    gltf["images"][1]["mimeType"] = "image/webp";
    gltf["extensionsRequired"] = {"EXT_texture_webp"};
    scene::Model m = scene::load_gltf(write_json("m.gltf", gltf), {});
    EXPECT_EQ(shown_pixels(m), webp_pixels);
}

// The header still reads (16x16), the pixels do not: the neutral image, with a warning.
TEST_F(TextureExtensions, TruncatedWebpWarnsAndFallsBack) {
    std::vector<uint8_t> bytes = encode_webp(webp_pixels);
    bytes.resize(bytes.size() / 2);
    write_bytes("cut.webp", bytes);
    json texture = {{"source", 0}, {"extensions", {{"EXT_texture_webp", {{"source", 1}}}}}};
    scene::Model m = scene::load_gltf(write_json("m.gltf", webp_doc(texture, "cut.webp")), {});
    EXPECT_EQ(m.warnings, std::vector<std::string>{
                              "m.gltf: images[1]: 'cut.webp' failed to decode; using a neutral 1x1 image"});
    EXPECT_EQ(shown_pixels(m), white());
}

TEST_F(TextureExtensions, HeaderlessWebpWarnsAndFallsBack) {
    const std::vector<uint8_t> riff = {'R', 'I', 'F', 'F', 16, 0, 0, 0, 'W', 'E', 'B', 'P',
                                       'V', 'P', '8', ' ', 4,  0, 0, 0, 'j', 'u', 'n', 'k'};
    write_bytes("bad.webp", riff);
    json texture = {{"extensions", {{"EXT_texture_webp", {{"source", 1}}}}}};
    scene::Model m = scene::load_gltf(write_json("m.gltf", webp_doc(texture, "bad.webp")), {});
    EXPECT_EQ(
        m.warnings,
        std::vector<std::string>{
            "m.gltf: images[1]: 'bad.webp' is not an image libwebp can read; using a neutral 1x1 image"});
    EXPECT_EQ(shown_pixels(m), white());
}

TEST_F(TextureExtensions, WebpSizeIsCheckedBeforeDecoding) {
    json texture = {{"extensions", {{"EXT_texture_webp", {{"source", 1}}}}}};
    scene::LoadOptions options;
    options.limits.max_image_pixels = 255;
    EXPECT_EQ(error_of(write_json("m.gltf", webp_doc(texture)), options),
              "m.gltf: images[1]: 16x16 pixels exceed the limit of 255");
}

TEST_F(TextureExtensions, WebpSourceIndexIsChecked) {
    json texture = {{"extensions", {{"EXT_texture_webp", {{"source", 2}}}}}};
    EXPECT_EQ(error_of(write_json("m.gltf", webp_doc(texture))),
              "m.gltf: textures[0].extensions.EXT_texture_webp.source: index 2 out of range (2 images)");
}

// Nothing decodes Basis Universal here: the fallback source is used, even when the extension is required.
TEST_F(TextureExtensions, BasisuUsesTheFallbackSource) {
    json texture = {{"source", 0}, {"extensions", {{"KHR_texture_basisu", {{"source", 1}}}}}};
    json gltf = basisu_doc(texture);
    gltf["extensionsRequired"] = {"KHR_texture_basisu"};
    scene::Model m = scene::load_gltf(write_json("m.gltf", gltf), {});
    EXPECT_EQ(m.textures.at(0).image, 0u);
    EXPECT_EQ(shown_pixels(m), png_pixels);
    EXPECT_TRUE(m.warnings.empty());
}

TEST_F(TextureExtensions, BasisuWithoutFallbackWarnsWhenOnlyUsed) {
    json texture = {{"extensions", {{"KHR_texture_basisu", {{"source", 1}}}}}};
    scene::Model m = scene::load_gltf(write_json("m.gltf", basisu_doc(texture)), {});
    EXPECT_EQ(m.warnings,
              std::vector<std::string>{"m.gltf: images[1]: 'pic.ktx2' is a KTX2 image "
                                       "(KHR_texture_basisu), which cannot be decoded here; using a "
                                       "neutral 1x1 image"});
    EXPECT_EQ(shown_pixels(m), white());
}

TEST_F(TextureExtensions, BasisuWithoutFallbackIsRefusedWhenRequired) {
    json texture = {{"extensions", {{"KHR_texture_basisu", {{"source", 1}}}}}};
    json gltf = basisu_doc(texture);
    gltf["extensionsRequired"] = {"KHR_texture_basisu"};
    EXPECT_EQ(
        error_of(write_json("m.gltf", gltf)),
        "m.gltf: textures[0]: KHR_texture_basisu is required, but its KTX2 images cannot be decoded here "
        "and the texture has no fallback source");
}

} // namespace
