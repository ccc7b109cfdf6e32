#include "runtime/raster/planes.h"

namespace lobe::raster::detail {

namespace {

// Value of varying k (k < nvary; nvary..nvary+2: the source weights) at set-up vertex j, in double.
double vertex_value(const SetupTri& t, const DrawCall& dc, int j, int k) {
    const glm::vec3& w = t.bary[j];
    if (k >= dc.nvary) return double(w[k - dc.nvary]);
    const uint32_t* idx = &dc.indices[3 * size_t(t.prim)];
    double v = 0.0;
    for (int i = 0; i < 3; ++i)
        if (w[i] != 0.0f)
            v += double(w[i]) * double(dc.varyings[size_t(idx[i]) * size_t(dc.nvary) + size_t(k)]);
    return v;
}

} // namespace

void attribute_planes(const SetupTri& t, const DrawCall& dc, double* out) {
    const bool perspective = dc.interpolation == Interpolation::Perspective;
    double a[3]; // 1/w per vertex (1 for linear interpolation)
    for (int j = 0; j < 3; ++j) a[j] = perspective ? double(t.inv_w[j]) : 1.0;
    // The plane through values q_j at the vertices: q_0 + λ_1 (q_1 - q_0) + λ_2 (q_2 - q_0).
    auto plane = [&](const double q[3], double* p) {
        const double d1 = q[1] - q[0], d2 = q[2] - q[0];
        p[0] = d1 * t.l[0][0] + d2 * t.l[1][0];
        p[1] = d1 * t.l[0][1] + d2 * t.l[1][1];
        p[2] = q[0] + d1 * t.l[0][2] + d2 * t.l[1][2];
    };
    plane(a, out);
    const int n = dc.nvary + (dc.barycentrics ? 3 : 0);
    for (int k = 0; k < n; ++k) {
        double q[3];
        for (int j = 0; j < 3; ++j) q[j] = a[j] * vertex_value(t, dc, j, k);
        plane(q, out + 3 * (1 + size_t(k)));
    }
}

void interpolate_exact(const SetupTri& t, const DrawCall& dc, int sx, int sy, float* const* vary,
                       float* const* bary, int f) {
    const bool perspective = dc.interpolation == Interpolation::Perspective;
    const int64_t X = int64_t(sx) * kSubpixelOne, Y = int64_t(sy) * kSubpixelOne;
    double b[3], sum = 0.0;
    for (int j = 0; j < 3; ++j) {
        b[j] = double(t.a[j] * X + t.b[j] * Y + t.c[j]); // >= 0 at a covered sample
        if (perspective) b[j] *= double(t.inv_w[j]);
        sum += b[j];
    }
    const int n = dc.nvary + (bary ? 3 : 0);
    for (int k = 0; k < n; ++k) {
        double v = 0.0;
        for (int j = 0; j < 3; ++j) v += (b[j] / sum) * vertex_value(t, dc, j, k);
        if (k < dc.nvary)
            vary[k][f] = float(v);
        else
            bary[k - dc.nvary][f] = float(v);
    }
}

} // namespace lobe::raster::detail
