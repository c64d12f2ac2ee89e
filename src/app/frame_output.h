// Where `render` and `batch` put the frames of a sequence: PNG files (one path, or a printf-style
// %d pattern when there are several frames), or with "-" one raw RGBA stream on stdout (for
// ffmpeg -f rawvideo -pixel_format rgba).
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "base/output_file.h"
#include "image/image_file.h"

namespace app {

class FrameOutput {
public:
    // Checks the pattern before any work: with frames > 1 a path needs exactly one %d-style
    // conversion. Throws base::InputError naming `option` (e.g. "--output").
    FrameOutput(std::string output, uint32_t frames, std::string option);

    bool is_stream() const { return output_ == "-"; }
    // The file of frame `index` (the frame's number in the whole sequence).
    std::string path(uint32_t index) const;
    // Writes frame `index`; for files, prints "wrote PATH" when `announce` (on stderr when PATH is
    // our stdout, so a PNG piped there stays clean).
    void write(uint32_t index, const image::Rgba8Image& frame, bool announce);
    // Completes the stream (a no-op for files).
    void finish();

private:
    std::string output_;
    uint32_t frames_;
    // A sequence's pattern, parsed: the text around its one conversion and the conversion's width.
    std::string prefix_;
    std::string suffix_;
    size_t width_ = 0;
    bool zero_pad_ = false;
    std::optional<base::OutputFile> stream_;
};

} // namespace app
