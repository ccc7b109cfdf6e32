// The numbers `lobe plot` draws: a brdf-form material's lobe in the plane of incidence and its
// directional albedo, computed by the CPU renderer's own machinery (the material pipeline, the
// batched interpreter in the double policy, the scene's light model), so that what is plotted is what
// `lobe render` shades.
//
// The frame: N = +z, the material's tangent T = +x, B = +y. The plane of incidence contains N and
// d = (cos φ, sin φ, 0); a signed in-plane angle θ (from N, positive toward d) is the direction
// sin θ d + cos θ N. L lies at −θ_i, so the mirror direction is +θ_i. V reaches the program as the
// renderer computes it: the eye at the origin, the shading point at P = −V.
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "lang/ir/ir.h"
#include "lang/passes/reflection.h"

namespace lobe::plot {

// A lowered brdf-form material with its parameter values.
struct BrdfSetup {
    Module module;
    std::vector<Constant> params; // one per module.params
    double phi_deg = 0;           // the plane of incidence's angle from T about N
};

// The unit direction at signed angle `theta_deg` in the plane of incidence at `phi_deg`.
glm::dvec3 in_plane_direction(double theta_deg, double phi_deg);

// f(L, V) per channel with L at −theta_i, V at every angle of `theta_o` (degrees, in (−90, 90));
// times cos θ_o when `times_cos`.
struct PolarData {
    double theta_i = 0;
    bool times_cos = false;
    std::vector<double> theta_o;
    std::vector<glm::dvec3> f;
};
// theta_o from −89.5° to 89.5° in steps of 0.5° (the grazing ends, where many models divide by N·V,
// left out); f = the light loop's f · cos θ_i for a directional light of radiance 1, over cos θ_i.
PolarData polar_lobe(const BrdfSetup& b, double theta_i_deg, bool times_cos);

// ρ(V) = ∫ f(L, V) cos θ_L dω_L per channel, for V at every angle of theta_v (in the plane of
// incidence), computed as the reflection equation's environment integral under a uniform white sky
// (lang/passes/reflection.h: `directions` points of `scheme`). The error estimate per angle is twice
// the largest change, over the channels, from K/2 or K/4 directions to K; the stated error of the
// curve is its maximum over the angles (max_error). The point sets of different K are not nested and
// their errors do not fall monotonically (tests/plot measures it against K = 16384: a per-angle
// estimate alone can be 3x low; the curve's maximum holds).
struct AlbedoData {
    int directions = 0;
    EnvScheme scheme = kDefaultEnvScheme; // the one used (`lobe` falls back to `cosine`)
    std::vector<double> theta_v;
    std::vector<glm::dvec3> rho;
    std::vector<double> error;
    double max_error() const;
};
// theta_v = 0°, 1°, ..., 89°.
AlbedoData directional_albedo(const BrdfSetup& b, int directions, EnvScheme scheme);

} // namespace lobe::plot
