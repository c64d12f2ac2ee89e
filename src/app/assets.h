// Where the built-in default scene lives: beside an installed executable
// (PREFIX/share/vkphong/assets) or, for a build tree, in the source checkout.
#pragma once
#include <filesystem>

namespace app {

// The default scene's model, and its scene file (camera and lights framed for it).
std::filesystem::path default_model_path();
std::filesystem::path default_scene_path();

} // namespace app
