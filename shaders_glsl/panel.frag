#version 450
// Dear ImGui's font atlas: white glyphs with coverage in alpha, times the vertex colour.
layout(set = 0, binding = 0) uniform sampler2D atlas;
layout(location = 0) in vec2 in_uv;
layout(location = 1) in vec4 in_color;
layout(location = 0) out vec4 out_color;

void main() { out_color = in_color * texture(atlas, in_uv); }
