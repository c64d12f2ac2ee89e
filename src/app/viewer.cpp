// The windowed viewer: a GLFW window, the swapchain and the shared renderer, one frame per step.
#include "app/viewer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>
#include <utility>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <nlohmann/json.hpp>

#include "app/memory_report.h"
#include "app/panel.h"
#include "app/shader_compiler.h"
#include "app/viewer_hooks.h"
#include "app/viewer_input.h"
#include "base/cpu_time.h"
#include "base/input_error.h"
#include "base/output_file.h"
#include "base/stop_signal.h"
#include "image/image_file.h"
#include "render/attachments.h"
#include "render/gpu_model.h"
#include "render/readback.h"
#include "render/renderer.h"
#include "vk/check.h"
#include "vk/gpu_timer.h"
#include "vk/owned.h"
#include "vk/pipeline.h"
#include "vk/swapchain.h"

namespace app {
namespace {

using Clock = std::chrono::steady_clock;

VkPresentModeKHR parse_present_mode(const std::string& name) {
    if (name == "mailbox")
        return VK_PRESENT_MODE_MAILBOX_KHR;
    if (name == "immediate")
        return VK_PRESENT_MODE_IMMEDIATE_KHR;
    return VK_PRESENT_MODE_FIFO_KHR;
}

// GLFW's library state and the window, released in reverse order.
class Window {
public:
    Window(VkExtent2D size, const std::string& title) {
        if (!glfwInit())
            throw vk::VulkanError(
                "vkphong view needs a display (set DISPLAY or WAYLAND_DISPLAY, or run under "
                "xvfb-run); use 'vkphong render' for headless output",
                VK_ERROR_INITIALIZATION_FAILED);
        if (!glfwVulkanSupported()) {
            glfwTerminate();
            throw vk::VulkanError("GLFW found no Vulkan loader: apt-get install libvulkan1 mesa-vulkan-drivers",
                                  VK_ERROR_INITIALIZATION_FAILED);
        }
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
        window_ = glfwCreateWindow(int(size.width), int(size.height), title.c_str(), nullptr, nullptr);
        if (!window_) {
            glfwTerminate();
            throw vk::VulkanError("could not create a window", VK_ERROR_INITIALIZATION_FAILED);
        }
    }
    ~Window() {
        glfwDestroyWindow(window_);
        glfwTerminate();
    }
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;
    GLFWwindow* get() const { return window_; }

private:
    GLFWwindow* window_ = nullptr;
};

vk::ContextOptions windowed_context_options(const SceneOptions& options, GLFWwindow* window) {
    vk::ContextOptions context = context_options(options);
    uint32_t extension_count = 0;
    const char** extensions = glfwGetRequiredInstanceExtensions(&extension_count);
    context.instance_extensions.assign(extensions, extensions + extension_count);
    context.need_swapchain = true;
    context.create_surface = [window](VkInstance instance) {
        VkSurfaceKHR surface = VK_NULL_HANDLE;
        return glfwCreateWindowSurface(instance, window, nullptr, &surface) == VK_SUCCESS ? surface
                                                                                          : VK_NULL_HANDLE;
    };
    return context;
}

// GPU time per frame of what is recorded between begin and end (the whole frame for the panel's
// graph and the windowed bench; the panel's own rendering for the bench): a timestamp pair per frame
// slot, read when the slot comes round again (its fence has signalled), and for the frames still in
// flight at the end. Each reading is also appended to `out` when there is one.
class FrameGpuTimes {
public:
    // `begin_stage` as vk::GpuTimer::begin's.
    FrameGpuTimes(const vk::Context& context, std::vector<double>* out,
                  VkPipelineStageFlags2 begin_stage = VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT)
        : out_(out), begin_stage_(begin_stage) {
        timer_.emplace(context, gpu::FRAMES_IN_FLIGHT);
    }
    // The most recent frame's GPU time collected; taken once.
    std::optional<double> take_latest() { return std::exchange(latest_, std::nullopt); }
    // After the slot's fence: collects its previous frame, then starts timing this one.
    void begin(VkCommandBuffer cmd, uint32_t slot) {
        if (!timer_)
            return;
        collect(slot);
        timer_->begin(cmd, slot, begin_stage_);
    }
    void end(VkCommandBuffer cmd, uint32_t slot) {
        if (!timer_)
            return;
        timer_->end(cmd, slot);
        timed_[slot] = true;
    }
    // With the queue idle: the frames still unread, oldest first (`next_slot` holds the oldest).
    void finish(uint32_t next_slot) {
        for (uint32_t i = 0; timer_ && i < gpu::FRAMES_IN_FLIGHT; ++i)
            collect((next_slot + i) % gpu::FRAMES_IN_FLIGHT);
    }

private:
    void collect(uint32_t slot) {
        if (!timed_[slot])
            return;
        timed_[slot] = false;
        latest_ = timer_->ms(slot);
        if (latest_ && out_)
            out_->push_back(*latest_);
    }

    std::vector<double>* out_;
    VkPipelineStageFlags2 begin_stage_;
    std::optional<double> latest_;
    std::optional<vk::GpuTimer> timer_;
    std::array<bool, gpu::FRAMES_IN_FLIGHT> timed_{};
};

// glfwWaitEvents does not return for a signal: while the viewer lives, a thread waits for SIGINT or
// SIGTERM and posts an empty event, so that the loop sees the stop at once.
class SignalWake {
public:
    SignalWake()
        : thread_([] {
              while (base::wait_for_stop_signal())
                  glfwPostEmptyEvent();
          }) {}
    ~SignalWake() {
        base::release_stop_signal_wait();
        thread_.join();
    }
    SignalWake(const SignalWake&) = delete;
    SignalWake& operator=(const SignalWake&) = delete;

private:
    std::thread thread_;
};

// Frames drawn after an event while the panel is shown: ImGui sees a click or a key in one frame and
// shows its effect (a header opened, the window resized to fit, a popup placed) in the next ones.
constexpr uint32_t PANEL_SETTLE_FRAMES = 3;

class Viewer {
public:
    Viewer(const ViewOptions& options, LoadedScene scene, ViewerStats* stats);
    ~Viewer();
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;

    // One iteration of the loop: input, pending reloads, then a frame drawn and presented when
    // the window is visible. Returns false once the viewer should stop.
    bool step();
    // After the last step: the GPU times of the frames still in flight.
    void finish();

private:
    bool ensure_swapchain(); // false while there is nothing to draw on (minimised)
    bool time_runs() const { return !state_.paused && state_.time_speed != 0.0f; }
    // Whether the next frame can differ from the last one without an event.
    bool changing() const;
    void wait_for_events();
    void run_timed_hooks();
    void report_keys();
    void reload_scene();
    void load_environment(); // scene_'s, if it has one
    void open_dropped();
    void reload_shaders();
    void build_panel(float dt);
    void save_scene(const std::string& path);
    void update_materials();
    bool draw_and_present(); // false when the swapchain was out of date: nothing was drawn
    void apply_test_hooks();
    void update_title(float dt);

    const ViewOptions& options_;
    ViewerStats* stats_;
    SceneOptions scene_options_; // --model replaced by a dropped file once one opens
    LoadedScene scene_;
    scene::SceneConfig loaded_config_; // as loaded, before the panel's edits: what Reset returns to
    std::string title_base_;
    // Declared in the order they are made; the destructor waits for the device before any goes.
    Window window_;
    SignalWake signal_wake_; // before the window goes: it posts to GLFW
    vk::Context context_;
    vk::PipelineCache cache_;
    vk::Swapchain swapchain_;
    render::Renderer renderer_;
    std::unique_ptr<render::GpuModel> gpu_model_;
    std::array<vk::OwnedSemaphore, gpu::FRAMES_IN_FLIGHT> image_available_;
    render::FrameAttachments attachments_; // depth and the MSAA colour image, per swapchain size
    render::Readback screenshot_; // the copy of a captured frame
    FrameGpuTimes gpu_times_;
    FrameGpuTimes panel_gpu_times_; // the panel's own rendering, while it is shown
    scene::Animator animator_;
    Panel panel_;
    PanelStats panel_stats_;
    double panel_build_cpu_ms_ = 0; // this frame's Panel::build, for ViewerStats::panel_cpu_ms

    ViewerState state_;
    scene::SceneConfig frame_config_; // reused every frame: assigning into it does not allocate
    bool swapchain_ok_ = false;
    bool drawable_ = true; // the last step found the window drawable (not minimised)
    uint32_t presented_ = 0;
    uint32_t slot_ = 0;
    Clock::time_point last_step_ = Clock::now();
    Clock::time_point last_present_;
    double restore_at_ = -1.0; // --iconify-at: when to restore the window
    uint32_t frame_hooks_end_;
    uint32_t frames_due_ = 0;     // frames still to draw for the last event
    double first_present_ = -1.0; // glfwGetTime() of the first present: the timed hooks count from it
    std::vector<TimedKey> keys_;  // --key-at, in time order
    size_t next_key_ = 0;
    std::vector<std::pair<const TimedKey*, Clock::time_point>> keys_sent_; // sent, not yet presented
    double title_clock_ = 0.0;
    uint32_t title_frames_ = 0;
};

Viewer::Viewer(const ViewOptions& options, LoadedScene scene, ViewerStats* stats)
    : options_(options), stats_(stats), scene_options_(options.scene), scene_(std::move(scene)),
      loaded_config_(scene_.config), title_base_("vkphong - " + scene_.model.path), window_(scene_.size, title_base_),
      context_(windowed_context_options(options.scene, window_.get())), cache_(context_),
      swapchain_(context_, parse_present_mode(options.present_mode)),
      renderer_(context_, cache_, swapchain_.format(), sample_count(context_, scene_.samples, 4)),
      gpu_model_(std::make_unique<render::GpuModel>(context_, scene_.model, renderer_.material_layout(),
                                                    scene_.config.shininess)),
      gpu_times_(context_, stats ? &stats->gpu_ms : nullptr),
      panel_gpu_times_(context_, stats ? &stats->panel_gpu_ms : nullptr, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT),
      animator_(scene_.model.rig, scene_.animations),
      panel_(window_.get(), context_, cache_, swapchain_.format()), frame_hooks_end_(frame_hooks_end(options)),
      keys_(timed_keys(options.key_at)) {
    renderer_.set_model(scene_.model, *gpu_model_, scene_.expected_features());
    load_environment();
    for (vk::OwnedSemaphore& semaphore : image_available_)
        semaphore = vk::create_semaphore(context_.device());
    panel_stats_.device = context_.properties.deviceName;
    panel_stats_.driver = context_.driver_info;
    panel_stats_.samples = renderer_.samples();
    if (stats) {
        stats->device = panel_stats_.device;
        stats->driver = panel_stats_.driver;
        stats->samples = panel_stats_.samples;
    }
    state_.time = options.scene.time;
    state_.paused = options.paused;
    state_.panel = options.panel;
    state_.shading = scene_.config.shading;
    state_.debug = scene_.debug;
    state_.shadows = scene_.config.shadows.has_value();
    if (scene_.config.spot)
        state_.flashlight = scene_.config.spot->on;
    bind_input(window_.get(), state_, scene_.config, &panel_);
    std::cerr << VIEWER_CONTROLS_HELP;
}

Viewer::~Viewer() {
    vkDeviceWaitIdle(context_.device()); // frames in flight use the model, depth and semaphores
}

bool Viewer::step() {
    GLFWwindow* window = window_.get();
    if (glfwWindowShouldClose(window))
        return false;
    // Minimised, the wait ends with the event of the restore (or --iconify-at's timer).
    if (drawable_ && (state_.redraw || frames_due_ > 0 || changing()))
        glfwPollEvents();
    else
        wait_for_events();
    run_timed_hooks();
    if (glfwWindowShouldClose(window))
        return false;
    if (std::exchange(state_.redraw, false))
        frames_due_ = state_.panel ? PANEL_SETTLE_FRAMES : 1;
    drawable_ = ensure_swapchain();
    if (!drawable_)
        return true;
    if (state_.reload_requested)
        reload_scene();
    if (!state_.dropped.empty())
        open_dropped();
    if (state_.shader_reload_requested)
        reload_shaders();
    if (state_.animation_steps != 0) {
        animator_.select(scene::step_selection(scene_.model.rig, animator_.selected(), state_.animation_steps));
        state_.animation_steps = 0;
        std::cerr << "animation: " << scene::selection_name(scene_.model.rig, animator_.selected()) << "\n";
    }

    auto now = Clock::now();
    float dt = std::chrono::duration<float>(now - last_step_).count();
    last_step_ = now;
    if (!state_.paused)
        state_.time += dt * state_.time_speed;
    poll_movement(window, state_, dt);
    if (frames_due_ == 0 && !changing())
        return true; // the same picture again: nothing to draw
    build_panel(dt);

    if (!draw_and_present())
        return true; // the next step recreates the swapchain
    if (frames_due_ > 0)
        --frames_due_;
    report_keys();
    apply_test_hooks();
    report_memory(presented_);
    if (options_.frames && presented_ >= *options_.frames)
        return false;
    update_title(dt);
    return true;
}

bool Viewer::changing() const {
    return time_runs() || moving(window_.get(), state_) || presented_ < frame_hooks_end_ || !swapchain_ok_;
}

// Nothing changes the picture: sleeps until a window event, the next timed hook or a stop signal
// (SignalWake). The panel's graphs keep the values of the last frames drawn.
void Viewer::wait_for_events() {
    std::optional<double> deadline;
    auto until = [&deadline](double at) { deadline = std::min(deadline.value_or(at), at); };
    if (restore_at_ >= 0.0)
        until(restore_at_);
    if (first_present_ >= 0.0 && next_key_ < keys_.size())
        until(first_present_ + keys_[next_key_].at);
    if (first_present_ >= 0.0 && options_.quit_after)
        until(first_present_ + *options_.quit_after);
    const bool time_ran = time_runs();
    const Clock::time_point start = Clock::now();
    if (deadline)
        glfwWaitEventsTimeout(std::max(0.0, *deadline - glfwGetTime()));
    else
        glfwWaitEvents();
    // Paused time is nobody's frame: the first frame after it neither moves the fly camera nor
    // advances a clock that Space just released by it. Minimised, time runs on.
    if (!time_ran)
        last_step_ += Clock::now() - start;
}

// The hooks timed from the first present: --key-at and --quit-after, and --iconify-at's restore.
void Viewer::run_timed_hooks() {
    const double now = glfwGetTime();
    if (restore_at_ >= 0.0 && now >= restore_at_) {
        glfwRestoreWindow(window_.get());
        restore_at_ = -1.0;
        state_.redraw = true;
    }
    if (first_present_ < 0.0)
        return;
    for (; next_key_ < keys_.size() && now >= first_present_ + keys_[next_key_].at; ++next_key_) {
        send_key(window_.get(), keys_[next_key_].key);
        keys_sent_.emplace_back(&keys_[next_key_], Clock::now());
    }
    if (options_.quit_after && now >= first_present_ + *options_.quit_after) {
        std::cout << "quit after " << *options_.quit_after << " s: " << presented_ << " frames presented\n";
        glfwSetWindowShouldClose(window_.get(), GLFW_TRUE);
    }
}

// After a present: the frame that first shows the keys --key-at sent, and how long after each.
void Viewer::report_keys() {
    for (auto [key, sent] : keys_sent_) {
        char ms[32];
        std::snprintf(ms, sizeof(ms), "%.1f", std::chrono::duration<double, std::milli>(last_present_ - sent).count());
        std::cout << "key " << key->name << " after " << key->at << " s: frame " << presented_ - 1 << " presented "
                  << ms << " ms later" << std::endl; // a script may be waiting for the line
    }
    keys_sent_.clear();
}

bool Viewer::ensure_swapchain() {
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_.get(), &width, &height);
    if (width == 0 || height == 0 || glfwGetWindowAttrib(window_.get(), GLFW_ICONIFIED))
        return false;
    VkExtent2D size{uint32_t(width), uint32_t(height)};
    if (swapchain_ok_ && size.width == swapchain_.extent().width && size.height == swapchain_.extent().height)
        return true;
    if (!swapchain_.recreate(size))
        return false;
    attachments_ = render::FrameAttachments(context_, swapchain_.extent(), swapchain_.format(), renderer_.samples());
    screenshot_ = render::Readback(context_, swapchain_.extent(), swapchain_.format());
    swapchain_ok_ = true;
    if (options_.scene.verbose)
        std::cerr << "swapchain " << swapchain_.extent().width << "x" << swapchain_.extent().height << "\n";
    return true;
}

// R: reloads the scene file and model; a scene that fails to load leaves the current one.
void Viewer::load_environment() {
    const image::HdrImage& environment = scene_.environment;
    if (!environment.empty())
        renderer_.load_environment(environment.width, environment.height, environment.rgba);
}

void Viewer::reload_scene() {
    state_.reload_requested = false;
    try {
        LoadedScene reloaded = load_scene(scene_options_);
        renderer_.wait_idle();
        gpu_model_.reset();
        scene_ = std::move(reloaded);
        gpu_model_ = std::make_unique<render::GpuModel>(context_, scene_.model, renderer_.material_layout(),
                                                        scene_.config.shininess);
        renderer_.set_model(scene_.model, *gpu_model_, scene_.expected_features());
        load_environment();
        animator_.select(scene_.animations); // the rig it reads is scene_'s, now the reloaded model's
        loaded_config_ = scene_.config;
        bind_input(window_.get(), state_, scene_.config, &panel_);
        panel_stats_.error.clear();
        std::cerr << "reloaded\n";
    } catch (const base::InputError& e) {
        std::cerr << "error: " << e.what() << " (keeping the previous scene)\n";
        panel_stats_.error = std::string("error: ") + e.what();
    }
}

// A file dropped onto the window becomes the model (with the scene file, if any, still applied);
// one that fails to load leaves the current model, its error on stderr and in the panel.
void Viewer::open_dropped() {
    SceneOptions previous = scene_options_;
    scene_options_.model = std::exchange(state_.dropped, std::string());
    std::cerr << "opening " << scene_options_.model << "\n";
    reload_scene();
    if (!panel_stats_.error.empty())
        scene_options_ = previous; // R reloads what is shown, not the file that failed
    else
        glfwSetWindowTitle(window_.get(), (title_base_ = "vkphong - " + scene_.model.path).c_str());
}

// This frame's panel and what it asked for; built only while shown, so a hidden panel costs no
// time per frame.
void Viewer::build_panel(float dt) {
    panel_stats_.add_frame(dt * 1000.0f, gpu_times_.take_latest());
    PanelRequests requests;
    PanelContext context{state_, scene_.config, loaded_config_, scene_.model, panel_stats_, requests, animator_};
    if (options_.panel_edits_at && *options_.panel_edits_at == presented_)
        apply_panel_test_edits(context);
    if (state_.panel) {
        const double started = base::cpu_ms(CLOCK_THREAD_CPUTIME_ID);
        panel_.build(context);
        panel_build_cpu_ms_ = base::cpu_ms(CLOCK_THREAD_CPUTIME_ID) - started;
    }
    if (requests.update_materials)
        update_materials();
    if (requests.save)
        save_scene(*requests.save);
}

// The shininess override lives in the materials' uniform blocks, which frames in flight read.
void Viewer::update_materials() {
    renderer_.wait_idle();
    gpu_model_->set_shininess_override(scene_.config.shininess);
}

// "Save scene": the configuration of the frames drawn now (the panel's edits and the viewer's
// toggles applied, the camera as the user left it), which `render --scene PATH --time T` draws again.
void Viewer::save_scene(const std::string& path) {
    try {
        state_.apply(scene_.config, frame_config_);
        frame_config_.model = scene_.model.path;
        std::string text = scene::write_scene_json(frame_config_, path);
        base::OutputFile file(path);
        file.write({reinterpret_cast<const uint8_t*>(text.data()), text.size()});
        file.commit();
        std::cout << "saved " << path << " (render it with --time " << state_.time << ")\n";
        panel_stats_.error.clear();
    } catch (const base::InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        panel_stats_.error = std::string("error: ") + e.what();
    }
}

// Ctrl+R: recompiles phong.vert and phong.frag; any failure is printed and the running shaders stay.
void Viewer::reload_shaders() {
    state_.shader_reload_requested = false;
    if (options_.shader_dir.empty()) {
        std::cerr << "shader reload needs --shader-dir (e.g. the checkout's shaders_glsl)\n";
        return;
    }
    const std::filesystem::path dir(options_.shader_dir);
    render::ReloadedShaders shaders;
    // The lit pass's and the shadow depth passes' shaders: all compile or none is replaced.
    for (auto [name, spirv] : {std::pair{"phong.vert", &shaders.vertex}, std::pair{"phong.frag", &shaders.fragment},
                               std::pair{"shadow_depth.frag", &shaders.shadow_depth},
                               std::pair{"shadow_distance.frag", &shaders.shadow_distance}}) {
        CompiledShader shader = compile_shader(dir / name);
        if (!shader.ok) {
            std::cerr << shader.log << "shader reload failed; keeping the running shaders\n";
            return;
        }
        *spirv = std::move(shader.spirv);
    }
    try {
        renderer_.reload_shaders(shaders);
        std::cerr << "shaders reloaded from " << options_.shader_dir << "\n";
    } catch (const vk::VulkanError& e) {
        std::cerr << e.what() << "\nshader reload failed; keeping the running shaders\n";
    }
}

bool Viewer::draw_and_present() {
    VkCommandBuffer cmd = renderer_.begin_frame(slot_);
    uint32_t index = 0;
    if (!swapchain_.acquire(image_available_[slot_].get(), index)) {
        VK_CHECK(vkEndCommandBuffer(cmd));
        swapchain_ok_ = false;
        return false;
    }
    gpu_times_.begin(cmd, slot_);
    bool last_frame = options_.frames && presented_ + 1 >= *options_.frames;
    bool capture = state_.screenshot_requested || (last_frame && !options_.screenshot.empty());
    VkExtent2D extent = swapchain_.extent();
    state_.apply(scene_.config, frame_config_);
    scene::FrameState frame = scene::evaluate_frame(frame_config_, float(state_.time),
                                                    float(extent.width) / float(extent.height), state_.debug);
    frame.pose = animator_.at(state_.time);
    render::Target target = attachments_.target(swapchain_.image(index), swapchain_.view(index));
    renderer_.record(cmd, slot_, target, frame, frame_config_.light_cubes);
    if (state_.panel) {
        panel_gpu_times_.begin(cmd, slot_);
        const double started = base::cpu_ms(CLOCK_THREAD_CPUTIME_ID);
        panel_.record(cmd, slot_, target.color_image, target.color_view, extent);
        if (stats_)
            stats_->panel_cpu_ms.push_back(panel_build_cpu_ms_ + base::cpu_ms(CLOCK_THREAD_CPUTIME_ID) - started);
        panel_gpu_times_.end(cmd, slot_);
    }
    VkImageLayout layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    if (capture) {
        screenshot_.record(cmd, target.color_image);
        layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    }
    vk::transition(cmd, target.color_image, VK_IMAGE_ASPECT_COLOR_BIT,
                   {layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE});
    gpu_times_.end(cmd, slot_);
    renderer_.submit(slot_, image_available_[slot_].get(), swapchain_.render_finished(index));
    bool present_ok = swapchain_.present(index);
    const Clock::time_point presented_at = Clock::now();
    if (stats_ && presented_ > 0)
        stats_->frame_ms.push_back(std::chrono::duration<double, std::milli>(presented_at - last_present_).count());
    last_present_ = presented_at;
    if (capture) {
        renderer_.wait_idle();
        std::string path = last_frame && !options_.screenshot.empty()
                               ? options_.screenshot
                               : "vkphong-screenshot-" + std::to_string(presented_) + ".png";
        image::Rgba8Image picture{extent.width, extent.height, {}};
        screenshot_.read(picture.pixels);
        image::write_png(path, picture);
        std::cout << "wrote " << path << "\n";
        if (state_.panel) {
            VkRect2D panel = panel_.rectangle();
            std::cout << "panel rectangle " << panel.offset.x << "," << panel.offset.y << " " << panel.extent.width
                      << "x" << panel.extent.height << "\n";
        }
        state_.screenshot_requested = false;
    }
    if (!present_ok)
        swapchain_ok_ = false;
    if (presented_ == 0)
        first_present_ = glfwGetTime();
    ++presented_;
    slot_ = (slot_ + 1) % gpu::FRAMES_IN_FLIGHT;
    return true;
}

// The automation hooks (--resize-at, --reload-shaders-at, --iconify-at, --cycle-every) due after
// this present.
void Viewer::apply_test_hooks() {
    if (options_.cycle_every && presented_ % *options_.cycle_every == 0) {
        switch (presented_ / *options_.cycle_every % 5) {
        case 0: { // alternately three quarters of --size and --size again
            uint32_t quarters = presented_ / *options_.cycle_every % 10 == 0 ? 3 : 4;
            glfwSetWindowSize(window_.get(), int(std::max(1u, scene_.size.width * quarters / 4)),
                              int(std::max(1u, scene_.size.height * quarters / 4)));
            break;
        }
        case 1:
            glfwIconifyWindow(window_.get());
            restore_at_ = glfwGetTime() + 0.5;
            break;
        case 2:
            state_.reload_requested = true;
            break;
        case 3:
            state_.shader_reload_requested = true;
            break;
        default:
            state_.screenshot_requested = true;
        }
        state_.redraw = true;
    }
    for (const ResizeHook& hook : options_.resize_at) {
        if (hook.frame == presented_)
            glfwSetWindowSize(window_.get(), int(hook.width), int(hook.height));
    }
    for (const PathHook& hook : options_.drop_at) {
        if (hook.frame == presented_) {
            state_.dropped = hook.path;
            state_.redraw = true;
        }
    }
    for (const PathHook& hook : options_.save_scene_at) {
        if (hook.frame == presented_)
            save_scene(hook.path);
    }
    if (options_.reload_shaders_at && *options_.reload_shaders_at == presented_) {
        state_.shader_reload_requested = true;
        state_.redraw = true;
    }
    if (options_.iconify_at && *options_.iconify_at == presented_) {
        glfwIconifyWindow(window_.get());
        restore_at_ = glfwGetTime() + 0.5;
    }
}

void Viewer::update_title(float dt) {
    title_clock_ += dt;
    ++title_frames_;
    if (title_clock_ < 0.5)
        return;
    std::ostringstream title;
    title.precision(1);
    title << std::fixed << title_base_ << " - ";
    const scene::Rig& rig = scene_.model.rig;
    if (!rig.animations.empty()) {
        const std::vector<uint32_t>& playing = animator_.selected();
        const double t = animation_clock(rig, playing, state_.time);
        title << scene::selection_name(rig, playing) << " " << std::setprecision(2) << t << " s - "
              << std::setprecision(1);
    }
    title << title_frames_ / title_clock_ << " fps, " << 1000.0 * title_clock_ / title_frames_ << " ms - G: panel";
    glfwSetWindowTitle(window_.get(), title.str().c_str());
    title_clock_ = 0.0;
    title_frames_ = 0;
}

void Viewer::finish() {
    renderer_.wait_idle();
    gpu_times_.finish(slot_);
    panel_gpu_times_.finish(slot_);
}

} // namespace

int run_viewer(const ViewOptions& options, LoadedScene scene, ViewerStats* stats) {
    {
        Viewer viewer(options, std::move(scene), stats);
        base::DeferStop defer; // from the first frame, SIGINT/SIGTERM close the viewer as Esc does
        while (base::pending_stop_signal() == 0 && viewer.step()) {
        }
        viewer.finish();
        base::throw_if_stopped(); // exit 130/143, after the viewer is gone
    }
    return exit_code_after_validation();
}

} // namespace app
