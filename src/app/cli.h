// The vkphong command line: parses argv, runs the chosen subcommand, maps errors to exit codes.
#pragma once

namespace app {

int run(int argc, const char* const* argv);

} // namespace app
