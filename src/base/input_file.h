// base::InputFile: the one rule by which vkphong opens a file it reads (a model, a scene, a job
// file, an image, anything they name): a regular file, opened without blocking, so that a FIFO, a
// device, a socket or a folder is refused at once instead of waited on or read without end.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace base {

class InputFile {
public:
    // nullopt when `path` cannot be opened or is not a regular file.
    static std::optional<InputFile> open(const std::filesystem::path& path);
    ~InputFile();
    InputFile(InputFile&& other) noexcept;
    InputFile& operator=(InputFile&& other) noexcept;
    InputFile(const InputFile&) = delete;

    int descriptor() const { return fd_; }
    uint64_t size() const { return size_; } // as the file's status gave it at the open
    // The next `bytes` bytes into `data`; false when the file ends or fails first.
    bool read_exactly(uint8_t* data, uint64_t bytes) const;
    // The whole file (size() bytes) into `out`; false when it cannot be read in full.
    bool read_all(std::vector<uint8_t>& out) const;

private:
    InputFile(int fd, uint64_t size) : fd_(fd), size_(size) {}
    int fd_;
    uint64_t size_;
};

} // namespace base
