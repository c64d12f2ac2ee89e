// The headless path shared by `render` and `bench`: a device, the renderer, the uploaded model and
// an offscreen target; each frame is drawn, optionally copied to the host, and waited for.
#pragma once
#include <memory>
#include <optional>

#include "app/scene_options.h"
#include "image/image_file.h"
#include "render/gpu_model.h"
#include "render/offscreen.h"
#include "render/renderer.h"
#include "vk/context.h"
#include "vk/gpu_timer.h"
#include "vk/owned.h"
#include "vk/pipeline.h"

namespace app {

struct HeadlessTimings {
    render::UploadTimings upload;
    double pipelines_ms = 0; // creating the pipelines the model needs (from the cache when warm)
    double animation_ms = 0; // the last frame's CPU time evaluating its pose (animations, node matrices)
    double morph_ms = 0;     // the last frame's CPU time blending morph targets (inside its recording)
};

class HeadlessSession {
public:
    // Uploads the scene's model, releasing its CPU image pixels.
    HeadlessSession(LoadedScene& scene, const vk::ContextOptions& options);
    // The same on a context made beforehand (app/startup.h makes it while the model loads).
    HeadlessSession(LoadedScene& scene, std::unique_ptr<vk::Context> context);
    ~HeadlessSession(); // waits for the device
    HeadlessSession(const HeadlessSession&) = delete;
    HeadlessSession& operator=(const HeadlessSession&) = delete;

    // Batch: the next job's scene on the same device, renderer and pipeline cache. With
    // `keep_model`, scene.model is the model already uploaded (moved over from the last scene, with
    // the same shininess override), whose GPU resources stay; else those are freed first and
    // scene.model is uploaded. A new size gets a new target.
    void set_scene(LoadedScene& scene, bool keep_model);

    // Draws the scene at `seconds`, copies it to the host when `read_back`, and waits for the GPU.
    render::DrawStats draw(double seconds, bool read_back);
    // The pixels of the last frame drawn with read_back.
    void read_pixels(image::Rgba8Image& image) const;
    // GPU time of the last frame from timestamp queries; empty when the queue has no timestamps.
    std::optional<double> last_gpu_ms() const;
    // The last frame's pipeline statistics; empty when the device has no such queries.
    struct Statistics {
        uint64_t clipped_primitives = 0;   // triangles that reached the rasteriser
        uint64_t fragment_invocations = 0; // as the driver counts them (lavapipe: per shaded lane)
    };
    std::optional<Statistics> last_statistics() const;

    const vk::Context& context() const { return context_; }
    const vk::PipelineCache& pipeline_cache() const { return cache_; }
    const render::GpuModel& gpu_model() const { return *gpu_model_; }
    VkSampleCountFlagBits samples() const { return renderer_.samples(); }
    const render::Renderer& renderer() const { return renderer_; }
    const HeadlessTimings& timings() const { return timings_; }

private:
    void set_model_pipelines(); // the renderer's draw list and pipelines for scene_'s model

    const LoadedScene* scene_;
    HeadlessTimings timings_;
    std::unique_ptr<vk::Context> owned_context_;
    vk::Context& context_;
    vk::PipelineCache cache_;
    render::Renderer renderer_;
    std::optional<render::GpuModel> gpu_model_;
    std::optional<render::OffscreenTarget> target_;
    vk::GpuTimer timer_;
    vk::OwnedQueryPool statistics_;
    std::optional<scene::Animator> animator_; // re-made with each scene: it refers to the model's rig
};

} // namespace app
