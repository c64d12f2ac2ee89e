#version 450
#extension GL_GOOGLE_include_directive : require
// The image-based light's maps, from an equirectangular radiance image (docs/lighting.md,
// "Image-based light"): one dispatch per target level, z = cube face.
#include "interface.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = BINDING_ENV_SOURCE) uniform sampler2D source;
layout(set = 0, binding = BINDING_ENV_TARGET, rgba16f) uniform writeonly image2DArray target;
layout(push_constant) uniform EnvironmentPushBlock { EnvironmentPush env; };

const float PI = 3.14159265358979;
const uint PREFILTER_SAMPLES = 64;
const uint LUT_SAMPLES = 256;

// The direction of point uv of cube face `face`: the inverse of the Vulkan spec's cube map
// selection (as phong.vert's cube_face_clip).
vec3 cube_direction(vec2 uv, uint face) {
    vec2 st = uv * 2.0 - 1.0;
    switch (face) {
    case 0: return normalize(vec3(1.0, -st.y, -st.x));
    case 1: return normalize(vec3(-1.0, -st.y, st.x));
    case 2: return normalize(vec3(st.x, 1.0, st.y));
    case 3: return normalize(vec3(st.x, -1.0, -st.y));
    case 4: return normalize(vec3(st.x, -st.y, 1.0));
    default: return normalize(vec3(-st.x, -st.y, -1.0));
    }
}

// The image's centre column looks along -Z, +X a quarter of the width to its right; the top row is +Y.
vec2 equirect_uv(vec3 d) {
    return vec2(atan(d.x, -d.z) / (2.0 * PI) + 0.5, acos(clamp(d.y, -1.0, 1.0)) / PI);
}

vec2 hammersley(uint i, uint n) {
    return vec2((float(i) + 0.5) / float(n), float(bitfieldReverse(i)) * 2.3283064365386963e-10);
}

// A GGX half vector around n, distributed as D(h) (n.h).
vec3 ggx_half(vec2 xi, vec3 n, float a2) {
    float phi = 2.0 * PI * xi.y;
    float cos_theta = sqrt((1.0 - xi.x) / (1.0 + (a2 - 1.0) * xi.x));
    float sin_theta = sqrt(1.0 - cos_theta * cos_theta);
    vec3 up = abs(n.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
    vec3 t = normalize(cross(up, n));
    vec3 b = cross(n, t);
    return t * (sin_theta * cos(phi)) + b * (sin_theta * sin(phi)) + n * cos_theta;
}

// (1 / pi) times the integral of radiance * max(n.l, 0): every texel of a small source level.
vec3 irradiance(vec3 n) {
    int level = int(env.pass.z);
    ivec2 size = textureSize(source, level);
    vec3 sum = vec3(0.0);
    for (int y = 0; y < size.y; ++y) {
        float theta = PI * (float(y) + 0.5) / float(size.y);
        float solid_angle = (2.0 * PI / float(size.x)) * (PI / float(size.y)) * sin(theta);
        for (int x = 0; x < size.x; ++x) {
            float phi = 2.0 * PI * ((float(x) + 0.5) / float(size.x) - 0.5);
            vec3 d = vec3(sin(theta) * sin(phi), cos(theta), -sin(theta) * cos(phi));
            sum += texelFetch(source, ivec2(x, y), level).rgb * (max(dot(n, d), 0.0) * solid_angle);
        }
    }
    return sum / PI;
}

// Radiance around r weighted by GGX of the level's roughness, with N = V = r (the split sum's
// assumption); each sample reads the source level whose texels cover its share of the lobe.
vec3 prefilter(vec3 r) {
    float roughness = env.pass.y;
    float alpha = max(roughness * roughness, 1e-3);
    float a2 = alpha * alpha;
    vec2 size = vec2(textureSize(source, 0));
    float source_texel = 4.0 * PI / (size.x * size.y);
    float finest = max(0.5 * log2(env.pass.w / source_texel), 0.0);
    // Roughness 0 is a mirror: every sample would be r itself.
    uint samples = roughness == 0.0 ? 1u : PREFILTER_SAMPLES;
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0; i < samples; ++i) {
        vec3 h = samples == 1u ? r : ggx_half(hammersley(i, samples), r, a2);
        vec3 l = 2.0 * dot(r, h) * h - r;
        float n_dot_l = dot(r, l);
        if (n_dot_l <= 0.0)
            continue;
        float n_dot_h = max(dot(r, h), 0.0);
        float d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
        float pdf = a2 / (PI * d * d) / 4.0; // D (n.h) / (4 v.h), with n.h = v.h
        float sample_angle = 1.0 / (float(samples) * pdf);
        float lod = max(0.5 * log2(sample_angle / source_texel) + 1.0, finest);
        sum += textureLod(source, equirect_uv(l), lod).rgb * n_dot_l;
        weight += n_dot_l;
    }
    return sum / max(weight, 1e-6);
}

// The split sum's BRDF terms at (n.v, roughness): the scale of F0 and of F90 in the specular lobe's
// directional albedo, and the cosine-weighted mean of (1 - |v.h|)^5, the diffuse term's Fresnel.
vec3 brdf_terms(float n_dot_v, float roughness) {
    float alpha = max(roughness * roughness, 1e-3);
    float a2 = alpha * alpha;
    vec3 n = vec3(0.0, 0.0, 1.0);
    vec3 v = vec3(sqrt(1.0 - n_dot_v * n_dot_v), 0.0, n_dot_v);
    float g1_v = n_dot_v + sqrt(a2 + (1.0 - a2) * n_dot_v * n_dot_v);
    float scale = 0.0, bias = 0.0, diffuse = 0.0;
    for (uint i = 0; i < LUT_SAMPLES; ++i) {
        vec2 xi = hammersley(i, LUT_SAMPLES);
        vec3 h = ggx_half(xi, n, a2);
        vec3 l = 2.0 * dot(v, h) * h - v;
        float n_dot_l = l.z;
        float v_dot_h = max(dot(v, h), 0.0);
        if (n_dot_l > 0.0) {
            float visibility = 1.0 / ((n_dot_l + sqrt(a2 + (1.0 - a2) * n_dot_l * n_dot_l)) * g1_v);
            // f cos / pdf without F: D Vis (n.l) / (D (n.h) / (4 v.h))
            float w = visibility * n_dot_l * 4.0 * v_dot_h / max(h.z, 1e-6);
            float fc = pow(max(1.0 - v_dot_h, 0.0), 5.0);
            scale += (1.0 - fc) * w;
            bias += fc * w;
        }
        // Cosine-distributed l for the diffuse term.
        float phi = 2.0 * PI * xi.y;
        vec3 c = vec3(sqrt(xi.x) * cos(phi), sqrt(xi.x) * sin(phi), sqrt(1.0 - xi.x));
        diffuse += pow(max(1.0 - abs(dot(v, normalize(c + v))), 0.0), 5.0);
    }
    return vec3(scale, bias, diffuse) / float(LUT_SAMPLES);
}

void main() {
    ivec3 texel = ivec3(gl_GlobalInvocationID);
    ivec2 size = imageSize(target).xy;
    if (any(greaterThanEqual(texel.xy, size)))
        return;
    vec2 uv = (vec2(texel.xy) + 0.5) / vec2(size);
    uint pass = uint(env.pass.x);
    vec3 value;
    if (pass == ENV_PASS_BRDF_LUT)
        value = brdf_terms(uv.x, uv.y);
    else if (pass == ENV_PASS_IRRADIANCE)
        value = irradiance(cube_direction(uv, uint(texel.z)));
    else
        value = prefilter(cube_direction(uv, uint(texel.z)));
    imageStore(target, texel, vec4(value, 1.0));
}
