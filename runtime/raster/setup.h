// Triangle setup: perspective divide, viewport transform, 8-bit sub-pixel snapping, facing, culling,
// integer edge functions with the fill rule, bounding box.
#pragma once

#include "runtime/raster/clip.h"
#include "runtime/raster/raster.h"

#include <cstdint>

namespace lobe::raster::detail {

inline constexpr int kSubpixelBits = 8; // like llvmpipe's FIXED_ORDER
inline constexpr int64_t kSubpixelOne = int64_t(1) << kSubpixelBits;

// Window coordinates of the sample grid: GL's (y up, row 0 at the bottom), in samples.
struct Viewport {
    int width = 0, height = 0; // samples
};

// Coverage: edge i runs from vertex i+1 to vertex i+2 (mod 3); E_i = a*X + b*Y + c is > 0 inside a CCW
// triangle and E_i(vertex i) = twice the area. X, Y are fixed-point window coordinates shifted by -0.5 pixel,
// so sample (i, j) of the grid (centre i + 0.5, j + 0.5) sits at X = i << 8, Y = j << 8.
// Interpolation: like llvmpipe, from the unsnapped window positions (snapping only decides coverage), so
// a covered sample just outside the exact triangle extrapolates. lambda_j = l[j-1] . (x, y, 1) for j = 1, 2
// at the sample centre (x, y) in window coordinates; lambda_0 = 1 - lambda_1 - lambda_2.
struct SetupTri {
    int64_t a[3], b[3], c[3]; // |a|, |b| < 2^23 (the viewport is at most 2^14 samples wide), c < 2^46
    int64_t bias[3];          // 0 for edges that own their samples (fill rule), -1 otherwise
    int32_t x0, y0, x1, y1;   // inclusive sample bounding box, clamped to the viewport
    double l[2][3];           // screen-space barycentric planes of vertices 1 and 2
    float z[3];               // window depth
    float inv_w[3];           // 1 / clip w
    glm::vec3 bary[3];        // weights of the source triangle's vertices at each setup vertex
    uint32_t draw, prim;
    uint8_t front;
};

enum class SetupResult { Ok, Culled, Degenerate };

// Sets up the triangle (v0, v1, v2) of a clipped polygon (all w > 0, inside the view volume).
SetupResult setup_triangle(const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2,
                           const Viewport& vp, Cull cull, uint32_t draw, uint32_t prim, SetupTri& out);

} // namespace lobe::raster::detail
