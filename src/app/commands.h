// The subcommands. Each registers its options on the root CLI11 app; when it is the one chosen,
// its parse callback stores the action to run in `selected`, which main() calls after parsing.
#pragma once
#include <functional>

#include <CLI/CLI.hpp>

namespace app {

using CommandAction = std::function<int()>; // returns the process exit code

void register_render_command(CLI::App& root, CommandAction& selected);
void register_view_command(CLI::App& root, CommandAction& selected);
void register_bench_command(CLI::App& root, CommandAction& selected);
void register_info_command(CLI::App& root, CommandAction& selected);
void register_diff_command(CLI::App& root, CommandAction& selected);
void register_batch_command(CLI::App& root, CommandAction& selected);

} // namespace app
