// The sRGB transfer function (IEC 61966-2-1) both ways, on values in [0, 1].
#pragma once
#include <cmath>

namespace base {

inline double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

inline double linear_to_srgb(double l) { return l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055; }

} // namespace base
