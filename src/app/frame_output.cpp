#include "app/frame_output.h"

#include <cctype>
#include <iostream>

#include <fcntl.h>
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
    // Checked before any work: /dev/stdout of a closed descriptor 1 would only be a dangling link.
    if (is_stream() && ::fcntl(STDOUT_FILENO, F_GETFD) == -1)
        throw base::InputError(option + " -: standard output is closed");
    if (frames_ == 1 || is_stream())
        return;
    // One pass over the pattern (its length is the user's): literal text with %% for a percent
    // sign, and exactly one %d, %Nd or %0Nd with N at most two digits.
    bool converted = false;
    bool valid = true;
    std::string* text = &prefix_;
    for (size_t i = 0; i < output_.size() && valid; ++i) {
        if (output_[i] != '%') {
            *text += output_[i];
            continue;
        }
        if (i + 1 < output_.size() && output_[i + 1] == '%') {
            *text += '%';
            ++i;
            continue;
        }
        size_t j = i + 1;
        zero_pad_ = j < output_.size() && output_[j] == '0';
        j += zero_pad_ ? 1 : 0;
        const size_t digits_start = j;
        while (j < output_.size() && j - digits_start < 2 && std::isdigit(static_cast<unsigned char>(output_[j])))
            width_ = width_ * 10 + size_t(output_[j++] - '0');
        valid = j < output_.size() && output_[j] == 'd' && !converted;
        converted = true;
        text = &suffix_;
        i = j;
    }
    if (!valid || !converted)
        throw base::InputError(option + ": with --frames " + std::to_string(frames_) +
                               " the path needs one %d-style frame number, e.g. out_%04d.png");
}

std::string FrameOutput::path(uint32_t index) const {
    if (frames_ == 1)
        return output_;
    const std::string number = std::to_string(index);
    const std::string padding(width_ > number.size() ? width_ - number.size() : 0, zero_pad_ ? '0' : ' ');
    return prefix_ + padding + number + suffix_;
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
