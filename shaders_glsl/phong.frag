#version 450
#extension GL_GOOGLE_include_directive : require
#include "interface.h"
#include "frame.glsl"
#include "material.glsl"
#include "lit_inputs.glsl"
#include "shadow.glsl"

layout(constant_id = SPEC_DEBUG_VIEW) const uint DEBUG_VIEW = DEBUG_NONE;
layout(constant_id = SPEC_SHADING) const uint SHADING = SHADING_PHONG;
layout(constant_id = SPEC_LIGHT_KINDS) const uint LIGHT_KINDS = LIGHT_DIRECTIONAL | LIGHT_SPOT;
layout(constant_id = SPEC_SHADOWS) const uint SHADOWS = 0;
layout(constant_id = SPEC_ENVIRONMENT) const bool ENVIRONMENT = false;
const bool PACKED_NORMAL = (MATERIAL & MATERIAL_NORMAL_IN_SPECULAR_MAP) != 0u;

layout(location = 0) out vec4 out_color;

layout(set = SET_SHADOW, binding = BINDING_SHADOW_MAPS) uniform sampler2DArrayShadow shadow_maps;
layout(set = SET_SHADOW, binding = BINDING_POINT_SHADOW_MAPS) uniform samplerCubeArrayShadow point_shadow_maps;
layout(set = SET_ENVIRONMENT, binding = BINDING_IRRADIANCE_MAP) uniform samplerCubeArray irradiance_map;
layout(set = SET_ENVIRONMENT, binding = BINDING_PREFILTERED_MAP) uniform samplerCubeArray prefiltered_map;
layout(set = SET_ENVIRONMENT, binding = BINDING_BRDF_LUT) uniform sampler2D brdf_lut;

// The share of a light's 2x2 PCF taps (each a bilinear 2x2 comparison) that see the fragment:
// 1 lit, 0 in shadow. The taps lie half a filter radius either side of the fragment, so radius 1
// covers 3x3 texels with 1-2-1 weights per axis: the 9-texel tent in 4 lookups, which is what
// the software sampler of a CPU device pays for. The fragment first moves along its world normal
// by a few texels of the map at its distance (normal offset), so a surface does not shadow itself
// between texel centres.
float shadow_visibility(uint view, vec3 world_normal, float light_distance) {
    ShadowView v = shadow.views[view];
    float texel = v.texel.x + v.texel.y * light_distance;
    vec4 clip = v.view_projection * vec4(in_world_pos + world_normal * (shadow.pcf.y * texel), 1.0);
    vec3 ndc = clip.xyz / clip.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    if (clip.w <= 0.0 || any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))))
        return 1.0; // outside the map: nothing there casts
    vec2 reach = vec2(0.5 * shadow.pcf.x * shadow.pcf.z);
    float lit = 0.0;
    for (int y = -1; y <= 1; y += 2)
        for (int x = -1; x <= 1; x += 2)
            lit += texture(shadow_maps, vec4(uv + vec2(x, y) * reach, float(view), min(ndc.z, 1.0)));
    return lit * 0.25;
}

// The share of point light `light`'s 2x2 PCF taps (each a bilinear 2x2 comparison of distances)
// that see the fragment. The taps lie in the plane across the direction to the light, a filter
// radius of face texels apart (as shadow_visibility's), a texel being 2 d / face size wide at
// distance d (90-degree faces).
// The normal offset moves the fragment as for the other maps; the slope bias, which the other
// maps get from the depth pass's hardware bias, is subtracted here: the distance the receiver's
// own surface covers across the taps, from the angle between its normal and the light.
float point_visibility(uint light, vec3 world_normal) {
    vec4 p = shadow.points[light];
    float texel = 2.0 * length(in_world_pos - p.xyz) * shadow.point_map.x;
    vec3 r = in_world_pos + world_normal * (shadow.pcf.y * texel) - p.xyz;
    float d = length(r);
    vec3 dir = r / d;
    float cos_theta = clamp(-dot(world_normal, dir), 0.1, 1.0);
    float tan_theta = sqrt(1.0 - cos_theta * cos_theta) / cos_theta;
    float reference = (d - texel * (1.0 + shadow.point_map.y * tan_theta)) * p.w;
    vec3 across = normalize(cross(dir, abs(dir.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
    vec3 across2 = cross(dir, across);
    float reach = 0.5 * shadow.pcf.x * texel;
    float lit = 0.0;
    for (int y = -1; y <= 1; y += 2)
        for (int x = -1; x <= 1; x += 2)
            lit += texture(point_shadow_maps, vec4(r + (float(x) * across + float(y) * across2) * reach, float(light)),
                           reference);
    return lit * 0.25;
}

// Phong shininess from a microfacet roughness: the Blinn-Phong exponent whose lobe matches a
// Beckmann distribution of slope alpha = roughness^2 (Walter et al. 2007): 2 / alpha^2 - 2.
float shininess_from_roughness(float roughness) {
    float alpha = roughness * roughness;
    return clamp(2.0 / max(alpha * alpha, 1e-4) - 2.0, 1.0, 1024.0);
}

struct Surface {
    vec3 n; // tangent space, unit
    vec3 v; // towards the viewer, tangent space, unit
    vec3 kd; // PBR: c_diff, the Lambertian albedo
    vec3 ks; // PBR: F0, the Fresnel reflectance at normal incidence
    float shininess;
    // PBR only
    vec3 base_color; // what the ambient term lights
    vec3 f90;        // the Fresnel reflectance at grazing incidence
    float alpha;     // GGX width, roughness^2
    float occlusion;
};

const float PI = 3.14159265358979;
// GGX's peak 1 / (pi alpha^2) grows without bound as alpha goes to 0: a floor keeps a mirror finite.
const float MIN_ALPHA = 1e-3;

// The PBR inputs of the material at this fragment (docs/lighting.md, "Physically based shading").
void pbr_inputs(inout Surface s, vec3 base_color, vec4 spec_texel) {
    if ((MATERIAL & (MATERIAL_METALLIC_ROUGHNESS | MATERIAL_SPECULAR_COLOR)) != 0u) {
        vec3 specular_color = material.specular_color.rgb;
        float weight = material.specular_factor.w;
        vec2 roughness_metallic;
        if ((MATERIAL & MATERIAL_METALLIC_ROUGHNESS) != 0u) {
            roughness_metallic = PACKED_NORMAL ? spec_texel.ba : spec_texel.gb;
        } else {
            roughness_metallic = texture(metallic_roughness_map, slot_uv(SLOT_METALLIC_ROUGHNESS)).gb;
            specular_color *= spec_texel.rgb;
            weight *= texture(specular_strength_map, slot_uv(SLOT_SPECULAR_STRENGTH)).a;
        }
        float roughness = clamp(material.roughness_factor * roughness_metallic.x, 0.0, 1.0);
        float metallic = clamp(material.metallic_factor * roughness_metallic.y, 0.0, 1.0);
        // KHR_materials_specular and KHR_materials_ior; without them F0 = 0.04, F90 = 1.
        vec3 dielectric_f0 = min(material.specular_color.w * specular_color, vec3(1.0)) * weight;
        s.kd = base_color * (1.0 - metallic);
        s.ks = mix(dielectric_f0, base_color, metallic);
        s.f90 = vec3(mix(weight, 1.0, metallic));
        s.alpha = roughness * roughness;
    } else { // KHR_materials_pbrSpecularGlossiness
        vec3 specular = material.specular_factor.rgb * spec_texel.rgb;
        bool gloss_in_alpha = (MATERIAL & MATERIAL_GLOSS_IN_SPECULAR_ALPHA) != 0u;
        float roughness = 1.0 - clamp(material.glossiness_factor * (gloss_in_alpha ? spec_texel.a : 1.0), 0.0, 1.0);
        s.kd = base_color * (1.0 - max(specular.r, max(specular.g, specular.b)));
        s.ks = specular;
        s.f90 = vec3(1.0);
        s.alpha = roughness * roughness;
    }
    s.alpha = max(s.alpha, MIN_ALPHA);
    s.base_color = base_color;
    s.occlusion = 1.0;
    if ((MATERIAL & MATERIAL_OCCLUSION_MAP) != 0u)
        s.occlusion = 1.0 + material.occlusion_strength * (texture(occlusion_map, slot_uv(SLOT_OCCLUSION)).r - 1.0);
}

// One light through glTF 2.0's BRDF (Appendix B), before attenuation: the irradiance pi * diffuse * N.L
// (a white Lambertian surface facing the light shows its diffuse colour) times
// (1 - F) c_diff / pi + F D V, plus ambient * base colour * occlusion.
vec3 pbr(Surface s, vec3 l, vec3 ambient, vec3 diffuse, float cone) {
    vec3 h = normalize(l + s.v);
    float n_dot_l = max(dot(s.n, l), 0.0);
    float n_dot_v = abs(dot(s.n, s.v));
    float n_dot_h = dot(s.n, h);
    // Clamped: |V.H| rounds to just above 1 when the light is at the eye (the flashlight), and
    // pow of a negative base is undefined.
    vec3 fresnel = s.ks + (s.f90 - s.ks) * pow(max(1.0 - abs(dot(s.v, h)), 0.0), 5.0);
    float a2 = s.alpha * s.alpha;
    float d_denominator = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    float distribution = n_dot_h > 0.0 ? a2 / (PI * d_denominator * d_denominator) : 0.0;
    // Separable Smith-GGX: G / (4 |N.L| |N.V|) with each G1 = 2 |N.X| / (|N.X| + sqrt(a2 + (1 - a2) N.X^2)).
    float visibility = 1.0 / ((n_dot_l + sqrt(a2 + (1.0 - a2) * n_dot_l * n_dot_l)) *
                              (n_dot_v + sqrt(a2 + (1.0 - a2) * n_dot_v * n_dot_v)));
    vec3 brdf = (1.0 - fresnel) * s.kd / PI + fresnel * (distribution * visibility);
    return ambient * s.base_color * s.occlusion + cone * PI * diffuse * n_dot_l * brdf;
}

// The image-based light through the same BRDF, split-sum approximated (docs/lighting.md,
// "Image-based light"): prefiltered radiance * (F0 A + F90 B), plus the irradiance's mean radiance
// * c_diff * (1 - F0 - (F90 - F0) C), all times the occlusion.
vec3 environment_light(Surface s) {
    vec3 n = normalize(in_tbn * s.n);
    vec3 v = normalize(camera.position.xyz - in_world_pos);
    float n_dot_v = abs(dot(n, v));
    float roughness = sqrt(s.alpha);
    vec3 terms = texture(brdf_lut, vec2(n_dot_v, roughness)).rgb;
    float top = float(textureQueryLevels(prefiltered_map) - 1);
    vec3 r = 2.0 * dot(n, v) * n - v;
    vec3 specular = textureLod(prefiltered_map, vec4(r, 0.0), roughness * top).rgb * (s.ks * terms.x + s.f90 * terms.y);
    vec3 diffuse = texture(irradiance_map, vec4(n, 0.0)).rgb * s.kd * (1.0 - s.ks - (s.f90 - s.ks) * terms.z);
    return (diffuse + specular) * s.occlusion;
}

// One light's ambient + diffuse + specular, before attenuation (docs/lighting.md).
vec3 light_term(Surface s, vec3 l, vec3 ambient, vec3 diffuse, vec3 specular, float cone) {
    if (SHADING == SHADING_PBR)
        return pbr(s, l, ambient, diffuse, cone);
    float n_dot_l = max(dot(s.n, l), 0.0);
    float spec;
    if (SHADING == SHADING_BLINN)
        spec = pow(max(dot(s.n, normalize(l + s.v)), 0.0), s.shininess);
    else
        spec = pow(max(dot(s.v, reflect(-l, s.n)), 0.0), s.shininess);
    return ambient * s.kd + cone * (diffuse * n_dot_l * s.kd + specular * spec * s.ks);
}

float attenuation(vec4 k, float d) { return 1.0 / (k.x + k.y * d + k.z * d * d); }

vec3 srgb_to_linear(vec3 c) {
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

void main() {
    vec4 kd = texture(diffuse_map, slot_uv(SLOT_DIFFUSE)) * material.diffuse_factor * in_color;
    if (ALPHA_MASK && kd.a < material.alpha_cutoff)
        discard;

    Surface s;
    vec4 spec_texel = texture(specular_map, slot_uv(SLOT_SPECULAR));
    const uint debug_view = DEBUG_VIEW;
    if (SHADING == SHADING_PBR) {
        // The lighting view lights a white base colour.
        pbr_inputs(s, debug_view == DEBUG_LIGHTING ? vec3(1.0) : kd.rgb, spec_texel);
    } else if ((MATERIAL & MATERIAL_METALLIC_ROUGHNESS) != 0u) {
        vec2 roughness_metallic = PACKED_NORMAL ? spec_texel.ba : spec_texel.gb;
        float roughness = material.roughness_factor * roughness_metallic.x;
        float metallic = material.metallic_factor * roughness_metallic.y;
        // Dielectrics reflect about 4% at normal incidence, metals their own colour.
        s.ks = mix(vec3(0.04), kd.rgb, metallic);
        s.shininess = shininess_from_roughness(roughness);
    } else {
        s.ks = material.specular_factor.rgb * spec_texel.rgb;
        bool gloss_in_alpha = (MATERIAL & MATERIAL_GLOSS_IN_SPECULAR_ALPHA) != 0u;
        float gloss = material.glossiness_factor * (gloss_in_alpha ? spec_texel.a : 1.0);
        if ((MATERIAL & MATERIAL_EXPLICIT_SHININESS) != 0u)
            s.shininess = material.shininess;
        else
            s.shininess = shininess_from_roughness(1.0 - gloss);
    }
    if (SHADING != SHADING_PBR) {
        if (material.shininess_override > 0.0)
            s.shininess = material.shininess_override; // the scene file's material.shininess
        s.kd = kd.rgb;
    }

    if ((MATERIAL & MATERIAL_NO_NORMAL_MAP) != 0u) {
        s.n = vec3(0.0, 0.0, 1.0);
    } else {
        // n = c * 2 - 1; glTF's green channel points toward image-up, which the tangent
        // frame (B = cross(N, T) * w) already encodes, so no channel is flipped here.
        if (PACKED_NORMAL) {
            s.n.xy = spec_texel.rg * 2.0 - 1.0;
            s.n.z = sqrt(max(1.0 - dot(s.n.xy, s.n.xy), 0.0)); // a unit normal facing out of the surface
        } else {
            s.n = texture(normal_map, slot_uv(SLOT_NORMAL)).rgb * 2.0 - 1.0;
        }
        s.n.xy *= material.normal_scale;
        s.n = normalize(s.n);
    }
    if ((MATERIAL & MATERIAL_DOUBLE_SIDED) != 0u && !gl_FrontFacing)
        s.n = -s.n; // light the far side of a back face
    s.v = normalize(ts.view_pos - ts.frag_pos);

    if (debug_view == DEBUG_LIGHTING && SHADING != SHADING_PBR) {
        s.kd = vec3(1.0);
        s.ks = vec3(1.0);
    }

    // Shadows scale a light's diffuse and specular terms, never its ambient one.
    vec3 world_normal = vec3(0.0);
    if (SHADOWS != 0u) {
        world_normal = normalize(in_tbn[2]);
        if ((MATERIAL & MATERIAL_DOUBLE_SIDED) != 0u && !gl_FrontFacing)
            world_normal = -world_normal;
    }
    float directional_lit = 1.0;
    float spot_lit = 1.0;
    float points_lit = 1.0; // the product over the point lights: the debug view's darkening
    vec3 color = vec3(0.0);
    if ((LIGHT_KINDS & LIGHT_DIRECTIONAL) != 0u) {
        if ((SHADOWS & LIGHT_DIRECTIONAL) != 0u)
            directional_lit = shadow_visibility(SHADOW_VIEW_DIRECTIONAL, world_normal, 0.0);
        color += light_term(s, normalize(-ts.directional_dir), directional.ambient.rgb, directional.diffuse.rgb,
                       directional.specular.rgb, directional_lit);
    }
    for (uint i = 0; i < POINT_LIGHTS; ++i) {
        vec3 to_light = point_pos_ts[i] - ts.frag_pos;
        float d = length(to_light);
        PointLight p = points.lights[i];
        float point_lit = 1.0;
        if ((SHADOWS & LIGHT_POINT) != 0u) {
            point_lit = point_visibility(i, world_normal);
            points_lit *= point_lit;
        }
        color += attenuation(p.attenuation, d) * light_term(s, to_light / d, p.ambient.rgb, p.diffuse.rgb, p.specular.rgb, point_lit);
    }
    if ((LIGHT_KINDS & LIGHT_SPOT) != 0u) {
        vec3 to_light = ts.spot_pos - ts.frag_pos;
        float d = length(to_light);
        vec3 l = to_light / d;
        float theta = dot(l, normalize(-ts.spot_dir));
        // epsilon = cos(inner) - cos(outer); kept above 0 so equal cutoffs give a hard edge, not NaN.
        float cone = clamp((theta - spot.cone.y) / max(spot.cone.x - spot.cone.y, 1e-6), 0.0, 1.0);
        // Outside the outer cone the lookups cannot change the colour (cone is 0); the shadow
        // debug view still shows the map there.
        if ((SHADOWS & LIGHT_SPOT) != 0u && (cone > 0.0 || debug_view == DEBUG_SHADOW))
            spot_lit = shadow_visibility(SHADOW_VIEW_SPOT, world_normal, d);
        cone *= spot_lit;
        color += attenuation(spot.attenuation, d) * light_term(s, l, spot.ambient.rgb, spot.diffuse.rgb, spot.specular.rgb, cone);
    }
    if (SHADING == SHADING_PBR && ENVIRONMENT)
        color += environment_light(s);
    if (debug_view != DEBUG_LIGHTING) {
        vec3 emissive = material.emissive_factor.rgb;
        if ((MATERIAL & MATERIAL_EMISSIVE_MAP) != 0u)
            emissive *= texture(emissive_map, slot_uv(SLOT_EMISSIVE)).rgb;
        color += emissive;
    }

    // Data views store their value as the 8-bit code itself (pre-linearised for the sRGB target);
    // colour views are colours and go through the usual encoding.
    if (debug_view == DEBUG_NORMALS)
        color = srgb_to_linear(normalize(in_tbn * s.n) * 0.5 + 0.5);
    else if (debug_view == DEBUG_TANGENTS)
        color = srgb_to_linear(normalize(in_tbn[0]) * 0.5 + 0.5);
    else if (debug_view == DEBUG_UV)
        color = srgb_to_linear(vec3(fract(slot_uv(SLOT_DIFFUSE)), 0.0));
    else if (debug_view == DEBUG_DIFFUSE)
        color = s.kd;
    else if (debug_view == DEBUG_SPECULAR)
        color = s.ks;
    else if (debug_view == DEBUG_SHADOW) // r directional, g spot, b both: 1 where the light reaches;
        // all three times the point lights' visibility, so a point light's shadow is grey to black
        color = srgb_to_linear(vec3(directional_lit, spot_lit, directional_lit * spot_lit) * points_lit);
    out_color = vec4(color, kd.a);
}
