// Attribute interpolation, defined once: screen-space planes per set-up triangle, evaluated per
// fragment. Perspective-correct interpolation of a vertex attribute v is
//   v(x, y) = Σ_j λ_j(x, y) v_j / w_j  /  Σ_j λ_j(x, y) / w_j
// with λ_j the screen-space barycentrics (SetupTri::l); numerator and denominator are both linear in
// (x, y), so each is a plane (A x + B y + C) computed once per triangle, in double. Linear
// (`noperspective`) interpolation is the same with every 1/w_j = 1 (denominator exactly 1).
#pragma once

#include "runtime/raster/setup.h"

#include <cstddef>

namespace lobe::raster::detail {

// Doubles per triangle: the denominator, one plane per varying, and 3 for the source vertices'
// barycentric weights when the draw asks for them; 3 doubles (A, B, C) per plane.
inline size_t plane_doubles(int nvary, bool barycentrics) {
    return 3 * (1 + size_t(nvary) + (barycentrics ? 3 : 0));
}

// Writes plane_doubles() planes for triangle t of draw dc: the attribute values at t's (possibly
// clipped) vertices come from the source triangle's vertices through t.bary.
void attribute_planes(const SetupTri& t, const DrawCall& dc, double* out);

// The slow path where the planes' denominator at the sample is not a positive finite number (a
// sample covered by the snapped triangle but far outside the exact sliver): the exact, non-negative
// barycentrics of the snapped triangle at sample (sx, sy), then the same interpolation over its
// vertices. Writes nvary values to vary[k][f] and, if wanted, the 3 weights to bary[j][f].
void interpolate_exact(const SetupTri& t, const DrawCall& dc, int sx, int sy, float* const* vary,
                       float* const* bary, int f);

} // namespace lobe::raster::detail
