#include "app/assets.h"

#include <system_error>

namespace app {
namespace {

std::filesystem::path asset_path(const char* relative) {
    std::error_code error;
    // An installed executable finds its assets by the path from the install's bin folder to them
    // (GNUInstallDirs; "../share/vkphong/assets" by default), wherever the prefix was moved; a
    // build-tree executable falls back to the source checkout.
    std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) {
        auto installed = exe.parent_path() / VKPHONG_ASSETS_FROM_BINDIR / relative;
        if (std::filesystem::exists(installed, error))
            return installed;
    }
    return std::filesystem::path(VKPHONG_SOURCE_ASSET_DIR) / relative;
}

} // namespace

std::filesystem::path default_model_path() {
    return asset_path("default_scene/default_scene.gltf");
}

std::filesystem::path default_scene_path() {
    return asset_path("default_scene/default_scene.json");
}

} // namespace app
