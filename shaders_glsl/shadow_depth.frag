#version 450
#extension GL_GOOGLE_include_directive : require
// The fragment stage of a shadow map's depth pass (vertex stage: phong.vert with SHADOW_PASS):
// alpha-masked casters drop what the lit pass drops, so their shadows have the same holes.
#include "interface.h"
#include "frame.glsl"
#include "material.glsl"
#include "lit_inputs.glsl"

void main() {
    if (ALPHA_MASK) {
        float alpha = texture(diffuse_map, slot_uv(SLOT_DIFFUSE)).a * material.diffuse_factor.a * in_color.a;
        if (alpha < material.alpha_cutoff)
            discard;
    }
}
