// Object-to-world transform of a scene object: scale, then rotate, then translate.
#pragma once

#include <glm/glm.hpp>

namespace lobe {

struct Transform {
    glm::vec3 translate{0.0f};
    glm::vec3 rotate{0.0f}; // Euler angles in degrees, applied about X first, then Y, then Z (fixed axes)
    glm::vec3 scale{1.0f};  // every component non-zero (checked by the loader)

    // M = T * Rz * Ry * Rx * S.
    glm::mat4 matrix() const;
    bool operator==(const Transform&) const = default;
};

} // namespace lobe
