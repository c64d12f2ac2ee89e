#include "app/cli_docs.h"

#include <cctype>
#include <map>
#include <sstream>
#include <vector>

#include <CLI/CLI.hpp>

namespace app {
namespace {

// The variables a user may set, as docs/command-line.md's Environment table names them; a test
// checks that the two lists agree.
struct EnvironmentVariable {
    const char* names;
    const char* effect;
};
constexpr EnvironmentVariable ENVIRONMENT[] = {
    {"VKPHONG_VALIDATION", "1 turns on --validation for render, view and bench."},
    {"JOB_COMPLETION_INDEX, VKPHONG_SHARD_COUNT",
     "a Kubernetes Indexed Job's shard for batch and render without --shard."},
    {"SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN, SLURM_ARRAY_TASK_COUNT, SLURM_ARRAY_TASK_STEP",
     "a Slurm job array's shard, the same way."},
    {"XDG_CACHE_HOME", "the Vulkan pipeline cache lives in $XDG_CACHE_HOME/vkphong/ (else ~/.cache/vkphong/)."},
    {"VKPHONG_MEMORY_REPORT", "1: render and view print each frame's resident and peak memory on stderr."},
    {"XDG_RUNTIME_DIR", "not read by vkphong, but the Vulkan loader and Mesa expect a private folder here."},
    {"GLIBC_TUNABLES, MALLOC_ARENA_MAX",
     "never set by vkphong; an arena count given here replaces its default of one. "
     "GLIBC_TUNABLES=glibc.malloc.hugetlb=1 puts the whole heap on huge pages, which shortens start-up."},
    {"DISPLAY, WAYLAND_DISPLAY", "the display view and bench --window open their window on."},
    {"VK_ICD_FILENAMES, VK_LAYER_PATH", "the Vulkan loader's usual variables apply."},
};

std::vector<const CLI::App*> subcommands(const CLI::App& root) {
    return root.get_subcommands([](const CLI::App*) { return true; });
}

// Options shown by --help: a hidden option has an empty group.
std::vector<const CLI::Option*> visible_options(const CLI::App& command) {
    return command.get_options([](const CLI::Option* option) { return !option->get_group().empty(); });
}

// The values of an option limited to a set, as CLI11 writes its type: "TEXT:{phong,blinn,pbr}",
// "UINT:{1,2,4,8}", or a transformer's "TEXT:{on->1,off->0}"; empty for any other option.
std::vector<std::string> allowed_values(const CLI::Option& option) {
    const std::string type = option.get_type_name();
    const size_t open = type.find('{');
    const size_t close = type.find('}', open);
    if (open == std::string::npos || close == std::string::npos)
        return {};
    std::vector<std::string> values;
    std::stringstream list(type.substr(open + 1, close - open - 1));
    for (std::string value; std::getline(list, value, ',');)
        values.push_back(value.substr(0, value.find("->")));
    return values;
}

// A value that is a number or a WxH-style word, where completing a file name would only mislead.
bool takes_number(const CLI::Option& option) {
    const std::string type = option.get_type_name();
    return type.rfind("UINT", 0) == 0 || type.rfind("INT", 0) == 0 || type.rfind("FLOAT", 0) == 0 ||
           type.rfind("NUMBER", 0) == 0;
}

// A positional argument as synopses write it: "MODEL", "JOBS".
std::string positional_name(const CLI::Option& option) {
    std::string name = option.get_name(true);
    for (char& c : name)
        c = char(std::toupper(static_cast<unsigned char>(c)));
    return name;
}

std::vector<std::string> option_names(const CLI::Option& option) {
    std::vector<std::string> names;
    for (const std::string& name : option.get_snames())
        names.push_back("-" + name);
    for (const std::string& name : option.get_lnames())
        names.push_back("--" + name);
    return names;
}

// Text for roff: backslashes and hyphens escaped, and a line that would start with a control
// character ('.' or ') made plain.
std::string roff(const std::string& text) {
    std::string out;
    bool line_start = true;
    for (char c : text) {
        if (line_start && (c == '.' || c == '\''))
            out += "\\&";
        if (c == '\\')
            out += "\\e";
        else if (c == '-')
            out += "\\-";
        else
            out += c;
        line_start = c == '\n';
    }
    return out;
}

void write_option(std::ostringstream& out, const CLI::Option& option) {
    out << ".TP\n";
    if (option.get_positional()) {
        out << "\\fI" << roff(positional_name(option)) << "\\fR";
    } else {
        const std::vector<std::string> names = option_names(option);
        for (size_t i = 0; i < names.size(); ++i)
            out << (i ? ", " : "") << "\\fB" << roff(names[i]) << "\\fR";
    }
    if (option.get_expected_min() > 0 || option.get_positional())
        out << " \\fI" << roff(option.get_type_name()) << "\\fR";
    out << "\n" << roff(option.get_description()) << "\n";
}

void write_command(std::ostringstream& out, const CLI::App& command) {
    out << ".SS \"vkphong " << roff(command.get_name()) << "\"\n" << roff(command.get_description()) << "\n";
    // Options in their --help groups, in the order they were added.
    std::vector<std::string> groups;
    std::map<std::string, std::vector<const CLI::Option*>> by_group;
    for (const CLI::Option* option : visible_options(command)) {
        const std::string group = option->get_positional() ? "Positionals" : option->get_group();
        if (!by_group.count(group))
            groups.push_back(group);
        by_group[group].push_back(option);
    }
    for (const std::string& group : groups) {
        out << ".PP\n\\fI" << roff(group) << ":\\fR\n";
        for (const CLI::Option* option : by_group[group])
            write_option(out, *option);
    }
    if (!command.get_footer().empty())
        out << ".PP\n.nf\n" << roff(command.get_footer()) << "\n.fi\n";
}

// The root description is the one-line summary, then "Exit codes: ..." on its own line.
std::pair<std::string, std::string> summary_and_exit_codes(const CLI::App& root) {
    const std::string description = root.get_description();
    const size_t newline = description.find('\n');
    if (newline == std::string::npos)
        return {description, ""};
    return {description.substr(0, newline), description.substr(newline + 1)};
}

} // namespace

std::string man_page(const CLI::App& root, const std::string& version) {
    const auto [summary, exit_codes] = summary_and_exit_codes(root);
    std::ostringstream out;
    out << ".TH VKPHONG 1 \"\" \"" << roff(version) << "\" \"User Commands\"\n";
    out << ".SH NAME\nvkphong \\- " << roff(summary.substr(summary.find(": ") + 2)) << "\n";
    out << ".SH SYNOPSIS\n";
    for (const CLI::App* command : subcommands(root)) {
        out << ".B vkphong " << roff(command->get_name()) << "\n[\\fIoptions\\fR]";
        for (const CLI::Option* option : visible_options(*command))
            if (option->get_positional())
                out << " " << (option->get_required() ? "" : "[") << "\\fI" << roff(positional_name(*option))
                    << "\\fR" << (option->get_required() ? "" : "]");
        out << "\n.br\n";
    }
    out << ".B vkphong\n\\-\\-help | \\-\\-version [\\-v]\n";
    out << ".SH DESCRIPTION\n" << roff(summary) << "\n.PP\n"
        << "Every command takes \\fB\\-h\\fR, \\fB\\-\\-help\\fR. The full reference, with the scene and batch file "
           "formats, is in /usr/share/doc/vkphong/ (docs/ in the source).\n";
    out << ".SH COMMANDS\n";
    for (const CLI::App* command : subcommands(root))
        write_command(out, *command);
    out << ".SH EXIT STATUS\n" << roff(exit_codes) << "\n";
    out << ".SH ENVIRONMENT\n";
    for (const EnvironmentVariable& variable : ENVIRONMENT)
        out << ".TP\n\\fB" << roff(variable.names) << "\\fR\n" << roff(variable.effect) << "\n";
    out << ".SH FILES\n.TP\n\\fI../share/vkphong/assets/\\fR\n"
        << "beside the executable's folder: the built-in default scene (glTF model and scene file).\n";
    out << ".SH SEE ALSO\n\\fBvulkaninfo\\fR(1)\n";
    return out.str();
}

std::string bash_completion(const CLI::App& root) {
    std::ostringstream out;
    out << "# bash completion for vkphong, written by `vkphong --print-bash-completion`.\n"
        << "_vkphong() {\n"
        << "    local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]} command= word\n"
        << "    for word in \"${COMP_WORDS[@]:1:COMP_CWORD-1}\"; do\n"
        << "        case $word in";
    std::string command_names;
    for (const CLI::App* command : subcommands(root))
        command_names += (command_names.empty() ? "" : " ") + command->get_name();
    std::string alternatives = command_names;
    for (char& c : alternatives)
        c = c == ' ' ? '|' : c;
    out << " " << alternatives << ") command=$word; break ;; esac\n"
        << "    done\n"
        << "    case $command in\n"
        << "    '') COMPREPLY=($(compgen -W '" << command_names << " --help --version' -- \"$cur\")) ;;\n";
    for (const CLI::App* command : subcommands(root)) {
        std::string flags;
        std::map<std::string, std::vector<std::string>> values; // option names -> allowed values
        std::string numbers;
        for (const CLI::Option* option : visible_options(*command)) {
            if (option->get_positional())
                continue;
            std::string names;
            for (const std::string& name : option_names(*option)) {
                flags += " " + name;
                names += (names.empty() ? "" : "|") + name;
            }
            if (option->get_expected_min() == 0)
                continue; // a flag: the word after it is not its value
            if (std::vector<std::string> allowed = allowed_values(*option); !allowed.empty())
                values[names] = allowed;
            else if (takes_number(*option))
                numbers += (numbers.empty() ? "" : "|") + names;
        }
        out << "    " << command->get_name() << ")\n        case $prev in\n";
        for (const auto& [names, allowed] : values) {
            out << "        " << names << ") COMPREPLY=($(compgen -W '";
            for (size_t i = 0; i < allowed.size(); ++i)
                out << (i ? " " : "") << allowed[i];
            out << "' -- \"$cur\")); return ;;\n";
        }
        if (!numbers.empty())
            out << "        " << numbers << ") COMPREPLY=(); return ;;\n";
        out << "        esac\n"
            << "        if [[ $cur == -* ]]; then COMPREPLY=($(compgen -W '" << flags.substr(1) << "' -- \"$cur\"))\n"
            << "        else COMPREPLY=($(compgen -f -- \"$cur\")); fi ;;\n";
    }
    out << "    esac\n}\ncomplete -o filenames -o bashdefault -F _vkphong vkphong\n";
    return out.str();
}

} // namespace app
