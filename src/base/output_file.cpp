#include "base/output_file.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>
#include <utility>

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/input_error.h"

namespace base {
namespace {

constexpr size_t BUFFER_SIZE = 64 * 1024;
constexpr int WAIT_MS = 20; // how often a wait for a FIFO's reader looks for SIGINT/SIGTERM

std::string kind_refused(mode_t mode) {
    switch (mode & S_IFMT) {
    case S_IFDIR:
        return "it is a directory";
    case S_IFBLK:
        return "it is a block device; vkphong does not write images onto disks";
    case S_IFSOCK:
        return "it is a socket";
    default:
        return "it is not a file vkphong can write";
    }
}

} // namespace

OutputFile::OutputFile(std::filesystem::path path) : path_(std::move(path)) {
    buffer_.reserve(BUFFER_SIZE);
    struct stat status {};
    if (::lstat(path_.c_str(), &status) != 0) {
        if (errno != ENOENT)
            fail(std::strerror(errno));
        target_ = path_; // a new file
    } else {
        if (S_ISLNK(status.st_mode) && ::stat(path_.c_str(), &status) != 0) {
            if (errno != ENOENT)
                fail(std::strerror(errno));
            std::error_code ignored;
            fail("it is a symbolic link to '" + std::filesystem::read_symlink(path_, ignored).string() +
                 "', which does not exist");
        }
        if (S_ISCHR(status.st_mode) || S_ISFIFO(status.st_mode)) {
            open_in_place(S_ISFIFO(status.st_mode));
            return;
        }
        if (!S_ISREG(status.st_mode))
            fail(kind_refused(status.st_mode));
        // Root may write any file; a file without write permission is still left alone.
        if ((status.st_mode & 0222) == 0 || ::access(path_.c_str(), W_OK) != 0)
            fail("the file is read-only");
        std::error_code error;
        target_ = std::filesystem::canonical(path_, error); // a link keeps linking to the new file
        if (error)
            fail(error.message());
    }
    open_temporary(status.st_mode & 07777);
}

void OutputFile::open_in_place(bool fifo) {
    // Non-blocking, so waiting for a reader and for a full pipe to drain can watch for a signal.
    for (;;) {
        fd_ = ::open(path_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
        if (fd_ >= 0)
            return;
        if (fifo && errno == ENXIO) { // no process has the FIFO open for reading yet
            throw_if_stopped(" while waiting for a reader of " + path_.string());
            ::poll(nullptr, 0, WAIT_MS);
        } else if (errno != EINTR) {
            fail(std::strerror(errno));
        }
    }
}

void OutputFile::open_temporary(unsigned replaced_mode) {
    // Beside the real file, so the rename stays on one file system and is atomic.
    const std::string stem = target_.string() + ".tmp-" + std::to_string(::getpid());
    for (int attempt = 0; fd_ < 0; ++attempt) {
        std::filesystem::path candidate = attempt == 0 ? stem : stem + "-" + std::to_string(attempt);
        fd_ = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd_ >= 0) {
            temporary_ = std::move(candidate);
        } else if (errno != EEXIST || attempt == 99) { // EEXIST: left by a killed run with our pid
            fail(std::strerror(errno));
        }
    }
    if (replaced_mode != 0)
        ::fchmod(fd_, replaced_mode); // the replaced file's permissions; best effort
}

OutputFile::~OutputFile() {
    if (fd_ >= 0)
        ::close(fd_);
    if (!temporary_.empty())
        ::unlink(temporary_.c_str());
}

void OutputFile::write(std::span<const uint8_t> bytes) {
    while (!bytes.empty() && error_ == 0) {
        size_t take = std::min(bytes.size(), BUFFER_SIZE - buffer_.size());
        buffer_.insert(buffer_.end(), bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(take));
        bytes = bytes.subspan(take);
        if (buffer_.size() == BUFFER_SIZE)
            flush();
    }
}

void OutputFile::flush() {
    const uint8_t* data = buffer_.data();
    size_t left = buffer_.size();
    while (left > 0 && error_ == 0) {
        ssize_t written = ::write(fd_, data, left);
        if (written > 0) {
            data += written;
            left -= size_t(written);
        } else if (written < 0 && errno == EAGAIN) { // a full pipe: wait for the reader
            throw_if_stopped(" while writing " + path_.string());
            pollfd wait{fd_, POLLOUT, 0};
            ::poll(&wait, 1, WAIT_MS);
        } else if (written < 0 && errno != EINTR) {
            error_ = errno;
        } else if (written == 0) {
            error_ = EIO;
        }
    }
    buffer_.clear();
}

void OutputFile::commit() {
    flush();
    if (error_ != 0)
        fail(std::strerror(error_));
    int fd = std::exchange(fd_, -1);
    if (::close(fd) != 0 && errno != EINTR)
        fail(std::strerror(errno));
    if (!temporary_.empty()) {
        if (::rename(temporary_.c_str(), target_.c_str()) != 0)
            fail(std::strerror(errno));
        temporary_.clear();
    }
}

void OutputFile::fail(const std::string& reason) const {
    throw InputError(path_.string() + ": cannot write file (" + reason + ")");
}

} // namespace base
