#include "base/input_file.h"

#include <algorithm>
#include <cerrno>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace base {

std::optional<InputFile> InputFile::open(const std::filesystem::path& path) {
    // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below anyway.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
    if (fd < 0)
        return std::nullopt;
    struct stat status {};
    if (::fstat(fd, &status) != 0 || !S_ISREG(status.st_mode)) {
        ::close(fd);
        return std::nullopt;
    }
    return InputFile(fd, uint64_t(status.st_size));
}

InputFile::~InputFile() {
    if (fd_ >= 0)
        ::close(fd_);
}

InputFile::InputFile(InputFile&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), size_(other.size_) {}

InputFile& InputFile::operator=(InputFile&& other) noexcept {
    std::swap(fd_, other.fd_);
    std::swap(size_, other.size_);
    return *this;
}

bool InputFile::read_exactly(uint8_t* data, uint64_t bytes) const {
    while (bytes > 0) {
        const ssize_t got = ::read(fd_, data, size_t(std::min<uint64_t>(bytes, 1u << 30)));
        if (got < 0 && errno == EINTR)
            continue;
        if (got <= 0)
            return false;
        data += got;
        bytes -= uint64_t(got);
    }
    return true;
}

bool InputFile::read_all(std::vector<uint8_t>& out) const {
    out.resize(size_t(size_));
    return read_exactly(out.data(), size_);
}

} // namespace base
