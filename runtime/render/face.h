// Per-face shading inputs (flat shading), computed one way for both back ends.
#pragma once
#include <glm/glm.hpp>

#include "lang/ir/semantics.h"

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

} // namespace lobe
