// The lighting uniforms of the program form (docs/glsl.md): u_ambient, u_environment,
// u_light_count and the per-light arrays, from the lights as shading sees them (LightDesc).
// Shared by `--backend gl` and the GL tests, so they bind the lights one way.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "lang/glsl/interface.h"
#include "lang/light_model.h"
#include "runtime/gl/uniforms.h"

namespace lobe::gl {

inline std::vector<Uniform> light_uniforms(std::span<const LightDesc> lights, glm::vec3 ambient,
                                           glm::vec3 environment) {
    std::vector<Uniform> u = {Uniform::of("u_ambient", ambient), Uniform::of("u_environment", environment),
                              Uniform::of("u_light_count", static_cast<int32_t>(lights.size()))};
    if (lights.empty()) return u;
    std::vector<int32_t> kind, inv_sq;
    std::vector<float> cos_outer, cos_inner, pos, dir, rad;
    for (const LightDesc& d : lights) {
        kind.push_back(d.type == LightType::Directional ? glsl::kLightDirectional
                       : d.type == LightType::Point     ? glsl::kLightPoint
                                                        : glsl::kLightSpot);
        inv_sq.push_back(d.inverse_square ? 1 : 0);
        cos_outer.push_back(d.cos_outer);
        cos_inner.push_back(d.cos_inner);
        for (int c = 0; c < 3; ++c)
            pos.push_back(d.position[c]), dir.push_back(d.direction[c]), rad.push_back(d.radiance[c]);
    }
    u.push_back(Uniform::array("u_light_kind", UniformType::Int, kind));
    u.push_back(Uniform::array("u_light_inverse_square", UniformType::Int, inv_sq));
    u.push_back(Uniform::array("u_light_cos_outer", UniformType::Float, cos_outer));
    u.push_back(Uniform::array("u_light_cos_inner", UniformType::Float, cos_inner));
    u.push_back(Uniform::array("u_light_position", UniformType::Vec3, pos));
    u.push_back(Uniform::array("u_light_direction", UniformType::Vec3, dir));
    u.push_back(Uniform::array("u_light_radiance", UniformType::Vec3, rad));
    return u;
}

} // namespace lobe::gl
