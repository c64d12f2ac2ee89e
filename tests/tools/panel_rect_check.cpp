// panel_rect_check WITH.png WITHOUT.png X Y W H: the viewer's screenshot with the panel differs from
// the one without it only inside the panel's rectangle, and inside it on at least a tenth of the
// pixels (the panel was drawn), and the colour most of its pixels have is its opaque background
// (ImGui's dark style, bytes 15,15,15, within 1: cleared, not shaded, and the scene does not show
// through). Exit 0 when all hold; otherwise 1 with what failed.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>

#include "image/image_file.h"

int main(int argc, char** argv) {
    if (argc != 7) {
        std::fprintf(stderr, "usage: panel_rect_check WITH.png WITHOUT.png X Y W H\n");
        return 2;
    }
    try {
        const image::Rgba8Image with = image::read_png(argv[1]);
        const image::Rgba8Image without = image::read_png(argv[2]);
        const long x0 = std::atol(argv[3]), y0 = std::atol(argv[4]);
        const long x1 = x0 + std::atol(argv[5]), y1 = y0 + std::atol(argv[6]);
        if (with.width != without.width || with.height != without.height) {
            std::fprintf(stderr, "sizes differ\n");
            return 1;
        }
        size_t inside = 0, inside_changed = 0, outside_changed = 0;
        std::map<uint32_t, size_t> inside_colours;
        for (long y = 0; y < long(with.height); ++y) {
            for (long x = 0; x < long(with.width); ++x) {
                const size_t at = (size_t(y) * with.width + size_t(x)) * 4;
                bool changed = false;
                for (int c = 0; c < 3; ++c)
                    changed = changed || with.pixels[at + c] != without.pixels[at + c];
                bool in = x >= x0 && x < x1 && y >= y0 && y < y1;
                inside += in;
                if (in)
                    ++inside_colours[uint32_t(with.pixels[at]) << 16 | uint32_t(with.pixels[at + 1]) << 8 |
                                     with.pixels[at + 2]];
                (in ? inside_changed : outside_changed) += changed;
            }
        }
        std::printf("panel %zu pixels, %zu changed; %zu changed outside it\n", inside, inside_changed, outside_changed);
        if (outside_changed != 0 || inside == 0 || inside_changed * 10 < inside) {
            std::fprintf(stderr, "FAIL: the panel must change only its rectangle, and at least 10%% of it\n");
            return 1;
        }
        const auto most = std::max_element(inside_colours.begin(), inside_colours.end(),
                                           [](const auto& a, const auto& b) { return a.second < b.second; });
        const int r = int(most->first >> 16), g = int(most->first >> 8 & 0xFF), b = int(most->first & 0xFF);
        std::printf("most of the panel (%zu pixels) is %d,%d,%d\n", most->second, r, g, b);
        if (std::abs(r - 15) > 1 || std::abs(g - 15) > 1 || std::abs(b - 15) > 1 || most->second * 3 < inside) {
            std::fprintf(stderr, "FAIL: the panel's background must be opaque 15,15,15 (within 1) on a third of it\n");
            return 1;
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    }
}
