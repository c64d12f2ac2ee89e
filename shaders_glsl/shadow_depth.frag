#version 450
#extension GL_GOOGLE_include_directive : require
// The fragment stage of a directional or spot shadow map's depth pass (vertex stage: phong.vert
// with SHADOW_PASS): the rasterised depth, with the hardware's slope-scaled bias, is the map.
#include "interface.h"
#include "frame.glsl"
#include "material.glsl"
#include "lit_inputs.glsl"
#include "shadow_caster.glsl"

void main() {
    discard_masked_texels();
}
