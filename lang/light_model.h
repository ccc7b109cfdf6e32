// What a light delivers to a shading point: the one definition, used by the scene's Light, the
// interpreter's light loop, the hand-written C++ baseline and (transcribed) the GLSL back end.
// Arithmetic goes through lobe's op semantics: a light exactly at the point gives L = 0 and, for
// inverse-square attenuation, 1/0 = 0 (lobe's division), so never NaN or inf.
#pragma once
#include <glm/glm.hpp>
#include <limits>

#include "lang/ir/semantics.h"

namespace lobe {

struct LightDesc {
    enum class Kind : uint8_t { Directional, Point, Spot };
    Kind kind = Kind::Directional;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};     // unit; the direction light travels
    glm::vec3 radiance{1.0f};                   // colour x intensity
    bool inverse_square = true;                 // point/spot attenuation 1/d^2
    float cos_outer = -1.0f, cos_inner = -1.0f; // spot cone: full beyond inner, zero beyond outer
};

struct LightSample {
    glm::vec3 L;     // unit vector to the light
    glm::vec3 color; // radiance arriving at P
    float distance;
};

// Spot falloff: smoothstep between the outer and inner cone cosines.
inline float spot_falloff(const LightDesc& l, float cos_angle) {
    return sem::smoothstep(l.cos_outer, l.cos_inner, cos_angle);
}

inline LightSample sample_light(const LightDesc& l, float px, float py, float pz) {
    if (l.kind == LightDesc::Kind::Directional)
        return {-l.direction, l.radiance, std::numeric_limits<float>::infinity()};
    float d[3] = {l.position.x - px, l.position.y - py, l.position.z - pz};
    float dist = sem::length(d, 3);
    float L[3];
    sem::normalize(d, L, 3);
    float atten = l.inverse_square ? sem::div(1.0f, dist * dist) : 1.0f;
    if (l.kind == LightDesc::Kind::Spot)
        atten *= spot_falloff(l, -(L[0] * l.direction.x + L[1] * l.direction.y + L[2] * l.direction.z));
    return {{L[0], L[1], L[2]}, l.radiance * atten, dist};
}

// sample_light for `n` points at once (SoA), with the light's kind decided once, not per point.
// Lane by lane it performs exactly the operations of sample_light, so the results are identical.
// Any output pointer may be null.
inline void sample_light_batch(const LightDesc& l, int n, const float* px, const float* py, const float* pz,
                               float* const L[3], float* const color[3], float* dist) {
    if (l.kind == LightDesc::Kind::Directional) {
        for (int c = 0; c < 3; ++c) {
            if (L[c])
                for (int i = 0; i < n; ++i) L[c][i] = -l.direction[c];
            if (color[c])
                for (int i = 0; i < n; ++i) color[c][i] = l.radiance[c];
        }
        if (dist)
            for (int i = 0; i < n; ++i) dist[i] = std::numeric_limits<float>::infinity();
        return;
    }
    const bool spot = l.kind == LightDesc::Kind::Spot;
    for (int i = 0; i < n; ++i) {
        float d[3] = {l.position.x - px[i], l.position.y - py[i], l.position.z - pz[i]};
        float len = sem::length(d, 3);
        float u[3];
        sem::normalize(d, u, 3);
        float atten = l.inverse_square ? sem::div(1.0f, len * len) : 1.0f;
        if (spot)
            atten *= spot_falloff(l, -(u[0] * l.direction.x + u[1] * l.direction.y + u[2] * l.direction.z));
        for (int c = 0; c < 3; ++c) {
            if (L[c]) L[c][i] = u[c];
            if (color[c]) color[c][i] = l.radiance[c] * atten;
        }
        if (dist) dist[i] = len;
    }
}

} // namespace lobe
