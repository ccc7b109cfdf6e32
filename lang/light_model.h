// What a light delivers to a shading point: the one definition, used by the interpreter's light
// loop (sample_light_batch), by everything that needs one point (sample_light: the same code on one
// lane), the hand-written C++ baseline and (transcribed) the GLSL back end.
// Arithmetic goes through lobe's op semantics: a light exactly at the point gives L = 0 and, for
// inverse-square attenuation, 1/0 = 0 (lobe's division), so never NaN or inf. T is the working
// scalar type of the arithmetic policy (float, or double for the double policy).
#pragma once
#include <glm/glm.hpp>
#include <limits>

#include "lang/ir/semantics.h"

namespace lobe {

// Every kind of light a scene may have. Ambient and environment lights have no direction: the
// reflection equation takes them as constants; the others are sampled per point.
enum class LightType : uint8_t { Directional, Point, Spot, Ambient, Environment };

// A directional, point or spot light as shading sees it (the scene's Light::desc() derives it).
struct LightDesc {
    LightType type = LightType::Directional;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};     // unit; the direction light travels
    glm::vec3 radiance{1.0f};                   // colour x intensity
    bool inverse_square = true;                 // point/spot attenuation 1/d^2
    float cos_outer = -1.0f, cos_inner = -1.0f; // spot cone: full beyond inner, zero beyond outer
};

// Spot falloff: smoothstep between the outer and inner cone cosines.
template <class T> inline T spot_falloff(const LightDesc& l, T cos_angle) {
    return sem::smoothstep(T(l.cos_outer), T(l.cos_inner), cos_angle);
}

// The light at `n` points (SoA), the light's kind decided once, not per point: L (unit vector to
// the light), the radiance arriving there and the distance. Any output pointer may be null.
template <class T>
inline void sample_light_batch(const LightDesc& l, int n, const T* px, const T* py, const T* pz,
                               T* const L[3], T* const color[3], T* dist) {
    if (l.type == LightType::Directional) {
        for (int c = 0; c < 3; ++c) {
            if (L[c])
                for (int i = 0; i < n; ++i) L[c][i] = -T(l.direction[c]);
            if (color[c])
                for (int i = 0; i < n; ++i) color[c][i] = T(l.radiance[c]);
        }
        if (dist)
            for (int i = 0; i < n; ++i) dist[i] = std::numeric_limits<T>::infinity();
        return;
    }
    const bool spot = l.type == LightType::Spot;
    const T pos[3] = {T(l.position.x), T(l.position.y), T(l.position.z)};
    const T dir[3] = {T(l.direction.x), T(l.direction.y), T(l.direction.z)};
    for (int i = 0; i < n; ++i) {
        T d[3] = {pos[0] - px[i], pos[1] - py[i], pos[2] - pz[i]};
        T len = sem::length(d, 3);
        T u[3];
        sem::normalize(d, u, 3);
        T atten = l.inverse_square ? sem::div(T(1), len * len) : T(1);
        if (spot) atten *= spot_falloff(l, -(u[0] * dir[0] + u[1] * dir[1] + u[2] * dir[2]));
        for (int c = 0; c < 3; ++c) {
            if (L[c]) L[c][i] = u[c];
            if (color[c]) color[c][i] = T(l.radiance[c]) * atten;
        }
        if (dist) dist[i] = len;
    }
}

struct LightSample {
    glm::vec3 L;     // unit vector to the light
    glm::vec3 color; // radiance arriving at P
    float distance;
};

// The light at one point: sample_light_batch on one lane.
inline LightSample sample_light(const LightDesc& l, float px, float py, float pz) {
    LightSample s;
    float* L[3] = {&s.L.x, &s.L.y, &s.L.z};
    float* col[3] = {&s.color.x, &s.color.y, &s.color.z};
    sample_light_batch(l, 1, &px, &py, &pz, L, col, &s.distance);
    return s;
}

} // namespace lobe
