// glTF animations -> scene::Animation (scene/animation.h). The samplers' data was checked by
// rules.cpp (key times strictly increasing, output counts, formats) before this reads it.
#pragma once
#include <tiny_gltf.h>

#include "scene/import/gltf/context.h"
#include "scene/model.h"

namespace scene::gltf {

// Fills out.rig.animations (skin.h fills the skins); channels without a target node are left out (the
// spec lets an extension target something else).
void build_animations(const Context& ctx, const tinygltf::Model& model, Model& out);

} // namespace scene::gltf
