// Placeholder until the bench subcommand lands.
#include "app/commands.h"

namespace app {

void register_bench_command(CLI::App& root, CommandAction& selected) {
    CLI::App* command = root.add_subcommand("bench", "not yet implemented");
    command->callback([&selected] { selected = [] { return 2; }; });
}

} // namespace app
