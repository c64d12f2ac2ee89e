// scene::SourceInfo of a glTF document: its container, the extensions it lists and the
// compressed encodings its objects use. Read from the JSON (after schema.cpp has checked it),
// before any decoder rewrites the document.
#pragma once
#include <nlohmann/json.hpp>

#include "scene/model.h"

namespace scene::gltf {

SourceInfo describe_source(const nlohmann::json& doc, bool glb);

} // namespace scene::gltf
