// Scene lights. Values are stored as written in the scene file (direction not normalized, angles in
// degrees); the methods derive what a shader needs. docs/scene.md gives the formulas.
#pragma once

#include <glm/glm.hpp>

#include "lang/light_model.h"

namespace lobe {

enum class LightType { Directional, Point, Spot, Ambient, Environment };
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

    // A light sample at a surface point: L points from the point toward the light (unit length).
    struct Sample {
        glm::vec3 L{0.0f};
        glm::vec3 radiance{0.0f}; // color * intensity * attenuation * spot falloff
        float distance = 0.0f;    // to the light; infinity for directional lights
    };

    glm::vec3 radiance() const { return color * intensity; }
    // The shading description of a directional, point or spot light (lang/light_model.h).
    LightDesc desc() const;
    // Directional, point and spot lights only (ambient/environment have no direction).
    Sample illuminate(const glm::vec3& p) const;
    // Smooth spot falloff for the cosine of the angle between the spot axis and the ray to the point.
    float spot_falloff(float cos_theta) const;
    // Distance attenuation factor.
    float attenuate(float distance) const;

    bool operator==(const Light&) const = default;
};

} // namespace lobe
