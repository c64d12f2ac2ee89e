// render::OffscreenSession: a model drawn frame by frame into an offscreen target on a context the
// caller owns: the renderer, the uploaded model, the target, the model's animations, GPU timing and
// pipeline statistics. Each frame is drawn, optionally copied to the host, and waited for.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "render/gpu_model.h"
#include "render/offscreen.h"
#include "render/renderer.h"
#include "scene/animation.h"
#include "scene/config/scene_config.h"
#include "scene/eval/frame_state.h"
#include "scene/model.h"
#include "vk/context.h"
#include "vk/gpu_timer.h"
#include "vk/owned.h"
#include "vk/pipeline.h"

namespace render {

// The model a session draws, kept by reference (it must outlive its use), and what is fixed with
// it: the shininess override baked into its uploaded materials, the animations that play and the
// frame features whose pipelines are made before the first frame.
struct OffscreenModel {
    scene::Model& model;
    std::optional<float> shininess;
    std::vector<uint32_t> animations;
    scene::FrameFeatures features;
};

struct OffscreenTimings {
    UploadTimings upload;
    double pipelines_ms = 0; // creating the pipelines the model needs (from the cache when warm)
    double animation_ms = 0; // the last frame's CPU time evaluating its pose (animations, node matrices)
    double morph_ms = 0;     // the last frame's CPU time blending morph targets (inside its recording)
};

class OffscreenSession {
public:
    // Uploads the model, releasing its CPU image pixels, and makes a `size` target.
    OffscreenSession(vk::Context& context, VkSampleCountFlagBits samples, const OffscreenModel& model,
                     VkExtent2D size);
    ~OffscreenSession(); // waits for the device
    OffscreenSession(const OffscreenSession&) = delete;
    OffscreenSession& operator=(const OffscreenSession&) = delete;

    // The next model on the same renderer and pipeline cache. With `keep_upload`, model.model is
    // the model already uploaded (moved elsewhere, with the same shininess override), whose GPU
    // resources stay; else those are freed first and model.model is uploaded. A new size gets a
    // new target.
    void set_model(const OffscreenModel& model, VkExtent2D size, bool keep_upload);

    // Draws `config` (with `debug`) at `seconds`, copies it to the host when `read_back`, and waits
    // for the GPU.
    DrawStats draw(const scene::SceneConfig& config, scene::DebugView debug, double seconds, bool read_back);
    // The pixels of the last frame drawn with read_back (rows top to bottom, RGBA8).
    void read_pixels(std::vector<uint8_t>& out) const { target_->read_pixels(out); }
    VkExtent2D extent() const { return target_->extent(); }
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
    const GpuModel& gpu_model() const { return *gpu_model_; }
    VkSampleCountFlagBits samples() const { return renderer_.samples(); }
    const Renderer& renderer() const { return renderer_; }
    // Renderer::load_environment.
    double load_environment(uint32_t width, uint32_t height, std::span<const float> rgba) {
        return renderer_.load_environment(width, height, rgba);
    }
    const OffscreenTimings& timings() const { return timings_; }

private:
    void set_pipelines(const OffscreenModel& model); // the renderer's draw list and pipelines for it

    OffscreenTimings timings_;
    vk::Context& context_;
    vk::PipelineCache cache_;
    Renderer renderer_;
    std::optional<GpuModel> gpu_model_;
    std::optional<OffscreenTarget> target_;
    vk::GpuTimer timer_;
    vk::OwnedQueryPool statistics_;
    std::optional<scene::Animator> animator_; // re-made with each model: it refers to the model's rig
};

} // namespace render
