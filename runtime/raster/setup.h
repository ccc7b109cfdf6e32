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
    int32_t a[3], b[3];     // |a|, |b| < 2^23 (the viewport is at most 2^14 samples wide)
    int64_t c[3];           // < 2^46
    int32_t x0, y0, x1, y1; // inclusive sample bounding box, clamped to the viewport
    double l[2][3];         // screen-space barycentric planes of vertices 1 and 2
    float z[3];             // window depth
    float inv_w[3];         // 1 / clip w
    // Weights of the source triangle's vertices at each setup vertex (3): a static table for an
    // unclipped triangle (a permutation of the identity), the chunk's for a clipped one.
    const glm::vec3* bary;
    uint32_t draw, prim;
    uint8_t front;
    uint8_t owns; // bit i: edge i owns the samples exactly on it (the fill rule)
    // 0 for edges that own their samples, -1 otherwise: added to the edge function before its test
    int64_t bias(int i) const { return (owns >> i) & 1 ? 0 : -1; }
};
// Kept small: a 1M-triangle mesh sets up most of its triangles, and every byte of them is written
// once per frame (232 bytes before, of which the memory's first touch was most of the set-up's time).
static_assert(sizeof(SetupTri) <= 160);

enum class SetupResult { Ok, Culled, Degenerate };

// Sets up the triangle (v0, v1, v2) of a clipped polygon (all w > 0, inside the view volume). The
// weights of the source vertices at out's vertices go to bary[0..2]; out.bary is left to the caller.
SetupResult setup_triangle(const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2,
                           const Viewport& vp, Cull cull, uint32_t draw, uint32_t prim, SetupTri& out,
                           glm::vec3 bary[3]);

// out.bary of an unclipped triangle: the identity, with vertices 1 and 2 swapped for a back face
// (setup_triangle makes every triangle counter-clockwise).
const glm::vec3* unclipped_weights(bool front);

} // namespace lobe::raster::detail
