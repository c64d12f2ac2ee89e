#include "app/assets.h"

#include <system_error>

namespace app {
namespace {

constexpr const char* DEFAULT_MODEL = "default_scene/default_scene.gltf";

} // namespace

std::filesystem::path default_model_path() {
    std::error_code error;
    // An installed executable finds PREFIX/share/vkphong/assets beside its bin/ folder, wherever
    // the prefix was moved; a build-tree executable falls back to the source checkout.
    std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) {
        auto installed = exe.parent_path().parent_path() / "share" / "vkphong" / "assets" / DEFAULT_MODEL;
        if (std::filesystem::exists(installed, error))
            return installed;
    }
    for (const char* dir : {VKPHONG_INSTALL_ASSET_DIR, VKPHONG_SOURCE_ASSET_DIR}) {
        auto candidate = std::filesystem::path(dir) / DEFAULT_MODEL;
        if (std::filesystem::exists(candidate, error))
            return candidate;
    }
    return std::filesystem::path(VKPHONG_SOURCE_ASSET_DIR) / DEFAULT_MODEL;
}

} // namespace app
