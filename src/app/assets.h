// Where the built-in default scene lives: beside an installed executable
// (PREFIX/share/vkphong/assets) or, for a build tree, in the source checkout.
#pragma once
#include <filesystem>

namespace app {

std::filesystem::path default_model_path();

} // namespace app
