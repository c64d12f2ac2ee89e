// glTF materials, textures, samplers and image records -> scene::Material / Texture / Image,
// as docs/lighting.md ("From glTF materials to Phong inputs") describes. Pixels are decoded later (images.h).
#pragma once
#include <tiny_gltf.h>

#include "scene/import/gltf/context.h"
#include "scene/model.h"

namespace scene::gltf {

// Fills out.materials, out.textures and out.images (name, source and sRGB/linear use; no pixels);
// without `pbr_maps` (LoadOptions::pbr_maps) the materials reference none of the PBR-only maps.
void build_materials(Context& ctx, const tinygltf::Model& model, bool pbr_maps, Model& out);

// The 2x3 KHR_texture_transform matrix T * R * S as rows (per the extension's spec).
void texture_transform_rows(glm::vec2 offset, float rotation, glm::vec2 scale, glm::vec3& row0,
                            glm::vec3& row1);

} // namespace scene::gltf
