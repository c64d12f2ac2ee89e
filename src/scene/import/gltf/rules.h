// The glTF 2.0 rules that link objects to each other or look at accessor data: what an accessor
// is used for decides its allowed format and packing, nodes and meshes must agree on skins and
// morph targets, animation samplers must fit their channels. Checked after validate_accessors
// (so every accessor can be read), before the meshes and the node tree are built. The README's
// "What the loader enforces" table lists each rule with its generated test case.
#pragma once
#include <tiny_gltf.h>

#include "scene/import/gltf/context.h"

namespace scene::gltf {

// Throws InputError for the first broken rule; adds a warning for each rule the loader is
// deliberately lenient about (the data is still unambiguous).
void check_spec_rules(Context& ctx, const tinygltf::Model& model);

} // namespace scene::gltf
