// The man page and the bash completion, written from the same CLI11 definitions as --help, so that
// neither can name an option that --help does not, or miss one. The build runs
// `vkphong --print-man-page` and `vkphong --print-bash-completion` to make the installed files.
#pragma once
#include <string>

#include "app/cli_fwd.h"

namespace app {

// roff for man(7): every subcommand with its options by group, defaults and allowed values,
// the exit codes, the environment and the files an installed vkphong reads.
std::string man_page(const CLI::App& root, const std::string& version);

// A bash script defining and registering `_vkphong`: subcommand names, each subcommand's options,
// the values of options that take one of a set (--shading phong|blinn), nothing for numbers, and
// file names for paths and positional arguments.
std::string bash_completion(const CLI::App& root);

} // namespace app
