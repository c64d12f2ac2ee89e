// Line-by-line checks of OBJ and MTL text before tinyobjloader parses it. tinyobjloader reads
// indices with atoi (undefined on overflow), turns "nan" into 0, only warns about indices out of
// range and allocates as it goes; these scans refuse all of that with the file and line first.
#pragma once
#include <cstdint>
#include <string_view>
#include <vector>

#include "scene/import/context.h"
#include "scene/import/load_options.h"

namespace scene::obj {

// Ear clipping is quadratic in a face's corners; real models' n-gons stay far below this.
constexpr uint32_t MAX_FACE_CORNERS = 1024;

struct ObjSummary {
    uint64_t faces = 0;
    bool smoothing_statements = false; // some `s` line: faces follow their groups (else all smooth)
    bool lines_or_points = false;      // `l` or `p` statements, which are not drawn
};

// Checks every statement tinyobjloader acts on: v, vt and vn numbers are finite floats; f, l and p
// corners are v, v/vt, v//vn or v/vt/vn with each index in range (negative: relative to the ones
// above); a face has 3 to MAX_FACE_CORNERS corners; `s` is off or a number. Fails with
// "FILE: line N: problem", also at the line where what the model will need first exceeds
// limits.max_total_bytes (tinyobjloader's `t` tags included, whose sizes it allocates as given).
ObjSummary scan_obj(const import::Context& ctx, std::string_view text, const LoadLimits& limits);

// What an MTL material states itself; tinyobjloader leaves an absent colour at 0.
struct MtlStatements {
    bool kd = false;
    bool ks = false;
    bool ke = false;
    bool ns = false;
};

// One entry per material tinyobjloader will make from this file, in its order, after checking that
// the numbers of Ka, Kd, Ks, Ke, Ns, Ni, d and Tr are finite floats ("FILE: line N: problem") and
// that the materials fit limits.max_total_bytes.
std::vector<MtlStatements> scan_mtl(const import::Context& ctx, std::string_view text,
                                    const LoadLimits& limits);

} // namespace scene::obj
