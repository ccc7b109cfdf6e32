// The brdf form's reflection equation, built as IR around the material's `brdf` so that every
// back end (CPU interpreter, GLSL) and every pass (specialization) sees one surface function:
//
//   L_r = ambient · π · brdf(N, V, N)                                      (ambient lights)
//       + Σ_lights light.color · brdf(L, V, N) · max(N·L, 0)             (directional/point/spot)
//       + (π / K) Σ_k environment · brdf(ω_k, V, N)                      (uniform environment)
//
// Ambient: uniform irradiance π·ambient from the hemisphere, with the BRDF evaluated at normal
// incidence — exact for a Lambert BRDF (ρ/π · π · ambient = ρ · ambient), an approximation for
// glossy lobes. Environment: K cosine-distributed directions ω_k around N (stratified in
// u = (k + 0.5)/K: r = sqrt(u), φ = k · golden angle, ω = T r cos φ + B r sin φ + N sqrt(1 − u)),
// each with weight π/K. Since the pdf is cos θ/π, the estimate is exactly ρ · L_env for Lambert.
#pragma once
#include "lang/ir/ir.h"

namespace lobe {

struct ReflectionOptions {
    bool ambient = true; // add the ambient term
    bool lights = true;  // add the light loop
    int env_samples = 0; // K; 0 = no environment term
};

// Returns a module whose entry is `reflect() -> vec3`, calling the brdf of `m` (brdf form).
// Run the inline pass afterwards to merge them.
Module wrap_brdf(const Module& m, const ReflectionOptions& opts);

} // namespace lobe
