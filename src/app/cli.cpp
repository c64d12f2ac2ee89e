#include "app/cli.h"

#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <string_view>

#include "app/cli_docs.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/scene_options.h"
#include "app/version.h"
#include "base/input_error.h"
#include "base/stop_signal.h"
#include "vk/check.h"

namespace app {

int run(int argc, const char* const* argv) {
    CLI::App root{"vkphong: a Vulkan port of a LearnOpenGL-style Phong renderer for glTF 2.0 models.\n"
                  "Exit codes: 0 ok, 1 images differ (diff), 2 bad input, 3 validation errors, "
                  "4 no usable Vulkan device or a Vulkan failure, 130/143 stopped by SIGINT/SIGTERM.",
                  "vkphong"};
    root.set_version_flag("--version", version_line(),
                          "Print the version and git revision and exit; with -v also the Vulkan loader, "
                          "device, driver and glslang versions");
    root.require_subcommand(1);
    CommandAction selected;
    register_render_command(root, selected);
    register_view_command(root, selected);
    register_bench_command(root, selected);
    register_info_command(root, selected);
    register_diff_command(root, selected);
    register_batch_command(root, selected);

    // Whole command lines of their own, answered before parsing: CLI11's --version would stop at
    // "--version" and never see the -v after it, and the printers are for the build, not --help.
    const std::string_view first = argc > 1 ? argv[1] : "";
    const std::string_view second = argc == 3 ? argv[2] : "";
    if (first == "--version" && (second == "-v" || second == "--verbose")) {
        std::cout << version_line() << "\n" << runtime_versions();
        return 0;
    }
    if (argc == 2 && first == "--print-man-page") {
        std::cout << man_page(root, version_line());
        return 0;
    }
    if (argc == 2 && first == "--print-bash-completion") {
        std::cout << bash_completion(root);
        return 0;
    }

    try {
        root.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) // --help, --version
            return root.exit(e);
        std::cerr << "error: " << e.what() << " (see vkphong --help)\n";
        return EXIT_BAD_INPUT;
    }
    base::install_signal_handlers();
    // Every failure becomes one "error:" line and a documented exit code (docs/command-line.md).
    try {
        return selected();
    } catch (const base::Stopped& e) {
        std::cerr << "error: " << e.what() << "\n";
        report_validation_messages(); // as for exit code 4: the stop does not hide them
        return EXIT_STOPPED_BY_SIGNAL + e.signal();
    } catch (const base::InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return EXIT_BAD_INPUT;
    } catch (const std::filesystem::filesystem_error& e) {
        std::cerr << "error: " << e.what() << "\n"; // a path that cannot be read or written
        return EXIT_BAD_INPUT;
    } catch (const vk::VulkanError& e) {
        std::cerr << "error: " << e.what() << "\n";
        // The validation layer's messages often explain the failure: still say there were some.
        report_validation_messages();
        return EXIT_VULKAN;
    } catch (const std::bad_alloc&) {
        std::cerr << "error: out of memory\n";
        return EXIT_VULKAN;
    } catch (const std::exception& e) {
        std::cerr << "error: internal error: " << e.what() << "\n";
        return EXIT_VULKAN;
    } catch (...) {
        std::cerr << "error: internal error: unknown exception\n";
        return EXIT_VULKAN;
    }
}

} // namespace app
