// `vkphong view`: the windowed viewer (GLFW + swapchain), sharing the renderer with `render`.
#include <array>
#include <chrono>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "app/commands.h"
#include "app/scene_options.h"
#include "app/shader_compiler.h"
#include "app/viewer.h"
#include "app/viewer_input.h"
#include "base/input_error.h"
#include "image/image_file.h"
#include "render/gpu_model.h"
#include "render/readback.h"
#include "render/renderer.h"
#include "vk/check.h"
#include "vk/gpu_timer.h"
#include "vk/pipeline.h"
#include "vk/swapchain.h"

namespace app {
namespace {

VkPresentModeKHR parse_present_mode(const std::string& name) {
    if (name == "mailbox")
        return VK_PRESENT_MODE_MAILBOX_KHR;
    if (name == "immediate")
        return VK_PRESENT_MODE_IMMEDIATE_KHR;
    return VK_PRESENT_MODE_FIFO_KHR;
}

struct GlfwSession {
    GlfwSession() {
        if (!glfwInit())
            throw vk::VulkanError(
                "vkphong view needs a display (set DISPLAY or WAYLAND_DISPLAY, or run under "
                "xvfb-run); use 'vkphong render' for headless output",
                VK_ERROR_INITIALIZATION_FAILED);
    }
    ~GlfwSession() { glfwTerminate(); }
};

// Ctrl+R: recompiles phong.vert and phong.frag; any failure is printed and the running shaders stay.
void reload_shaders(render::Renderer& renderer, const std::string& shader_dir) {
    if (shader_dir.empty()) {
        std::cerr << "shader reload needs --shader-dir (e.g. the checkout's shaders_glsl)\n";
        return;
    }
    CompiledShader vertex = compile_shader(std::filesystem::path(shader_dir) / "phong.vert");
    CompiledShader fragment = compile_shader(std::filesystem::path(shader_dir) / "phong.frag");
    for (const CompiledShader* shader : {&vertex, &fragment}) {
        if (!shader->ok) {
            std::cerr << shader->log << "shader reload failed; keeping the running shaders\n";
            return;
        }
    }
    try {
        renderer.reload_lit_shaders(std::move(vertex.spirv), std::move(fragment.spirv));
        std::cerr << "shaders reloaded from " << shader_dir << "\n";
    } catch (const vk::VulkanError& e) {
        std::cerr << e.what() << "\nshader reload failed; keeping the running shaders\n";
    }
}

// Writes a captured frame (after its fence) as PNG.
void save_capture(const render::Readback& capture, const std::string& path) {
    image::Rgba8Image picture{capture.extent().width, capture.extent().height, {}};
    capture.read(picture.pixels);
    image::write_png(path, picture);
    std::cout << "wrote " << path << "\n";
}

// The windowed bench's GPU time per frame: a timestamp pair per frame slot, read when the slot
// comes round again (its fence has signalled), and for the frames still in flight at the end.
class FrameGpuTimes {
public:
    FrameGpuTimes(const vk::Context& context, ViewerStats* stats) : stats_(stats) {
        if (stats)
            timer_.emplace(context, gpu::FRAMES_IN_FLIGHT);
    }
    // After the slot's fence: collects its previous frame, then starts timing this one.
    void begin(VkCommandBuffer cmd, uint32_t slot) {
        if (!timer_)
            return;
        collect(slot);
        timer_->begin(cmd, slot);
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
        if (std::optional<double> ms = timer_->ms(slot))
            stats_->gpu_ms.push_back(*ms);
    }

    ViewerStats* stats_;
    std::optional<vk::GpuTimer> timer_;
    std::array<bool, gpu::FRAMES_IN_FLIGHT> timed_{};
};

// The automation hooks (--resize-at, --reload-shaders-at, --iconify-at) due after `presented`.
void apply_test_hooks(const ViewOptions& options, uint32_t presented, GLFWwindow* window, ViewerState& state,
                      double& restore_at) {
    for (const std::string& hook : options.resize_at) {
        uint32_t at = 0, w = 0, h = 0;
        if (std::sscanf(hook.c_str(), "%u:%ux%u", &at, &w, &h) == 3 && at == presented)
            glfwSetWindowSize(window, int(w), int(h));
    }
    if (options.reload_shaders_at && *options.reload_shaders_at == presented)
        state.shader_reload_requested = true;
    if (options.iconify_at && *options.iconify_at == presented) {
        glfwIconifyWindow(window);
        restore_at = glfwGetTime() + 0.5;
    }
}

} // namespace

int run_viewer(const ViewOptions& options, ViewerStats* stats) {
    LoadedScene scene = load_scene(options.scene);
    GlfwSession glfw;
    if (!glfwVulkanSupported())
        throw vk::VulkanError("GLFW found no Vulkan loader: apt-get install libvulkan1 mesa-vulkan-drivers",
                              VK_ERROR_INITIALIZATION_FAILED);
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    std::string title_base = "vkphong - " + scene.model.path;
    GLFWwindow* window =
        glfwCreateWindow(int(scene.size.width), int(scene.size.height), title_base.c_str(), nullptr, nullptr);
    if (!window)
        throw vk::VulkanError("could not create a window", VK_ERROR_INITIALIZATION_FAILED);

    {
        vk::ContextOptions context_opts = context_options(options.scene);
        uint32_t extension_count = 0;
        const char** extensions = glfwGetRequiredInstanceExtensions(&extension_count);
        context_opts.instance_extensions.assign(extensions, extensions + extension_count);
        context_opts.need_swapchain = true;
        context_opts.create_surface = [window](VkInstance instance) {
            VkSurfaceKHR surface = VK_NULL_HANDLE;
            return glfwCreateWindowSurface(instance, window, nullptr, &surface) == VK_SUCCESS
                       ? surface
                       : VK_NULL_HANDLE;
        };
        vk::Context context(context_opts);
        if (stats) {
            stats->device = context.properties.deviceName;
            stats->driver = context.driver_info;
        }
        vk::PipelineCache cache(context);
        vk::Swapchain swapchain(context, parse_present_mode(options.present_mode));
        render::Renderer renderer(context, cache, swapchain.format());
        auto gpu_model = std::make_unique<render::GpuModel>(context, scene.model, renderer.material_layout(),
                                                            scene.config.shininess);
        renderer.set_model(scene.model, *gpu_model, scene.expected_features());

        ViewerState state;
        state.time = options.scene.time;
        state.paused = options.paused;
        state.shading = scene.config.shading;
        state.debug = scene.debug;
        if (scene.config.spot)
            state.flashlight = scene.config.spot->on;
        bind_input(window, state, scene.config);
        std::cerr << VIEWER_CONTROLS_HELP;

        std::array<vk::OwnedSemaphore, gpu::FRAMES_IN_FLIGHT> image_available;
        for (vk::OwnedSemaphore& semaphore : image_available)
            semaphore = vk::create_semaphore(context.device());
        vk::Image depth;
        render::Readback screenshot;      // the copy of a captured frame
        scene::SceneConfig frame_config; // reused every frame
        bool swapchain_ok = false;
        uint32_t presented = 0, slot = 0;
        auto last = std::chrono::steady_clock::now();
        std::chrono::steady_clock::time_point last_present;
        FrameGpuTimes gpu_times(context, stats);
        double restore_at = -1.0, title_clock = 0.0;
        uint32_t title_frames = 0;

        while (!glfwWindowShouldClose(window)) {
            glfwPollEvents();
            if (restore_at >= 0.0 && glfwGetTime() >= restore_at) {
                glfwRestoreWindow(window);
                restore_at = -1.0;
            }
            int fb_width = 0, fb_height = 0;
            glfwGetFramebufferSize(window, &fb_width, &fb_height);
            if (fb_width == 0 || fb_height == 0 || glfwGetWindowAttrib(window, GLFW_ICONIFIED)) {
                glfwWaitEventsTimeout(0.05); // minimised: sleep, don't spin
                continue;
            }
            VkExtent2D fb{uint32_t(fb_width), uint32_t(fb_height)};
            if (!swapchain_ok || fb.width != swapchain.extent().width ||
                fb.height != swapchain.extent().height) {
                if (!swapchain.recreate(fb))
                    continue;
                depth = vk::Image(context, {swapchain.extent(), render::Renderer::DEPTH_FORMAT,
                                            VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                            VK_IMAGE_ASPECT_DEPTH_BIT, 1});
                screenshot = render::Readback(context, swapchain.extent(), swapchain.format());
                swapchain_ok = true;
                if (options.scene.verbose)
                    std::cerr << "swapchain " << swapchain.extent().width << "x" << swapchain.extent().height
                              << "\n";
            }
            if (state.reload_requested) {
                state.reload_requested = false;
                try {
                    LoadedScene reloaded = load_scene(options.scene);
                    renderer.wait_idle();
                    gpu_model.reset();
                    scene = std::move(reloaded);
                    gpu_model = std::make_unique<render::GpuModel>(
                        context, scene.model, renderer.material_layout(), scene.config.shininess);
                    renderer.set_model(scene.model, *gpu_model, scene.expected_features());
                    bind_input(window, state, scene.config);
                    std::cerr << "reloaded\n";
                } catch (const base::InputError& e) {
                    std::cerr << "error: " << e.what() << " (keeping the previous scene)\n";
                }
            }

            if (state.shader_reload_requested) {
                state.shader_reload_requested = false;
                reload_shaders(renderer, options.shader_dir);
            }

            auto now = std::chrono::steady_clock::now();
            float dt = std::chrono::duration<float>(now - last).count();
            last = now;
            if (!state.paused)
                state.time += dt;
            poll_movement(window, state, dt);

            VkCommandBuffer cmd = renderer.begin_frame(slot);
            uint32_t index = 0;
            if (!swapchain.acquire(image_available[slot].get(), index)) {
                VK_CHECK(vkEndCommandBuffer(cmd));
                swapchain_ok = false;
                continue;
            }
            gpu_times.begin(cmd, slot);
            bool last_frame = options.frames && presented + 1 >= *options.frames;
            bool capture = (state.screenshot_requested || (last_frame && !options.screenshot.empty())) &&
                           swapchain.extent().width > 0;
            VkExtent2D extent = swapchain.extent();
            state.apply(scene.config, frame_config);
            scene::FrameState frame = scene::evaluate_frame(
                frame_config, float(state.time), float(extent.width) / float(extent.height), state.debug);
            render::Target target{swapchain.image(index), swapchain.view(index), depth.handle(), depth.view(),
                                  extent};
            renderer.record(cmd, slot, target, frame, frame_config.light_cubes);
            VkImageLayout layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
            if (capture) {
                screenshot.record(cmd, target.color_image);
                layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
            }
            vk::transition(cmd, target.color_image, VK_IMAGE_ASPECT_COLOR_BIT,
                           {layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                            VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_NONE,
                            VK_ACCESS_2_NONE});
            gpu_times.end(cmd, slot);
            renderer.submit(slot, image_available[slot].get(), swapchain.render_finished(index));
            bool present_ok = swapchain.present(index);
            if (capture) {
                renderer.wait_idle();
                std::string path = last_frame && !options.screenshot.empty()
                                       ? options.screenshot
                                       : "vkphong-screenshot-" + std::to_string(presented) + ".png";
                save_capture(screenshot, path);
                state.screenshot_requested = false;
            }
            if (stats) {
                auto presented_at = std::chrono::steady_clock::now();
                if (presented > 0)
                    stats->frame_ms.push_back(
                        std::chrono::duration<double, std::milli>(presented_at - last_present).count());
                last_present = presented_at;
            }
            if (!present_ok)
                swapchain_ok = false;
            ++presented;
            slot = (slot + 1) % gpu::FRAMES_IN_FLIGHT;

            apply_test_hooks(options, presented, window, state, restore_at);
            if (last_frame)
                break;

            title_clock += dt;
            ++title_frames;
            if (title_clock >= 0.5) {
                std::ostringstream title;
                title.precision(1);
                title << std::fixed << title_base << " - " << title_frames / title_clock << " fps, "
                      << 1000.0 * title_clock / title_frames << " ms";
                glfwSetWindowTitle(window, title.str().c_str());
                title_clock = 0.0;
                title_frames = 0;
            }
        }
        renderer.wait_idle();
        gpu_times.finish(slot);
    }
    glfwDestroyWindow(window);
    return exit_code_after_validation();
}

void register_view_command(CLI::App& root, CommandAction& selected) {
    auto options = std::make_shared<ViewOptions>();
    CLI::App* command =
        root.add_subcommand("view", "windowed viewer (GLFW); 'vkphong view --help' lists the controls");
    command->footer(VIEWER_CONTROLS_HELP);
    add_scene_options(*command, options->scene, false);
    command->add_option("--present-mode", options->present_mode, "fifo (default) | mailbox | immediate")
        ->check(CLI::IsMember({"fifo", "mailbox", "immediate"}));
    command->add_option("--frames", options->frames, "quit after N presented frames")
        ->check(CLI::Range(1u, 100000000u));
    command->add_option("--screenshot", options->screenshot,
                        "save the last presented frame (with --frames) as PNG");
    command
        ->add_option("--shader-dir", options->shader_dir,
                     "GLSL sources that Ctrl+R recompiles (shaders_glsl/)")
        ->check(CLI::ExistingDirectory);
    command
        ->add_option("--resize-at", options->resize_at,
                     "test hook FRAME:WxH: resize the window after that frame")
        ->check(CLI::Validator(
            [](std::string& text) {
                uint32_t at = 0, w = 0, h = 0;
                char extra = 0;
                return std::sscanf(text.c_str(), "%u:%ux%u%c", &at, &w, &h, &extra) == 3 && w > 0 && h > 0
                           ? std::string()
                           : std::string("expected FRAME:WxH, e.g. 3:800x600");
            },
            "FRAME:WxH"));
    command->add_option("--reload-shaders-at", options->reload_shaders_at,
                        "test hook: Ctrl+R after that frame");
    command->add_option("--iconify-at", options->iconify_at,
                        "test hook: minimise after that frame, restore 0.5 s later");
    command->callback([&selected, options, command] {
        options->paused = command->count("--time") > 0; // --time freezes time; Space releases it
        selected = [options] { return run_viewer(*options); };
    });
}

} // namespace app
