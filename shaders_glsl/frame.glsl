// Set 0 (per frame) and the lit pipeline's push constants, shared by phong.vert and phong.frag.
layout(std140, set = SET_FRAME, binding = BINDING_CAMERA) uniform CameraUbo { CameraBlock camera; };
layout(std140, set = SET_FRAME, binding = BINDING_DIRECTIONAL) uniform DirectionalUbo { DirectionalBlock directional; };
layout(std140, set = SET_FRAME, binding = BINDING_POINTS) uniform PointsUbo { PointLightsBlock points; };
layout(std140, set = SET_FRAME, binding = BINDING_SPOT) uniform SpotUbo { SpotBlock spot; };
layout(push_constant) uniform DrawPushBlock { DrawPush draw; };
// At most this many point lights are lit (points.count may be lower: the viewer's toggle).
layout(constant_id = SPEC_POINT_LIGHTS) const uint POINT_LIGHTS = MAX_POINT_LIGHTS;

// Vertex-to-fragment interface. Everything the lighting needs is already in tangent space
// (the original's design): the fragment shader samples the normal map and lights there.
struct TangentSpace {
    vec3 frag_pos;
    vec3 view_pos;
    vec3 directional_dir;
    vec3 spot_pos;
    vec3 spot_dir;
};
