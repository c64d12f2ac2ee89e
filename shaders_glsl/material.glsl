// Set 1 (per material) and the texture coordinates of its slots, shared by phong.frag and
// shadow_depth.frag (whose alpha-masked casters sample the diffuse map as the lit pass does).
layout(std140, set = SET_MATERIAL, binding = BINDING_MATERIAL) uniform MaterialUbo { MaterialBlock material; };
layout(set = SET_MATERIAL, binding = BINDING_DIFFUSE_MAP) uniform sampler2D diffuse_map;
layout(set = SET_MATERIAL, binding = BINDING_SPECULAR_MAP) uniform sampler2D specular_map;
layout(set = SET_MATERIAL, binding = BINDING_NORMAL_MAP) uniform sampler2D normal_map;
layout(set = SET_MATERIAL, binding = BINDING_EMISSIVE_MAP) uniform sampler2D emissive_map;
layout(set = SET_MATERIAL, binding = BINDING_OCCLUSION_MAP) uniform sampler2D occlusion_map;
layout(set = SET_MATERIAL, binding = BINDING_METALLIC_ROUGHNESS_MAP) uniform sampler2D metallic_roughness_map;
layout(set = SET_MATERIAL, binding = BINDING_SPECULAR_STRENGTH_MAP) uniform sampler2D specular_strength_map;

layout(constant_id = SPEC_ALPHA_MASK) const bool ALPHA_MASK = false;
layout(constant_id = SPEC_MATERIAL) const uint MATERIAL = 0;

layout(location = 5) in vec4 in_uv; // xy TEXCOORD_0, zw TEXCOORD_1

// The material's UV set and KHR_texture_transform for one texture slot.
vec2 slot_uv(uint slot) {
    vec2 uv = ((MATERIAL >> (MATERIAL_UV1_SHIFT + slot)) & 1u) == 1u ? in_uv.zw : in_uv.xy;
    if ((MATERIAL & MATERIAL_UV_TRANSFORM) == 0u)
        return uv;
    vec3 h = vec3(uv, 1.0);
    return vec2(dot(material.uv_transform[slot * 2].xyz, h), dot(material.uv_transform[slot * 2 + 1].xyz, h));
}
