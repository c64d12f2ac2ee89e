#include "scene/import/model_folder.h"

#include <algorithm>
#include <cerrno>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/input_error.h"

namespace scene::import {

namespace {

// Whether `file` lies in `folder`; both absolute with links resolved.
bool lies_in(const std::filesystem::path& file, const std::filesystem::path& folder) {
    std::filesystem::path inside = file.lexically_relative(folder);
    return !inside.empty() && *inside.begin() != "..";
}

// An open file descriptor, closed when it goes.
class Descriptor {
public:
    explicit Descriptor(int fd) : fd_(fd) {}
    ~Descriptor() {
        if (fd_ >= 0) {
            ::close(fd_);
        }
    }
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    int get() const { return fd_; }
    void take(Descriptor& other) { std::swap(fd_, other.fd_); } // other is left with ours (-1)

private:
    int fd_;
};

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

enum class Opened { ok, cannot_open, outside };

// Opens a regular file for reading; with a non-empty `folder`, the file the descriptor reached must
// lie in it after resolving links. The check is made on the open descriptor, which is then read:
// a link swapped after the check cannot change what is read.
Opened open_inside(const std::filesystem::path& path, const std::filesystem::path& folder, Descriptor& out,
                   uint64_t& size) {
    // O_NONBLOCK: a FIFO named as a texture must not block the open; it is refused below anyway.
    Descriptor file(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK));
    struct stat status {};
    if (file.get() < 0 || ::fstat(file.get(), &status) != 0 || !S_ISREG(status.st_mode)) {
        return Opened::cannot_open;
    }
    if (!folder.empty()) {
        std::error_code ec;
        std::filesystem::path resolved_folder = std::filesystem::canonical(folder, ec);
        std::optional<std::filesystem::path> resolved = descriptor_path(file.get(), path);
        if (ec || !resolved) {
            return Opened::cannot_open;
        }
        if (!lies_in(*resolved, resolved_folder)) {
            return Opened::outside;
        }
    }
    size = uint64_t(status.st_size);
    out.take(file);
    return Opened::ok;
}

bool read_exactly(int fd, uint8_t* data, uint64_t size) {
    while (size > 0) {
        ssize_t got = ::read(fd, data, size_t(std::min<uint64_t>(size, 1u << 30)));
        if (got < 0 && errno == EINTR) {
            continue;
        }
        if (got <= 0) {
            return false;
        }
        data += got;
        size -= uint64_t(got);
    }
    return true;
}

// The whole file at `path`, with the opened file checked to lie in `folder` (empty: anywhere); nullopt
// when it cannot be opened or is not a regular file. Throws when it holds more than max_bytes.
std::optional<std::vector<uint8_t>> read_inside(const Context& ctx, const std::string& where,
                                                const std::filesystem::path& path, uint64_t max_bytes,
                                                const std::filesystem::path& folder) {
    Descriptor file(-1);
    uint64_t size = 0;
    Opened opened = open_inside(path, folder, file, size);
    if (opened == Opened::outside) {
        ctx.fail(where, outside_folder_message(path.filename().string()));
    }
    if (opened != Opened::ok) {
        return std::nullopt;
    }
    if (size > max_bytes) {
        ctx.fail(where, "'" + path.filename().string() + "' is " + std::to_string(size) +
                            " bytes, over the limit of " + std::to_string(max_bytes));
    }
    std::vector<uint8_t> bytes(size);
    if (!read_exactly(file.get(), bytes.data(), size)) {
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
    Descriptor file(-1);
    uint64_t size = 0;
    Opened opened = open_inside(path, contained_in_, file, size);
    if (opened == Opened::outside) {
        err = outside_folder_message(path.filename().string());
        return false;
    }
    out.assign(length, 0);
    if (opened != Opened::ok || size < length || !read_exactly(file.get(), out.data(), length)) {
        err = "read failed";
        return false;
    }
    return true;
}

std::string outside_folder_message(const std::string& name) {
    return "'" + name + "' points outside the model's folder (allow with --allow-external-uris)";
}

} // namespace scene::import
