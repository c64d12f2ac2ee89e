#version 450
#extension GL_GOOGLE_include_directive : require
#include "interface.h"

layout(push_constant) uniform CubePushBlock { CubePush cube; };
layout(location = 0) out vec4 out_color;

void main() { out_color = cube.color; } // unlit: the light's own diffuse colour
