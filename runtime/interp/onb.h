// The tangent frame used when a mesh has no UVs: the branchless orthonormal basis of Duff et al.,
// "Building an Orthonormal Basis, Revisited" (JCGT 2017). Continuous everywhere except where n.z
// changes sign, finite for every input (also n = 0). The GLSL back end transcribes it exactly.
#pragma once
#include <cmath>

namespace lobe {

inline void orthonormal_basis(const float n[3], float t[3], float b[3]) {
    const float sign = std::copysign(1.0f, n[2]);
    const float a = -1.0f / (sign + n[2]);  // |sign + n.z| >= 1 for unit-or-shorter n
    const float c = n[0] * n[1] * a;
    t[0] = 1.0f + sign * n[0] * n[0] * a;
    t[1] = sign * c;
    t[2] = -sign * n[0];
    b[0] = c;
    b[1] = sign + n[1] * n[1] * a;
    b[2] = -n[1];
}

}  // namespace lobe
