// Vertex skinning (glTF 2.0 "Skins"): the vertex is placed by the weighted sum of its joints'
// matrices, world(joint) * inverseBindMatrix, computed on the CPU each frame (scene/skinning.h).
// SKIN_INFLUENCES is a specialisation constant: at 0 (every unskinned draw) the code below folds
// away, so those pipelines read no skin data. The skin attributes live in a storage buffer read by
// gl_VertexIndex (not a vertex binding), so unskinned pipelines declare no extra vertex inputs.
layout(constant_id = SPEC_SKIN_INFLUENCES) const uint SKIN_INFLUENCES = 0;

struct SkinVertex {
    uint joints[4];    // two 16-bit joint indices each, the low half first
    vec4 weights[2];   // summing to one
};
layout(std430, set = SET_FRAME, binding = BINDING_JOINTS) readonly buffer JointMatrices { mat4 joint_matrices[]; };
layout(std430, set = SET_FRAME, binding = BINDING_SKIN_VERTICES) readonly buffer SkinVertices { SkinVertex skin_vertices[]; };

// The vertex's skin matrix. The draw's push constants carry the index of its skin's first joint
// and, for a morphed draw (whose blended vertices start at vertex 0), where its skin vertices start.
mat4 skin_matrix() {
    const uint first = uint(draw.normal_matrix[1].w);
    const uint v = uint(gl_VertexIndex) + uint(draw.normal_matrix[2].w);
    mat4 m = mat4(0.0);
    for (uint i = 0; i < SKIN_INFLUENCES; ++i) {
        const uint packed = skin_vertices[v].joints[i / 2];
        const uint joint = (i % 2 == 0) ? (packed & 0xffffu) : (packed >> 16);
        m += skin_vertices[v].weights[i / 4][i % 4] * joint_matrices[first + joint];
    }
    return m;
}

// Skins the position, normal and tangent in place (tangent.w, the handedness, is kept). Normals
// take the skin matrix itself, not its inverse transpose: joints of a rig are rotations,
// translations and uniform scales, for which the two agree up to length (renormalised later);
// a blend of inverse transposes is not the inverse transpose of the blend anyway.
void skin_vertex(inout vec3 position, inout vec3 normal, inout vec4 tangent) {
    if (SKIN_INFLUENCES == 0)
        return;
    const mat4 m = skin_matrix();
    position = vec3(m * vec4(position, 1.0));
    normal = mat3(m) * normal;
    tangent.xyz = mat3(m) * tangent.xyz;
}
