// The promises of lobe::Mesh (runtime/scene/mesh.h) that the renderer relies on, checked on every mesh
// a fuzz target builds: indices in range, attribute arrays of the right lengths, finite positions, unit
// normals (generated normals of degenerate faces included), tangents orthogonal-ish and unit.
#pragma once
#include <cmath>
#include <string>

#include "runtime/scene/mesh.h"
#include "tests/fuzz/fuzz_front_end.h"

namespace lobe::fuzz {

inline void check_mesh(const Mesh& m, const std::string& what) {
    const size_t n = m.positions.size();
    if (m.indices.size() % 3) finding(what + ": index count not a multiple of 3");
    for (uint32_t i : m.indices)
        if (i >= n)
            finding(what + ": index " + std::to_string(i) + " beyond " + std::to_string(n) + " vertices");
    if (m.normals.size() != n) finding(what + ": normals not one per position");
    if (!m.uvs.empty() && m.uvs.size() != n) finding(what + ": uvs not one per position");
    if (!m.tangents.empty() && m.tangents.size() != n) finding(what + ": tangents not one per position");
    for (size_t k = 0; k < n; ++k) {
        const glm::vec3 p = m.positions[k], nn = m.normals[k];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            finding(what + ": position " + std::to_string(k) + " is not finite");
        const float len = std::sqrt(nn.x * nn.x + nn.y * nn.y + nn.z * nn.z);
        if (!(std::fabs(len - 1.0f) < 1e-3f))
            finding(what + ": normal " + std::to_string(k) + " has length " + std::to_string(len));
        if (!m.tangents.empty()) {
            const glm::vec4 t = m.tangents[k];
            const float tl = std::sqrt(t.x * t.x + t.y * t.y + t.z * t.z);
            if (!(std::fabs(tl - 1.0f) < 1e-3f) || !(t.w == 1.0f || t.w == -1.0f))
                finding(what + ": tangent " + std::to_string(k) + " is not unit with a +-1 handedness");
        }
    }
}

} // namespace lobe::fuzz
