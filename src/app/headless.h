// The headless path shared by `render` and `bench`: a device, the renderer, the uploaded model and
// an offscreen target; each frame is drawn, copied to the host and returned as RGBA8 pixels.
#pragma once
#include <memory>

#include "app/scene_options.h"
#include "image/image_file.h"
#include "render/gpu_model.h"
#include "render/offscreen.h"
#include "render/renderer.h"
#include "vk/context.h"
#include "vk/pipeline.h"

namespace app {

struct HeadlessTimings {
    render::UploadTimings upload;
    double pipelines_ms = 0; // creating the pipelines the model needs (from the cache when warm)
};

class HeadlessSession {
public:
    HeadlessSession(const LoadedScene& scene, const vk::ContextOptions& options);

    // Renders the scene at `seconds` into `image` (resized to the target).
    render::DrawStats render_frame(double seconds, image::Rgba8Image& image);

    const vk::Context& context() const { return context_; }
    const HeadlessTimings& timings() const { return timings_; }
    bool pipeline_cache_was_warm() const { return cache_.loaded_from_disk(); }

private:
    const LoadedScene& scene_;
    HeadlessTimings timings_;
    vk::Context context_;
    vk::PipelineCache cache_;
    render::Renderer renderer_;
    render::GpuModel gpu_model_;
    render::OffscreenTarget target_;
};

} // namespace app
