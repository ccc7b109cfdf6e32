// Two triangles whose coverage depends on how a vertex's window x is rounded before it is snapped to
// 1/256 pixel, shared by the rasterizer's unit test (tests/runtime/raster_snap_test.cpp) and the check
// that llvmpipe draws them the same (tests/gl/draw_test.cpp). llvmpipe maps a vertex the vertex shader
// wrote with one FMA, fma(x/w, W/2, W/2), and a vertex its clipper made with two roundings,
// x/w * W/2 + W/2 (docs/rasterizer.md, "Snapping"). kEdgeX is a float for which the two differ: window x
// 32.50195..., one FMA snaps it to 32 + 1/256 (past the boundary 32 + 1/512 between the 1/256 steps),
// two roundings to 32.
#pragma once

#include "raster_test_util.h"

#include <array>
#include <cmath>
#include <vector>

namespace lobe::test::snap {

constexpr int kSize = 48;             // the image is kSize x kSize pixels, one sample each
constexpr int kColumn = 32;           // the pixel column the right edges run along
constexpr float kHalf = 0.5f * kSize; // the viewport's scale and translation
constexpr float kEdgeX = 0x1.6ac006p-2f;
// NDC x whose window x is 32.5 to within 1e-6 (both roundings snap it to 32 exactly).
constexpr float kColumnX = (kColumn + 0.5f - kHalf) / kHalf;

// The vertex's x in 1/256 pixel from the centre of pixel 0, as llvmpipe snaps it (round to nearest even).
inline long snapped_fused(float ndc_x) {
    return std::lrint((std::fma(ndc_x, kHalf, kHalf) - 0.5f) * 256.0f);
}
inline long snapped_two_roundings(float ndc_x) {
    float scaled = ndc_x * kHalf; // a statement of its own: no contraction whatever the flags
    return std::lrint((scaled + kHalf - 0.5f) * 256.0f);
}

struct Case {
    const char* name;
    std::array<float, 9> ndc; // three vertices (x, y, z), w = 1, counter-clockwise in NDC
    int first_row, last_row;  // the image rows where pixel kColumn is covered (none if first > last)
};

// From (kColumnX, -0.5) up to the vertex (kEdgeX, 0.5), which the vertex shader wrote: one FMA puts it
// 1/256 right of column 32, so the right edge leans right and the centres of column 32 between the two
// vertices (image rows 12 to 35) are inside; rounded twice the edge would run through them, and a right
// edge does not own its samples.
inline Case shader_vertex_case() {
    return {"shader vertex", {-0.5f, -0.5f, 0.0f, kColumnX, -0.5f, 0.0f, kEdgeX, 0.5f, 0.0f}, 12, 35};
}

// From (kColumnX, -0.5) towards (kOutsideX, 1.5), above the top of the view volume: the clipper cuts the
// edge at y = 1 (the image's top row), interpolating from the outside end (the nearer one, t = 1/4) to
// exactly x = kEdgeX, and maps that vertex with two roundings: the right edge runs through the centres of
// column 32 and owns none of them (with one FMA it would lean right and cover rows 0 to 35).
constexpr float kOutsideX = 0x1.6ac724p-2f;
inline Case clipper_vertex_case() {
    return {"clipper vertex", {-0.5f, -0.5f, 0.0f, kColumnX, -0.5f, 0.0f, kOutsideX, 1.5f, 0.0f}, 1, 0};
}

// 1 where the CPU rasterizer covers pixel (x, y) with the case's triangle, at y * kSize + x.
inline std::vector<int> cpu_coverage(const Case& c) {
    Geometry g;
    for (int v = 0; v < 3; ++v) g.clip.emplace_back(c.ndc[3 * v], c.ndc[3 * v + 1], c.ndc[3 * v + 2], 1.0f);
    g.indices = {0, 1, 2};
    return coverage_counts(g, kSize, kSize);
}

} // namespace lobe::test::snap
