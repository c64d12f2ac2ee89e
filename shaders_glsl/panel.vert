#version 450
// The panel's (Dear ImGui's) triangles: positions in window pixels, mapped to clip space by the
// push constants; colours arrive as sRGB bytes and are made linear for the sRGB target.
layout(push_constant) uniform PanelPush {
    vec2 scale;     // 2 / window size
    vec2 translate; // -1 - offset * scale
} panel;
layout(location = 0) in vec2 in_position;
layout(location = 1) in vec2 in_uv;
layout(location = 2) in vec4 in_color;
layout(location = 0) out vec2 out_uv;
layout(location = 1) out vec4 out_color;

vec3 srgb_to_linear(vec3 c) {
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

void main() {
    out_uv = in_uv;
    out_color = vec4(srgb_to_linear(in_color.rgb), in_color.a);
    gl_Position = vec4(in_position * panel.scale + panel.translate, 0.0, 1.0);
}
