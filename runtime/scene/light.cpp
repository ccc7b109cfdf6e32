#include "runtime/scene/light.h"

#include <cmath>

namespace lobe {

LightDesc Light::desc() const {
    LightDesc d;
    d.type = type;
    d.position = position;
    d.direction = glm::normalize(direction);
    d.radiance = radiance();
    d.inverse_square = attenuation == Attenuation::InverseSquare;
    d.cos_outer = std::cos(glm::radians(angle));
    d.cos_inner = std::cos(glm::radians(inner_angle));
    return d;
}

} // namespace lobe
