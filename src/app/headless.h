// The headless path shared by `render`, `batch` and `bench`: a device and a render::OffscreenSession
// drawing a LoadedScene, whose camera, lights, shading and debug view each frame reads.
#pragma once
#include <memory>

#include "app/scene_options.h"
#include "image/image_file.h"
#include "render/offscreen_session.h"
#include "vk/context.h"

namespace app {

class HeadlessSession {
public:
    // Uploads the scene's model, releasing its CPU image pixels, and computes its environment's maps.
    HeadlessSession(LoadedScene& scene, const vk::ContextOptions& options);
    // The same on a context made beforehand (app/startup.h makes it while the model loads).
    HeadlessSession(LoadedScene& scene, std::unique_ptr<vk::Context> context);

    // Batch: the next job's scene on the same device, renderer and pipeline cache. With
    // `keep_model`, scene.model is the model already uploaded (moved over from the last scene, with
    // the same shininess override), whose GPU resources stay; else those are freed first and
    // scene.model is uploaded. A new size gets a new target.
    void set_scene(LoadedScene& scene, bool keep_model);

    // Draws the scene at `seconds`, copies it to the host when `read_back`, and waits for the GPU.
    render::DrawStats draw(double seconds, bool read_back) {
        return offscreen_.draw(scene_->config, scene_->debug, seconds, read_back);
    }
    // The pixels of the last frame drawn with read_back.
    void read_pixels(image::Rgba8Image& image) const;

    const render::OffscreenSession& offscreen() const { return offscreen_; }
    // Batch, before a session of another sample count: the device this one draws on. Destroy the
    // session next (it still frees its objects on the context), then give the context to the next.
    std::unique_ptr<vk::Context> take_context() { return std::move(context_); }
    // What computing the last scene's environment maps took (0: it has none).
    double environment_ms() const { return environment_ms_; }

private:
    void load_environment(const LoadedScene& scene);

    const LoadedScene* scene_;
    std::unique_ptr<vk::Context> context_;
    render::OffscreenSession offscreen_; // after the context: it draws on it
    double environment_ms_ = 0;
};

} // namespace app
