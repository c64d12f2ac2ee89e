// tinyobjloader's shapes -> primitives (one per shape and material), with computed normals where
// the file has none and generated tangents for normal-mapped materials.
#pragma once
#include <tiny_obj_loader.h>

#include "scene/import/context.h"
#include "scene/import/load_options.h"
#include "scene/model.h"

namespace scene::obj {

// out.materials holds one material per tinyobjloader material; faces without one get a plain
// default material, appended here. Normals missing from a corner are the area-weighted average
// over its smoothing group's faces at that position (flat for `s off`; when the file has no `s`
// statement at all, every face is smoothed together). UVs are flipped to a top-left origin.
// Fills primitives, draws (one per primitive, identity transform), mesh count and bounds.
void build_meshes(const import::Context& ctx, const tinyobj::attrib_t& attrib,
                  const std::vector<tinyobj::shape_t>& shapes, bool smoothing_statements, Model& out,
                  double& tangents_ms);

} // namespace scene::obj
