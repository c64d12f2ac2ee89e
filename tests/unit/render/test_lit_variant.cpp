// The lit pipeline's key comes from the material and the frame's features, each feature to its
// specialization constant value (no uniform data involved).
#include <gtest/gtest.h>

#include "render/lit_pipelines.h"

namespace {

render::GpuMaterial material_with(uint32_t features, scene::AlphaMode mode) {
    render::GpuMaterial material;
    material.features = features;
    material.alpha_mode = mode;
    return material;
}

TEST(LitVariant, TakesTheMaterialAndTheFrameFeatures) {
    scene::FrameFeatures frame;
    frame.point_lights = 3;
    frame.directional = true;
    frame.spot = false;
    frame.shading = scene::Shading::Blinn;
    frame.debug = scene::DebugView::Tangents;
    render::LitVariant variant(material_with(gpu::MATERIAL_DOUBLE_SIDED, scene::AlphaMode::Mask), frame);
    EXPECT_EQ(variant.alpha_mode, scene::AlphaMode::Mask);
    EXPECT_EQ(variant.material, gpu::MATERIAL_DOUBLE_SIDED);
    EXPECT_EQ(variant.point_lights, 3u);
    EXPECT_EQ(variant.light_kinds, gpu::LIGHT_DIRECTIONAL);
    EXPECT_EQ(variant.shading, gpu::SHADING_BLINN);
    EXPECT_EQ(variant.debug_view, gpu::DEBUG_TANGENTS);
}

TEST(LitVariant, EveryDebugViewHasItsShaderCode) {
    const std::pair<scene::DebugView, uint32_t> views[] = {
        {scene::DebugView::None, gpu::DEBUG_NONE},         {scene::DebugView::Normals, gpu::DEBUG_NORMALS},
        {scene::DebugView::Tangents, gpu::DEBUG_TANGENTS}, {scene::DebugView::Uv, gpu::DEBUG_UV},
        {scene::DebugView::Diffuse, gpu::DEBUG_DIFFUSE},   {scene::DebugView::Specular, gpu::DEBUG_SPECULAR},
        {scene::DebugView::Lighting, gpu::DEBUG_LIGHTING},
        {scene::DebugView::Shadow, gpu::DEBUG_SHADOW},
    };
    static_assert(std::size(views) == scene::DEBUG_VIEW_COUNT);
    for (const auto& [view, code] : views) {
        scene::FrameFeatures frame;
        frame.debug = view;
        EXPECT_EQ(render::LitVariant(material_with(0, scene::AlphaMode::Opaque), frame).debug_view, code);
    }
}

TEST(LitVariant, OnlyPbrVariantsKeepThePbrMaterialBits) {
    const uint32_t pbr_bits = gpu::MATERIAL_OCCLUSION_MAP | gpu::MATERIAL_SPECULAR_COLOR |
                              (1u << (gpu::MATERIAL_UV1_SHIFT + gpu::SLOT_OCCLUSION));
    const uint32_t shared_bits = gpu::MATERIAL_METALLIC_ROUGHNESS | (1u << (gpu::MATERIAL_UV1_SHIFT + gpu::SLOT_NORMAL));
    const render::GpuMaterial material = material_with(pbr_bits | shared_bits, scene::AlphaMode::Opaque);
    scene::FrameFeatures frame;
    for (scene::Shading shading : {scene::Shading::Phong, scene::Shading::Blinn}) {
        frame.shading = shading;
        EXPECT_EQ(render::LitVariant(material, frame).material, shared_bits) << scene::shading_name(shading);
    }
    frame.shading = scene::Shading::Pbr;
    const render::LitVariant pbr(material, frame);
    EXPECT_EQ(pbr.material, pbr_bits | shared_bits);
    EXPECT_EQ(pbr.shading, gpu::SHADING_PBR);
}

TEST(LitVariant, FramesThatDifferInAFeatureGetDifferentPipelines) {
    render::GpuMaterial material = material_with(0, scene::AlphaMode::Opaque);
    scene::FrameFeatures lit;
    lit.spot = true;
    scene::FrameFeatures dark = lit;
    dark.spot = false;
    EXPECT_NE(render::LitVariant(material, lit), render::LitVariant(material, dark));
    EXPECT_EQ(render::LitVariant(material, lit), render::LitVariant(material, lit));
}

} // namespace
