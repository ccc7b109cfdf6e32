#include "runtime/raster/setup.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace lobe::raster::detail {

namespace {

struct WindowVertex {
    int64_t x, y; // snapped, shifted by -0.5 pixel
    float xw, yw; // unsnapped
    float z, inv_w;
    glm::vec3 bary;
};

// The viewport transform as Mesa's draw module computes it (ndc * scale + translate, scale = translate =
// size / 2), then llvmpipe's snap: round-to-nearest-even of (window - 0.5) * 256. The draw module maps
// a vertex in two places, with different roundings, and a one-ulp difference moves the snapped vertex
// by 1/256 where (window - 0.5) * 256 is near a half-integer:
// - a vertex the vertex shader wrote: its JIT code (draw_llvm.c, generate_viewport) computes x * (1/w)
//   and then llvm.fmuladd(that, scale, translate), which LLVM fuses into one FMA on a CPU that has FMA
//   (x86-64 since Haswell and Piledriver; on one without, llvmpipe rounds twice here too and can snap
//   such a vertex 1/256 away from this);
// - a vertex the clipper made: draw_pipe_clip.c, interp(), in C: x * (1/w) * scale + translate, rounded
//   after each operation (Mesa is not built for FMA).
// z's scale is 0.5, so its product is exact and both give the same z.
WindowVertex to_window(const ClipVertex& v, const Viewport& vp) {
    float inv_w = 1.0f / v.pos.w;
    float sx = 0.5f * float(vp.width), sy = 0.5f * float(vp.height);
    float xn = v.pos.x * inv_w, yn = v.pos.y * inv_w;
    float xw = v.made_by_clipper ? xn * sx + sx : std::fma(xn, sx, sx);
    float yw = v.made_by_clipper ? yn * sy + sy : std::fma(yn, sy, sy);
    float zw = v.pos.z * inv_w * 0.5f + 0.5f;
    return {std::lrint((xw - 0.5f) * float(kSubpixelOne)),
            std::lrint((yw - 0.5f) * float(kSubpixelOne)),
            xw,
            yw,
            zw,
            inv_w,
            v.bary};
}

// Barycentric planes of vertices 1 and 2 of the CCW triangle p[0..2]; false unless twice its area exceeds
// `relative_min` times the sum of the squared edge lengths (0: any positive area).
bool barycentric_planes(const glm::dvec2 p[3], double relative_min, double l[2][3]) {
    glm::dvec2 e1 = p[1] - p[0], e2 = p[2] - p[0];
    double area = e1.x * e2.y - e2.x * e1.y;
    if (!(area > relative_min * (glm::dot(e1, e1) + glm::dot(e2, e2))) || !std::isfinite(area)) return false;
    l[0][0] = e2.y / area, l[0][1] = -e2.x / area, l[0][2] = (e2.x * p[0].y - p[0].x * e2.y) / area;
    l[1][0] = -e1.y / area, l[1][1] = e1.x / area, l[1][2] = (p[0].x * e1.y - e1.x * p[0].y) / area;
    return true;
}

int64_t floor_div(int64_t a, int64_t b) {
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}
int64_t ceil_div(int64_t a, int64_t b) {
    return -floor_div(-a, b);
}

} // namespace

const glm::vec3* unclipped_weights(bool front) {
    static const glm::vec3 kWeights[2][3] = {{{1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                             {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    return kWeights[front ? 1 : 0];
}

SetupResult setup_triangle(const ClipVertex& c0, const ClipVertex& c1, const ClipVertex& c2,
                           const Viewport& vp, Cull cull, uint32_t draw, uint32_t prim, SetupTri& t,
                           glm::vec3 bary[3]) {
    WindowVertex v[3] = {to_window(c0, vp), to_window(c1, vp), to_window(c2, vp)};
    int64_t area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
    if (area == 0) return SetupResult::Degenerate;
    bool front = area > 0; // counter-clockwise in GL window coordinates (y up)
    if ((cull == Cull::Back && !front) || (cull == Cull::Front && front)) return SetupResult::Culled;
    if (!front) std::swap(v[1], v[2]), area = -area;

    int64_t xmin = std::min({v[0].x, v[1].x, v[2].x}), xmax = std::max({v[0].x, v[1].x, v[2].x});
    int64_t ymin = std::min({v[0].y, v[1].y, v[2].y}), ymax = std::max({v[0].y, v[1].y, v[2].y});
    t.x0 = int32_t(std::max<int64_t>(ceil_div(xmin, kSubpixelOne), 0));
    t.y0 = int32_t(std::max<int64_t>(ceil_div(ymin, kSubpixelOne), 0));
    t.x1 = int32_t(std::min<int64_t>(floor_div(xmax, kSubpixelOne), vp.width - 1));
    t.y1 = int32_t(std::min<int64_t>(floor_div(ymax, kSubpixelOne), vp.height - 1));
    if (t.x0 > t.x1 || t.y0 > t.y1) return SetupResult::Degenerate;

    for (int i = 0; i < 3; ++i) {
        const WindowVertex& p = v[(i + 1) % 3];
        const WindowVertex& q = v[(i + 2) % 3];
        int64_t dx = q.x - p.x, dy = q.y - p.y;
        t.a[i] = int32_t(-dy);
        t.b[i] = int32_t(dx);
        t.c[i] = dy * p.x - dx * p.y;
        // Fill rule: D3D's top-left rule applied to GL window coordinates, as llvmpipe does for FBOs. With
        // the interior on the left of each edge (CCW, y up), an edge owns the samples exactly on it if it
        // goes down (a left edge) or is horizontal going right (the edge with the interior above it).
        bool owns = dy < 0 || (dy == 0 && dx > 0);
        if (i == 0) t.owns = 0;
        t.owns = uint8_t(t.owns | (owns ? 1u << i : 0u));
        t.z[i] = v[i].z;
        t.inv_w[i] = v[i].inv_w;
        bary[i] = v[i].bary;
    }
    glm::dvec2 exact[3], snapped[3];
    for (int i = 0; i < 3; ++i) {
        exact[i] = {double(v[i].xw), double(v[i].yw)};
        snapped[i] = {double(v[i].x) / double(kSubpixelOne) + 0.5,
                      double(v[i].y) / double(kSubpixelOne) + 0.5};
    }
    // Snapping can make a (nearly) float-degenerate triangle non-degenerate: then interpolate on the snapped
    // one, whose area is exactly positive.
    if (!barycentric_planes(exact, 1e-12, t.l)) barycentric_planes(snapped, 0.0, t.l);
    t.draw = draw;
    t.prim = prim;
    t.front = front ? 1 : 0;
    return SetupResult::Ok;
}

} // namespace lobe::raster::detail
