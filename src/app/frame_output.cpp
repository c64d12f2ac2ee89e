#include "app/frame_output.h"

#include <cstdio>
#include <iostream>
#include <regex>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include "base/input_error.h"

namespace app {
namespace {

// Whether `path` is the file our stdout is (-o /dev/stdout).
bool is_standard_output(const std::string& path) {
    struct stat file {};
    struct stat out {};
    return ::stat(path.c_str(), &file) == 0 && ::fstat(STDOUT_FILENO, &out) == 0 && file.st_dev == out.st_dev &&
           file.st_ino == out.st_ino;
}

} // namespace

FrameOutput::FrameOutput(std::string output, uint32_t frames, std::string option)
    : output_(std::move(output)), frames_(frames) {
    static const std::regex one_conversion("([^%]|%%)*%0?[0-9]{0,2}d([^%]|%%)*");
    if (frames_ > 1 && !is_stream() && !std::regex_match(output_, one_conversion))
        throw base::InputError(option + ": with --frames " + std::to_string(frames_) +
                               " the path needs one %d-style frame number, e.g. out_%04d.png");
}

std::string FrameOutput::path(uint32_t index) const {
    if (frames_ == 1)
        return output_;
    std::vector<char> buffer(output_.size() + 32);
    std::snprintf(buffer.data(), buffer.size(), output_.c_str(), index);
    return buffer.data();
}

void FrameOutput::write(uint32_t index, const image::Rgba8Image& frame, bool announce) {
    if (is_stream()) {
        if (!stream_)
            stream_.emplace("/dev/stdout"); // a pipe or device is written in place (output_file.h)
        stream_->write(frame.pixels);
        return;
    }
    const std::string file = path(index);
    image::write_png(file, frame);
    if (announce)
        (is_standard_output(file) ? std::cerr : std::cout) << "wrote " << file << "\n";
}

void FrameOutput::finish() {
    if (stream_)
        stream_->commit();
}

} // namespace app
