#include "scene/import/model_folder.h"

#include <algorithm>
#include <utility>

#include <sys/stat.h>

#include "base/input_error.h"
#include "base/input_file.h"

namespace scene::import {

namespace {

// Whether `file` lies in `folder`; both absolute with links resolved.
bool lies_in(const std::filesystem::path& file, const std::filesystem::path& folder) {
    std::filesystem::path inside = file.lexically_relative(folder);
    return !inside.empty() && *inside.begin() != "..";
}

// Where the open file is, links resolved: the kernel's answer (/proc/self/fd), or without /proc the
// path's resolution now, taken only if it still names the descriptor's file.
std::optional<std::filesystem::path> descriptor_path(int fd, const std::filesystem::path& opened) {
    std::error_code ec;
    std::filesystem::path path = std::filesystem::read_symlink("/proc/self/fd/" + std::to_string(fd), ec);
    if (!ec) {
        return path;
    }
    path = std::filesystem::canonical(opened, ec);
    struct stat by_path {};
    struct stat by_fd {};
    if (ec || ::stat(path.c_str(), &by_path) != 0 || ::fstat(fd, &by_fd) != 0 ||
        by_path.st_dev != by_fd.st_dev || by_path.st_ino != by_fd.st_ino) {
        return std::nullopt;
    }
    return path;
}

// The file at `path` (base::InputFile's rule: a regular file, opened without blocking); with a
// non-empty `folder`, it must lie in it after resolving links. The check is made on the open
// descriptor, which is then read: a link swapped after the check cannot change what is read.
enum class Opened { ok, cannot_open, outside };
Opened open_inside(const std::filesystem::path& path, const std::filesystem::path& folder,
                   std::optional<base::InputFile>& out) {
    out = base::InputFile::open(path);
    if (!out) {
        return Opened::cannot_open;
    }
    if (!folder.empty()) {
        std::error_code ec;
        std::filesystem::path resolved_folder = std::filesystem::canonical(folder, ec);
        std::optional<std::filesystem::path> resolved = descriptor_path(out->descriptor(), path);
        if (ec || !resolved) {
            return Opened::cannot_open;
        }
        if (!lies_in(*resolved, resolved_folder)) {
            return Opened::outside;
        }
    }
    return Opened::ok;
}

// The whole file at `path`, with the opened file checked to lie in `folder` (empty: anywhere); nullopt
// when it cannot be opened or is not a regular file. Throws when it holds more than max_bytes.
std::optional<std::vector<uint8_t>> read_inside(const Context& ctx, const std::string& where,
                                                const std::filesystem::path& path, uint64_t max_bytes,
                                                const std::filesystem::path& folder) {
    std::optional<base::InputFile> file;
    Opened opened = open_inside(path, folder, file);
    if (opened == Opened::outside) {
        ctx.fail(where, outside_folder_message(path.filename().string()));
    }
    if (opened != Opened::ok) {
        return std::nullopt;
    }
    if (file->size() > max_bytes) {
        ctx.fail(where, "'" + path.filename().string() + "' is " + std::to_string(file->size()) +
                            " bytes, over the limit of " + std::to_string(max_bytes));
    }
    std::vector<uint8_t> bytes;
    if (!file->read_all(bytes)) {
        return std::nullopt;
    }
    return bytes;
}

} // namespace

ModelFile open_model_file(const std::filesystem::path& path, uint64_t max_bytes) {
    ModelFile model;
    model.ctx.file_name = path.filename().string();
    std::optional<std::vector<uint8_t>> bytes = read_inside(model.ctx, "file", path, max_bytes, {});
    if (!bytes) {
        throw base::InputError(model.ctx.file_name + ": cannot open the file");
    }
    model.bytes = std::move(*bytes);
    return model;
}

ModelFolder::ModelFolder(std::filesystem::path dir, bool allow_external)
    : dir_(std::move(dir)), contained_in_(allow_external ? std::filesystem::path() : dir_),
      allow_external_(allow_external) {}

ModelFolder ModelFolder::of(const std::filesystem::path& model_file, bool allow_external) {
    std::filesystem::path dir = model_file.parent_path();
    return ModelFolder(dir.empty() ? std::filesystem::path(".") : dir, allow_external);
}

std::optional<std::filesystem::path> ModelFolder::resolve(const std::string& decoded) const {
    std::filesystem::path relative(decoded);
    if (relative.is_absolute() || relative.has_root_name()) {
        if (allow_external_) {
            return relative.lexically_normal();
        }
        return std::nullopt;
    }
    std::filesystem::path joined = (dir_ / relative).lexically_normal();
    // Compare lexically normalised paths: ".." components that climb out of the folder show up
    // as a leading ".." in the relative form.
    std::filesystem::path inside = joined.lexically_relative(dir_.lexically_normal());
    bool escapes = inside.empty() || *inside.begin() == "..";
    if (allow_external_) {
        return joined;
    }
    // And after resolving links, so a link in the folder cannot lead out of it (read checks
    // again on the open file). A path that does not exist resolves as far as it does.
    std::error_code file_error;
    std::error_code folder_error;
    std::filesystem::path resolved = std::filesystem::weakly_canonical(joined, file_error);
    std::filesystem::path resolved_folder = std::filesystem::weakly_canonical(dir_, folder_error);
    if (escapes || (!file_error && !folder_error && !lies_in(resolved, resolved_folder))) {
        return std::nullopt;
    }
    return joined;
}

std::optional<std::vector<uint8_t>> ModelFolder::read(const Context& ctx, const std::string& where,
                                                      const std::filesystem::path& path,
                                                      uint64_t max_bytes) const {
    return read_inside(ctx, where, path, max_bytes, contained_in_);
}

bool ModelFolder::read_prefix(const std::filesystem::path& path, uint64_t length,
                              std::vector<unsigned char>& out, std::string& err) const {
    std::optional<base::InputFile> file;
    Opened opened = open_inside(path, contained_in_, file);
    if (opened == Opened::outside) {
        err = outside_folder_message(path.filename().string());
        return false;
    }
    out.assign(length, 0);
    if (opened != Opened::ok || file->size() < length || !file->read_exactly(out.data(), length)) {
        err = "read failed";
        return false;
    }
    return true;
}

std::string outside_folder_message(const std::string& name) {
    return "'" + name + "' points outside the model's folder (allow with --allow-external-uris)";
}

} // namespace scene::import
