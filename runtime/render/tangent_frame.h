// The tangent frame of a shading point: the branchless orthonormal basis of Duff et al., "Building an
// Orthonormal Basis, Revisited" (JCGT 2017) when the mesh has no tangents, else Gram-Schmidt of the
// mesh tangent. Continuous everywhere except where n.z changes sign, finite for every input (also
// n = 0). The GLSL back end transcribes both exactly (lobe_orthonormal_basis, lobe_tangent_frame in
// lang/glsl/helpers.cpp); tests/gl/emit_semantics_test.cpp checks that they agree.
#pragma once
#include <cmath>

#include "lang/ir/semantics.h"

namespace lobe {

inline void orthonormal_basis(const float n[3], float t[3], float b[3]) {
    const float sign = std::copysign(1.0f, n[2]);
    const float a = -1.0f / (sign + n[2]); // |sign + n.z| >= 1 for unit-or-shorter n
    const float c = n[0] * n[1] * a;
    t[0] = 1.0f + sign * n[0] * n[0] * a;
    t[1] = sign * c;
    t[2] = -sign * n[0];
    b[0] = c;
    b[1] = sign + n[1] * n[1] * a;
    b[2] = -n[1];
}

// T and B for the unit shading normal n (already turned toward the viewer) and the mesh tangent
// (xyz + handedness w; w = 0: none): T = normalize(t - n dot(n, t)), B = cross(n, T) * w; else the
// orthonormal basis around n. The CPU renderer's Phong rate computes the same
// (runtime/render/shade_lanes.cpp).
inline void tangent_frame(const float n[3], const float tangent[4], float t[3], float b[3]) {
    if (tangent[3] == 0.0f) {
        orthonormal_basis(n, t, b);
        return;
    }
    const float d = sem::dot(n, tangent, 3);
    float tt[3];
    for (int c = 0; c < 3; ++c) tt[c] = tangent[c] - n[c] * d;
    sem::normalize(tt, t, 3);
    sem::cross(n, t, b);
    for (int c = 0; c < 3; ++c) b[c] *= tangent[3];
}

} // namespace lobe
