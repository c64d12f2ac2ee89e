// What every model loader takes (options and limits) and reports (stage timings).
#pragma once
#include <cstdint>

namespace scene {

struct LoadLimits {
    uint64_t max_image_pixels = 16384ull * 16384ull; // per image
    uint64_t max_total_bytes = 2ull << 30;           // buffers + decoded images together
    uint32_t max_nodes = 1u << 20;
    uint32_t max_joints = 1024; // per skin: the joint matrices are uploaded every frame
    // Vertices one pass over the model draws (indices, summed over draws): a mesh is drawn again
    // by every node that uses it, so a small file can ask for billions. Lavapipe draws some 13
    // million a second, so the limit bounds a frame to several seconds there.
    uint64_t max_drawn_vertices = 100'000'000;
};

struct LoadOptions {
    bool recompute_tangents = false;  // ignore TANGENT and generate (--recompute-tangents)
    bool allow_external_uris = false; // allow absolute URIs and ones that climb out with ".."
    // Read the maps only PBR shading samples (occlusion; KHR_materials_specular's strength and, beside
    // its colour map, the metallic-roughness map). Without them a Phong or Blinn run decodes and
    // uploads nothing it never samples; the materials then have none of those maps.
    bool pbr_maps = true;
    LoadLimits limits;
};

// Milliseconds spent in each stage, for `vkphong bench`; a loader given one fills it when the load
// succeeds.
struct LoadTimings {
    double parse_ms = 0;
    double mesh_decode_ms = 0; // compressed geometry (KHR_draco_mesh_compression)
    double validate_ms = 0;
    double tangents_ms = 0;
    double decode_ms = 0;
};

} // namespace scene
