// Per-face shading inputs (flat shading), computed one way for both back ends.
#pragma once
#include <glm/glm.hpp>

#include "lang/ir/semantics.h"
#include "runtime/scene/mesh.h"

namespace lobe {

inline glm::vec3 unit_or_zero(glm::vec3 v) {
    float a[3] = {v.x, v.y, v.z}, r[3];
    sem::normalize(a, r, 3);
    return {r[0], r[1], r[2]};
}

// The unit geometric normal of triangle (a, b, c), counter-clockwise front; zero when degenerate.
inline glm::vec3 face_normal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    return unit_or_zero(glm::cross(b - a, c - a));
}

inline glm::vec3 centroid(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    return (a + b + c) / 3.0f;
}

// What flat shading evaluates a face's material with, on both back ends: the centroid, the unit face
// normal (not yet turned toward the viewer), the centroid's uv and the first vertex's tangent (zero
// when the mesh has none).
struct FaceInputs {
    glm::vec3 P, Ng;
    glm::vec2 uv{0.0f};
    glm::vec4 tangent{0.0f};
};
inline FaceInputs face_inputs(const Mesh& m, size_t t) {
    const uint32_t i0 = m.indices[3 * t], i1 = m.indices[3 * t + 1], i2 = m.indices[3 * t + 2];
    FaceInputs f;
    f.P = centroid(m.positions[i0], m.positions[i1], m.positions[i2]);
    f.Ng = face_normal(m.positions[i0], m.positions[i1], m.positions[i2]);
    if (!m.uvs.empty()) f.uv = (m.uvs[i0] + m.uvs[i1] + m.uvs[i2]) / 3.0f; // as centroid()
    if (!m.tangents.empty()) f.tangent = m.tangents[i0];
    return f;
}

} // namespace lobe
