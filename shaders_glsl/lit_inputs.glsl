// What phong.vert hands the fragment stage (beside material.glsl's uv), declared once for both
// fragment shaders that follow it: phong.frag, and shadow_depth.frag, which reads little of it
// but must consume it all.
layout(location = 0) in TangentSpace ts;
layout(location = 6) in vec4 in_color;
layout(location = 7) in mat3 in_tbn;
layout(location = 10) in vec3 point_pos_ts[MAX_POINT_LIGHTS];
layout(location = 26) in vec3 in_world_pos;
