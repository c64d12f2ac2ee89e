// CLI11's App, declared for the headers that only take one by reference: <CLI/CLI.hpp> costs about
// 5 s of compile time in every file that includes it, so only the files that define options do.
#pragma once

namespace CLI {
class App;
} // namespace CLI
