// glTF animations -> scene::Animation (scene/animation.h). The samplers' data was checked by
// gltf_rules (key times strictly increasing, output counts, formats) before this reads it.
#pragma once
#include <tiny_gltf.h>

#include "scene/gltf_context.h"
#include "scene/model.h"

namespace scene::gltf {

// Fills out.rig.animations (gltf_skin.h fills the skins); channels without a target node are left out (the
// spec lets an extension target something else).
void build_animations(const Context& ctx, const tinygltf::Model& model, Model& out);

} // namespace scene::gltf
