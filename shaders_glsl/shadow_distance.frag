#version 450
#extension GL_GOOGLE_include_directive : require
// The fragment stage of a point light's cube face (vertex stage: phong.vert with SHADOW_PASS):
// the map holds the linear distance to the light over the map's far distance, which the lit pass
// compares with its own distance in every direction alike. Bias is applied by the lit pass (the
// hardware's depth bias does not reach a written depth).
#include "interface.h"
#include "frame.glsl"
#include "material.glsl"
#include "lit_inputs.glsl"
#include "shadow_caster.glsl"

void main() {
    discard_masked_texels();
    gl_FragDepth = length(in_world_pos); // phong.vert: (world - light) / far
}
