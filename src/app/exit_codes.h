// Exit codes of the command-line contract (docs/command-line.md, Exit codes).
#pragma once

namespace app {

constexpr int EXIT_OK = 0;
constexpr int EXIT_IMAGES_DIFFER = 1; // diff only
constexpr int EXIT_BAD_INPUT = 2;
constexpr int EXIT_VALIDATION = 3;
constexpr int EXIT_VULKAN = 4;
// Plus the signal number: 130 for SIGINT, 143 for SIGTERM, as a shell reports a command it killed.
constexpr int EXIT_STOPPED_BY_SIGNAL = 128;

} // namespace app
