#include "scene/import/obj/scan.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>

#include "scene/model.h"

namespace scene::obj {

namespace {

// Lines as tinyobjloader's safeGetline splits them: at "\n", "\r" or "\r\n"; it then reads each
// line as a C string, so a NUL byte ends the line's content.
class Lines {
public:
    explicit Lines(std::string_view text) : text_(text) {}

    bool next(std::string_view& line) {
        if (pos_ >= text_.size()) {
            return false;
        }
        // One pass per character: string_view::find_first_of calls memchr on the set per character.
        size_t end = pos_;
        size_t nul = std::string_view::npos;
        for (; end < text_.size() && text_[end] != '\n' && text_[end] != '\r'; ++end) {
            nul = text_[end] == '\0' && nul == std::string_view::npos ? end : nul;
        }
        line = text_.substr(pos_, std::min(end, nul) - pos_);
        pos_ = end + (end + 1 < text_.size() && text_[end] == '\r' && text_[end + 1] == '\n' ? 2 : 1);
        ++number_;
        return true;
    }
    uint64_t number() const { return number_; }

private:
    std::string_view text_;
    size_t pos_ = 0;
    uint64_t number_ = 0;
};

// The space- and tab-separated words of a line (tinyobjloader's IS_SPACE), into `out`, which is
// reused from line to line so that a scan does not allocate per line.
void split_words(std::string_view line, std::vector<std::string_view>& out) {
    out.clear();
    size_t i = 0;
    while (i < line.size()) {
        i = line.find_first_not_of(" \t", i);
        if (i == std::string_view::npos) {
            break;
        }
        size_t end = line.find_first_of(" \t", i);
        end = end == std::string_view::npos ? line.size() : end;
        out.push_back(line.substr(i, end - i));
        i = end;
    }
}

std::string quoted(std::string_view word) {
    constexpr size_t MAX_SHOWN = 40; // a message stays one readable line
    return "'" + std::string(word.substr(0, MAX_SHOWN)) + (word.size() > MAX_SHOWN ? "...'" : "'");
}

// A decimal number that a float holds (tinyobjloader stores floats); "nan", "inf" and values past
// FLT_MAX are refused.
bool is_float(std::string_view word) {
    if (word.starts_with('+')) {
        word.remove_prefix(1);
    }
    double value = 0;
    auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    return ec == std::errc() && end == word.data() + word.size() && std::isfinite(value) &&
           std::abs(value) <= double(std::numeric_limits<float>::max());
}

class LineChecker {
public:
    LineChecker(const import::Context& ctx, const Lines& lines) : ctx_(ctx), lines_(lines) {}

    [[noreturn]] void fail(const std::string& problem) const {
        ctx_.fail("line " + std::to_string(lines_.number()), problem);
    }

    // words[first..] hold at least `required` numbers; the first `checked` of them must be finite.
    void numbers(const std::vector<std::string_view>& w, size_t required, size_t checked) const {
        if (w.size() < 1 + required) {
            fail(std::string(w[0]) + " needs " + std::to_string(required) + " numbers, has " +
                 std::to_string(w.size() - 1));
        }
        for (size_t i = 1; i < w.size() && i <= checked; ++i) {
            if (!is_float(w[i])) {
                fail(std::string(w[0]) + ": " + quoted(w[i]) + " is not a finite number");
            }
        }
    }

private:
    const import::Context& ctx_;
    const Lines& lines_;
};

struct Counts {
    uint64_t positions = 0;
    uint64_t texcoords = 0;
    uint64_t normals = 0;
};

Counts count_vertices(std::string_view text) {
    Counts counts;
    Lines lines(text);
    std::string_view line;
    std::vector<std::string_view> w;
    while (lines.next(line)) {
        split_words(line, w);
        if (!w.empty()) {
            counts.positions += w[0] == "v" ? 1 : 0;
            counts.texcoords += w[0] == "vt" ? 1 : 0;
            counts.normals += w[0] == "vn" ? 1 : 0;
        }
    }
    return counts;
}

// One index of a corner: 1..total, or -1..-above (relative to the ones defined so far).
void check_index(const LineChecker& check, std::string_view text, std::string_view corner, const char* kind,
                 uint64_t above, uint64_t total) {
    int64_t index = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), index);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
        check.fail(quoted(corner) + " is not a vertex reference (v, v/vt, v//vn or v/vt/vn)");
    }
    if (index == 0) {
        check.fail(quoted(corner) + ": OBJ indices start at 1 (0 is not an index)");
    }
    if (index > 0 && uint64_t(index) > total) {
        check.fail(quoted(corner) + ": " + kind + " " + std::to_string(index) + " does not exist (the file has " +
                   std::to_string(total) + ")");
    }
    if (index < 0 && uint64_t(-(index + 1)) + 1 > above) {
        check.fail(quoted(corner) + ": " + kind + " " + std::to_string(index) + " reaches before the first (" +
                   std::to_string(above) + " defined above this line)");
    }
}

void check_corner(const LineChecker& check, std::string_view corner, const Counts& above, const Counts& total) {
    std::string_view parts[3];
    size_t count = 0;
    size_t start = 0;
    while (true) {
        size_t slash = corner.find('/', start);
        if (count == 3) {
            check.fail(quoted(corner) + " is not a vertex reference (v, v/vt, v//vn or v/vt/vn)");
        }
        parts[count++] = corner.substr(start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
        if (slash == std::string_view::npos) {
            break;
        }
        start = slash + 1;
    }
    check_index(check, parts[0], corner, "vertex", above.positions, total.positions);
    // Only the texture index of v//vn may be empty.
    if (count >= 2 && !(count == 3 && parts[1].empty())) {
        check_index(check, parts[1], corner, "texture coordinate", above.texcoords, total.texcoords);
    }
    if (count == 3) {
        check_index(check, parts[2], corner, "normal", above.normals, total.normals);
    }
}

// An upper estimate of the bytes tinyobjloader and the loader hold per item: tinyobjloader's
// arrays and per-face records, and per triangle three index records plus, at worst, three
// vertices of our own with their indices.
constexpr uint64_t BYTES_PER_POSITION = 12;
constexpr uint64_t BYTES_PER_TEXCOORD = 8;
constexpr uint64_t BYTES_PER_NORMAL = 12;
constexpr uint64_t BYTES_PER_FACE = 64;
constexpr uint64_t BYTES_PER_CORNER = 12;
constexpr uint64_t BYTES_PER_TRIANGLE = 3 * 12 + 12 + 3 * (sizeof(Vertex) + 4);
constexpr uint64_t BYTES_PER_MATERIAL = 4096; // tinyobjloader's material_t with its strings, and ours
// tinyobjloader's `t` (tag) extension: each statement allocates the int/real/string counts it
// declares, up to 8192 of each, whatever the line holds, and every shape (`o`, `g`) ends with a
// copy of all the tags above it.
constexpr int64_t MAX_TAG_VALUES = 8192;
constexpr uint64_t BYTES_PER_TAG_VALUE = 4 + 4 + 32;

// The bytes a `t NAME INTS/REALS/STRINGS` statement makes tinyobjloader allocate.
uint64_t tag_bytes(const LineChecker& check, const std::vector<std::string_view>& w) {
    uint64_t values = 0;
    const std::string_view written = w.size() > 2 ? w[2] : std::string_view();
    std::string_view sizes = written;
    for (size_t part = 0; !sizes.empty() && part < 3; ++part) {
        std::string_view text = sizes.substr(0, sizes.find('/'));
        int32_t count = 0;
        auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), count);
        if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
            check.fail("t needs its sizes as INTS/REALS/STRINGS, got " + quoted(written));
        }
        values += uint64_t(std::clamp<int64_t>(count, 0, MAX_TAG_VALUES));
        sizes = text.size() < sizes.size() ? sizes.substr(text.size() + 1) : std::string_view();
    }
    return 64 + values * BYTES_PER_TAG_VALUE;
}

// Calls statement(words, check) for each line of `text` that has a word, the statement's keyword
// first; `check` reports problems at that line's number.
template <class Statement> void for_each_statement(const import::Context& ctx, std::string_view text,
                                                   Statement&& statement) {
    Lines lines(text);
    LineChecker check(ctx, lines);
    std::string_view line;
    std::vector<std::string_view> w;
    while (lines.next(line)) {
        split_words(line, w);
        if (!w.empty()) {
            statement(w, check);
        }
    }
}

} // namespace

ObjSummary scan_obj(const import::Context& ctx, std::string_view text, const LoadLimits& limits) {
    const Counts total = count_vertices(text);
    Counts above;
    ObjSummary summary;
    uint64_t bytes = 0;
    uint64_t tags = 0; // bytes of the tags so far, which each later shape copies
    for_each_statement(ctx, text, [&](const std::vector<std::string_view>& w, const LineChecker& check) {
        std::string_view key = w[0];
        if (key == "v") {
            check.numbers(w, 3, 3);
            ++above.positions;
            bytes += BYTES_PER_POSITION;
        } else if (key == "vt") {
            check.numbers(w, 1, 2);
            ++above.texcoords;
            bytes += BYTES_PER_TEXCOORD;
        } else if (key == "vn") {
            check.numbers(w, 3, 3);
            ++above.normals;
            bytes += BYTES_PER_NORMAL;
        } else if (key == "f" || key == "l" || key == "p") {
            size_t corners = w.size() - 1;
            if (key == "f" && (corners < 3 || corners > MAX_FACE_CORNERS)) {
                check.fail("a face needs 3 to " + std::to_string(MAX_FACE_CORNERS) + " corners, this one has " +
                           std::to_string(corners));
            }
            for (size_t i = 1; i < w.size(); ++i) {
                check_corner(check, w[i], above, total);
            }
            summary.lines_or_points |= key != "f";
            summary.faces += key == "f" ? 1 : 0;
            bytes += BYTES_PER_FACE + corners * BYTES_PER_CORNER + (key == "f" ? (corners - 2) * BYTES_PER_TRIANGLE : 0);
        } else if (key == "s") {
            int32_t group = 0;
            std::string_view arg = w.size() > 1 ? w[1] : std::string_view();
            auto [end, ec] = std::from_chars(arg.data(), arg.data() + arg.size(), group);
            bool number = !arg.empty() && ec == std::errc() && end == arg.data() + arg.size() && group >= 0;
            if (w.size() != 2 || !(arg == "off" || number)) {
                check.fail("s needs 'off' or a smoothing group number");
            }
            summary.smoothing_statements = true;
        } else if (key == "t") {
            uint64_t tags_before = tags;
            tags += tag_bytes(check, w);
            bytes += tags - tags_before;
        } else if (key == "o" || key == "g") {
            bytes += tags;
        }
        // The last shape's copy of the tags is made at the end of the file: counted on every line.
        if (bytes + tags > limits.max_total_bytes) {
            check.fail("the model needs more than the limit of " + std::to_string(limits.max_total_bytes) +
                       " bytes by here");
        }
    });
    return summary;
}

std::vector<MtlStatements> scan_mtl(const import::Context& ctx, std::string_view text,
                                    const LoadLimits& limits) {
    // tinyobjloader keeps a material per `newmtl` and, when there is none, the unnamed one that
    // statements before any `newmtl` describe.
    std::vector<MtlStatements> out(1);
    bool named = false;
    for_each_statement(ctx, text, [&](const std::vector<std::string_view>& w, const LineChecker& check) {
        std::string_view key = w[0];
        if (key == "newmtl" && w.size() > 1) {
            if (named) {
                out.emplace_back();
                if (out.size() * BYTES_PER_MATERIAL > limits.max_total_bytes) {
                    check.fail("the materials need more than the limit of " +
                               std::to_string(limits.max_total_bytes) + " bytes by here");
                }
            } else {
                out[0] = {};
            }
            named = true;
        } else if (key == "Ka" || key == "Kd" || key == "Ks" || key == "Ke") {
            check.numbers(w, 3, 3); // tinyobjloader reads "Kd r" as (r, 0, 0), not grey
            out.back().kd |= key == "Kd";
            out.back().ks |= key == "Ks";
            out.back().ke |= key == "Ke";
        } else if (key == "Ns" || key == "Ni" || key == "d" || key == "Tr") {
            check.numbers(w, 1, 1);
            out.back().ns |= key == "Ns";
        }
    });
    return out;
}

} // namespace scene::obj
