// What `vkphong --version` says: the version and the git revision the binary was built from, and
// with -v what it runs with, for bug reports.
#pragma once
#include <string>

namespace app {

// "vkphong 0.1.0 (git 0123456789ab)"; "-dirty" follows a revision built with uncommitted changes,
// "unknown" stands for one built outside a git checkout.
std::string version_line();

// The Vulkan loader's version, the devices found and the one a command would use with its driver,
// and the glslang built in for shader reload. A missing loader or device is reported, not thrown.
std::string runtime_versions();

} // namespace app
