// The glTF stages report through the loaders' shared context, with JSON paths for WHERE.
#pragma once
#include "scene/import/context.h"

namespace scene::gltf {

using import::Context;
using import::item;

} // namespace scene::gltf
