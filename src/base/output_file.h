// Writing a file the user named, by what the path is when writing starts (docs/command-line.md,
// "Output files"): a regular file, a new path or a link to a regular file is replaced atomically
// (a temporary file beside the real file, then a rename), so a failed run never leaves a partial
// file; a character device or a FIFO is written in place and never renamed over; a directory, a
// block device, a socket, a dangling link and a read-only file are refused.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "base/stop_signal.h"

namespace base {

class OutputFile {
public:
    // Opens the path for writing (waiting for a FIFO's reader); throws InputError
    // "PATH: cannot write file (reason)", or Stopped when SIGINT/SIGTERM comes while it waits.
    explicit OutputFile(std::filesystem::path path);
    // Without commit(): closes and removes the temporary file, if any; a device or FIFO keeps what
    // it was given.
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    // Buffered; the first error is kept and reported by commit(), later writes are dropped.
    void write(std::span<const uint8_t> bytes);
    // Flushes and closes; an atomic file is renamed onto its target. Throws InputError naming the
    // first write error (ENOSPC, EPIPE, ...), or Stopped (see above).
    void commit();

private:
    void open_in_place(bool fifo);
    void open_temporary(unsigned replaced_mode); // 0: a new file, default permissions
    void flush();
    [[noreturn]] void fail(const std::string& reason) const;

    std::filesystem::path path_;      // as the user named it, for messages
    std::filesystem::path target_;    // atomic: the real file the rename replaces
    std::filesystem::path temporary_; // atomic: the file written; empty when writing in place
    int fd_ = -1;
    int error_ = 0; // the first write error (errno)
    std::vector<uint8_t> buffer_;
    FileBeingWritten writing_; // no signal ends the process while the file is half written
};

} // namespace base
