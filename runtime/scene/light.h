// Scene lights. Values are stored as written in the scene file (direction not normalized, angles in
// degrees); desc() derives what shading needs (lang/light_model.h, where sample_light says what a
// light delivers to a point). docs/scene.md gives the formulas.
#pragma once

#include <glm/glm.hpp>

#include "lang/light_model.h"

namespace lobe {

enum class Attenuation { None, InverseSquare };

struct Light {
    LightType type = LightType::Directional;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    glm::vec3 position{0.0f};               // point, spot
    glm::vec3 direction{0.0f, -1.0f, 0.0f}; // directional, spot: the direction light travels (non-zero)
    Attenuation attenuation = Attenuation::InverseSquare; // point, spot
    float angle = 30.0f;                                  // spot: cone half-angle in degrees, (0, 90]
    float inner_angle = 27.0f; // spot: full intensity inside this half-angle, [0, angle]

    glm::vec3 radiance() const { return color * intensity; }
    // The shading description of a directional, point or spot light.
    LightDesc desc() const;

    bool operator==(const Light&) const = default;
};

} // namespace lobe
