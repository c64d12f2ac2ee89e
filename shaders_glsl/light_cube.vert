#version 450
#extension GL_GOOGLE_include_directive : require
#include "interface.h"

layout(std140, set = SET_FRAME, binding = BINDING_CAMERA) uniform CameraUbo { CameraBlock camera; };
layout(push_constant) uniform CubePushBlock { CubePush cube; };
layout(location = ATTR_POSITION) in vec3 in_position;

void main() { gl_Position = camera.projection * camera.view * cube.model * vec4(in_position, 1.0); }
