#include "runtime/scene/light.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lobe {

LightDesc Light::desc() const {
    LightDesc d;
    d.kind = type == LightType::Directional ? LightDesc::Kind::Directional
             : type == LightType::Point     ? LightDesc::Kind::Point
                                            : LightDesc::Kind::Spot;
    d.position = position;
    d.direction = glm::normalize(direction);
    d.radiance = radiance();
    d.inverse_square = attenuation == Attenuation::InverseSquare;
    d.cos_outer = std::cos(glm::radians(angle));
    d.cos_inner = std::cos(glm::radians(inner_angle));
    return d;
}

float Light::attenuate(float distance) const {
    if (attenuation == Attenuation::None) return 1.0f;
    return sem::div(1.0f, distance * distance);
}

float Light::spot_falloff(float cos_theta) const {
    return lobe::spot_falloff(desc(), cos_theta);
}

Light::Sample Light::illuminate(const glm::vec3& p) const {
    if (type != LightType::Directional && type != LightType::Point && type != LightType::Spot) return {};
    LightSample s = sample_light(desc(), p.x, p.y, p.z);
    return {s.L, s.color, s.distance};
}

} // namespace lobe
