#include "runtime/scene/light.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lobe {

namespace {
// Keeps 1/d^2 finite for a point lying on the light (documented in docs/scene.md).
constexpr float kMinDistanceSquared = 1e-8f;
} // namespace

float Light::attenuate(float distance) const {
    if (attenuation == Attenuation::None) return 1.0f;
    return 1.0f / std::max(distance * distance, kMinDistanceSquared);
}

float Light::spot_falloff(float cos_theta) const {
    float cos_outer = std::cos(glm::radians(angle));
    float cos_inner = std::cos(glm::radians(inner_angle));
    if (cos_inner <= cos_outer) return cos_theta >= cos_outer ? 1.0f : 0.0f; // hard edge (softness 0)
    float t = std::clamp((cos_theta - cos_outer) / (cos_inner - cos_outer), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t); // smoothstep(cos_outer, cos_inner, cos_theta)
}

Light::Sample Light::illuminate(const glm::vec3& p) const {
    Sample s;
    if (type == LightType::Directional) {
        s.L = -glm::normalize(direction);
        s.radiance = radiance();
        s.distance = std::numeric_limits<float>::infinity();
        return s;
    }
    if (type != LightType::Point && type != LightType::Spot) return s;
    glm::vec3 d = position - p;
    s.distance = glm::length(d);
    s.L = s.distance > 0.0f ? d / s.distance : glm::vec3(0.0f);
    float factor = attenuate(s.distance);
    if (type == LightType::Spot) factor *= spot_falloff(glm::dot(-s.L, glm::normalize(direction)));
    s.radiance = radiance() * factor;
    return s;
}

} // namespace lobe
