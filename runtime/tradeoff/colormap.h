// The viridis colour map (perceptually uniform, monotonic lightness; van der Walt and Smith, matplotlib 1.5).
#pragma once

#include <array>

namespace lobe::tradeoff {

// sRGB-encoded colour in [0, 1]^3 for t in [0, 1] (clamped; NaN -> 0): linear interpolation between 17
// control points, entries round(255 i / 16) of matplotlib's 256-entry _viridis_data table.
std::array<double, 3> viridis(double t);

} // namespace lobe::tradeoff
