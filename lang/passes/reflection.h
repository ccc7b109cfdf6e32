// The brdf form's reflection equation, built as IR around the material's `brdf` so that every
// back end (CPU interpreter, GLSL) and every pass (specialization) sees one surface function:
//
//   L_r = ambient · π · brdf(N, V, N)                                      (ambient lights)
//       + Σ_lights light.color · brdf(L, V, N) · max(N·L, 0)             (directional/point/spot)
//       + Σ_k environment · brdf(ω_k, V, N) · w_k                        (uniform environment)
//
// Ambient: uniform irradiance π·ambient from the hemisphere, with the BRDF evaluated at normal
// incidence — exact for a Lambert BRDF (ρ/π · π · ambient = ρ · ambient), an approximation for
// glossy lobes. Environment: K directions ω_k in the tangent frame (T, B, N) chosen by an
// EnvScheme, each weighted by cos θ_k / (K · pdf(ω_k)) (docs/accuracy.md gives every scheme's
// formula and measured convergence). The point set is a deterministic function of k (and of the
// seed), the same in every pixel's frame and on both back ends.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lang/ir/ir.h"

namespace lobe {

// The closed list of environment sampling schemes: one line each (name, meaning).
#define LOBE_ENV_SCHEMES(X)                                                                                  \
    X(Cosine, "cosine", "cosine-weighted golden-angle spiral (a Fibonacci lattice); exact for Lambert")      \
    X(Random, "random", "uniform over the hemisphere, pseudo-random (Park-Miller minimal standard)")         \
    X(Stratified, "stratified",                                                                              \
      "uniform over the hemisphere, one jittered sample per cell of an n x m grid")                          \
    X(Hammersley, "hammersley", "uniform over the hemisphere, Hammersley points (radical inverse base 2)")   \
    X(Lobe, "lobe",                                                                                          \
      "the material's own lobe (sample_brdf/pdf_brdf) and cosine, half each, combined by the balance "       \
      "heuristic; cosine where the material declares no sampling")

enum class EnvScheme {
#define X(id, name, doc) id,
    LOBE_ENV_SCHEMES(X)
#undef X
};

std::string_view env_scheme_name(EnvScheme s);
std::string_view env_scheme_doc(EnvScheme s);
std::optional<EnvScheme> env_scheme_from_name(std::string_view name);
std::string env_scheme_names(); // "cosine, random, ..." for diagnostics
std::vector<std::string> env_scheme_list();

// The defaults of every back end and the CLI, chosen from the measured accuracy/time front
// (docs/accuracy.md): the material's own lobe where it declares one, 64 directions.
constexpr EnvScheme kDefaultEnvScheme = EnvScheme::Lobe;
constexpr int kDefaultEnvSamples = 64;

struct ReflectionOptions {
    bool ambient = true; // add the ambient term
    bool lights = true;  // add the light loop
    int env_samples = 0; // K; 0 = no environment term
    EnvScheme env_scheme = kDefaultEnvScheme;
    int env_seed = 1; // random and stratified: the generator's seed, in [1, 2^31 - 2]
};

// Returns a module whose entry is `reflect() -> vec3`, calling the brdf of `m` (brdf form).
// Run the inline pass afterwards to merge them.
Module wrap_brdf(const Module& m, const ReflectionOptions& opts);

// The scheme the environment integral of `m` actually uses: `lobe` falls back to `cosine` for a
// material without sample_brdf/pdf_brdf.
EnvScheme effective_env_scheme(const Module& m, EnvScheme asked);

} // namespace lobe
