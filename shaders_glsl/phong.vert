#version 450
#extension GL_GOOGLE_include_directive : require
#include "interface.h"
#include "frame.glsl"
#include "shadow.glsl"
#include "skinning.glsl"

layout(location = ATTR_POSITION) in vec3 in_position;
layout(location = ATTR_NORMAL) in vec3 in_normal;
layout(location = ATTR_UV0) in vec2 in_uv0;
layout(location = ATTR_UV1) in vec2 in_uv1;
layout(location = ATTR_TANGENT) in vec4 in_tangent;
layout(location = ATTR_COLOR) in vec4 in_color;

layout(location = 0) out TangentSpace ts;
layout(location = 5) out vec4 out_uv; // xy TEXCOORD_0, zw TEXCOORD_1
layout(location = 6) out vec4 out_color;
layout(location = 7) out mat3 out_tbn; // world-space T, B, N: debug views and shadow lookups only
layout(location = 10) out vec3 point_pos_ts[MAX_POINT_LIGHTS];
layout(location = 26) out vec3 out_world_pos; // shadow lookups

// Clip coordinates of r (from the light) on cube face `face`: x, y and depth along the face's
// axes as the Vulkan spec's cube map table picks them (sc, tc, ma), so that the face's texel
// (s, t) is where a lookup in direction r lands. Depth runs from a near plane at far / 1000 to
// the far plane (1 / inv_far); only clipping uses it, shadow_distance.frag writes the distance.
vec4 cube_face_clip(vec3 r, uint face, float inv_far) {
    vec3 a; // sc, tc, ma
    switch (face) {
    case 0: a = vec3(-r.z, -r.y, r.x); break;  // +X
    case 1: a = vec3(r.z, -r.y, -r.x); break;  // -X
    case 2: a = vec3(r.x, r.z, r.y); break;    // +Y
    case 3: a = vec3(r.x, -r.z, -r.y); break;  // -Y
    case 4: a = vec3(r.x, -r.y, r.z); break;   // +Z
    default: a = vec3(-r.x, -r.y, -r.z); break; // -Z
    }
    const float near_fraction = 1e-3;
    return vec4(a.x, a.y, (a.z * inv_far - near_fraction) / (1.0 - near_fraction) / inv_far, a.z);
}

void main() {
    vec3 position = in_position;
    vec3 normal = in_normal;
    vec4 tangent = in_tangent;
    skin_vertex(position, normal, tangent);
    vec4 world = draw.model * vec4(position, 1.0);
    out_uv = vec4(in_uv0, in_uv1);
    out_color = in_color;
    if (SHADOW_PASS) {
        // The draw's first instance names the shadow view or cube face (render/shadow_maps.cpp).
        if (gl_InstanceIndex < SHADOW_VIEWS) {
            gl_Position = shadow.views[gl_InstanceIndex].view_projection * world;
        } else {
            uint cube = uint(gl_InstanceIndex) - SHADOW_VIEWS;
            vec4 light = shadow.points[cube / CUBE_FACES];
            vec3 r = world.xyz - light.xyz;
            out_world_pos = r * light.w; // shadow_distance.frag writes its length
            gl_Position = cube_face_clip(r, cube % CUBE_FACES, light.w);
        }
        return;
    }
    gl_Position = camera.projection * camera.view * world;
    out_world_pos = world.xyz;

    mat3 normal_matrix = mat3(draw.normal_matrix[0].xyz, draw.normal_matrix[1].xyz, draw.normal_matrix[2].xyz);
    vec3 n = normalize(normal_matrix * normal);
    vec3 t = normalize(mat3(draw.model) * tangent.xyz);
    t = normalize(t - dot(t, n) * n); // Gram-Schmidt: T may have been skewed by a non-uniform scale
    // glTF: bitangent = cross(N, T) * w. A mirroring model matrix flips the cross product, so
    // its determinant's sign (normal_matrix[0].w) restores the file's handedness.
    vec3 b = cross(n, t) * (tangent.w * draw.normal_matrix[0].w);
    mat3 tbn = mat3(t, b, n);
    mat3 to_tangent = transpose(tbn); // orthonormal basis: the transpose is the inverse

    ts.frag_pos = to_tangent * world.xyz;
    ts.view_pos = to_tangent * camera.position.xyz;
    ts.directional_dir = to_tangent * directional.direction.xyz;
    ts.spot_pos = to_tangent * spot.position.xyz;
    ts.spot_dir = to_tangent * spot.direction.xyz;
    for (uint i = 0; i < POINT_LIGHTS; ++i)
        point_pos_ts[i] = to_tangent * points.lights[i].position.xyz;

    out_tbn = tbn;
}
