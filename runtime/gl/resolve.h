// From what glReadPixels returns to what draw() returns: flip to top-down rows, drop alpha, and average
// each k×k block of samples. Pure CPU code; the CPU rasterizer can reuse it to resolve the same way.
#pragma once

#include <span>
#include <vector>

namespace lobe::gl {

// `rgba` holds (width·k) × (height·k) RGBA floats, row 0 = bottom (GL order). Returns width × height RGB,
// row 0 = top. Each output value is the sum of its k×k samples in row-major order (top sample row first,
// left to right) as float, times 1/(k·k) (exact for k = 1, 2, 4).
std::vector<float> resolve_rgba(std::span<const float> rgba, int width, int height, int k);

} // namespace lobe::gl
