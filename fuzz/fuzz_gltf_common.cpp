#include "fuzz_gltf_common.h"

#include "base/input_error.h"
#include "fuzz_input_file.h"
#include "scene/import/gltf/loader.h"
#include "scene/config/scene_config.h"

namespace fuzz {

// Smaller than the defaults so that an input the loader accepts as within its limits still fits
// libFuzzer's 2 GB RSS limit under ASan (whose shadow memory and quarantine multiply every
// allocation); the checks exercised are the same, only the thresholds are lower.
scene::LoadOptions fuzz_options() {
    scene::LoadOptions options;
    options.limits.max_image_pixels = 2048ull * 2048ull;
    options.limits.max_total_bytes = 64ull << 20;
    options.limits.max_nodes = 1u << 16;
    return options;
}

void load_gltf_bytes(const char* name, const uint8_t* data, size_t size) {
    static const scene::LoadOptions options = fuzz_options();
    std::filesystem::path file = write_input_file(name, data, size);
    try {
        scene::Model model = scene::load_gltf(file, options);
        // What render does with an accepted model's animations: all of them evaluated at a few
        // times (inside, before and past the clips) and framed over their clips.
        const std::vector<uint32_t> all = scene::select_animations(model.rig, "all");
        scene::Pose pose;
        for (double t : {-1.0, 0.0, 0.37, 1e6}) {
            scene::evaluate_pose(model.rig, all, t, pose);
        }
        scene::animated_bounds(model, all);
    } catch (const base::InputError&) {
        // The contract's answer to bad input (exit 2); anything else escaping is a finding.
    }
}

} // namespace fuzz
