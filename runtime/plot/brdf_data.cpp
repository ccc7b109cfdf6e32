#include "runtime/plot/brdf_data.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "runtime/render/material_setup.h"
#include "runtime/render/shade_lanes.h"

namespace lobe::plot {
namespace {

constexpr double kDeg = M_PI / 180;

// The material shaded at N = +z for every view direction in `views`, lit by `scene`'s lights.
std::vector<glm::dvec3> shade_views(const BrdfSetup& b, Scene scene, const MaterialOptions& opts,
                                    const std::vector<glm::dvec3>& views) {
    if (b.module.form != MaterialForm::Brdf)
        throw std::runtime_error("material '" + b.module.material +
                                 "' is in surface form: its lobe has no brdf to plot (--sphere renders it)");
    scene.camera.eye = glm::vec3(0.0f);
    scene.camera.target = glm::vec3(0.0f, 0.0f, -1.0f);
    const CompiledMaterial mat = compile_bound_material("plot", b.module, b.params, scene, opts);
    const FrameConsts fc = frame_consts(scene);
    std::vector<glm::vec3> P, N(views.size(), glm::vec3(0, 0, 1)), out;
    std::vector<glm::vec4> tangent(views.size(), glm::vec4(1, 0, 0, 1)); // T = +x, B = cross(N, T) = +y
    for (const glm::dvec3& v : views) P.push_back(-glm::vec3(v));
    shade_points(mat, fc, P, N, N, nullptr, &tangent, out, nullptr);
    return std::vector<glm::dvec3>(out.begin(), out.end());
}

MaterialOptions plot_options() {
    MaterialOptions o;
    o.math = MathPolicy::Double; // the reference policy: what is drawn is the formula, not float rounding
    return o;
}

} // namespace

glm::dvec3 in_plane_direction(double theta_deg, double phi_deg) {
    const double t = theta_deg * kDeg, p = phi_deg * kDeg;
    return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

PolarData polar_lobe(const BrdfSetup& b, double theta_i_deg, bool times_cos) {
    if (!(theta_i_deg >= 0 && theta_i_deg < 90))
        throw std::runtime_error("θ_i = " + std::to_string(theta_i_deg) + "° is outside [0, 90)");
    PolarData d;
    d.theta_i = theta_i_deg;
    d.times_cos = times_cos;
    std::vector<glm::dvec3> views;
    for (int k = -179; k <= 179; ++k) {
        d.theta_o.push_back(0.5 * k);
        views.push_back(in_plane_direction(0.5 * k, b.phi_deg));
    }
    Scene scene;
    Light light;
    const glm::vec3 L(in_plane_direction(-theta_i_deg, b.phi_deg));
    light.direction = -L;
    scene.lights = {light};
    const std::vector<glm::dvec3> lit = shade_views(b, scene, plot_options(), views);
    const double cos_i = -double(light.desc().direction.z); // N·L as the light loop computes it
    for (size_t k = 0; k < lit.size(); ++k)
        d.f.push_back(lit[k] / cos_i * (times_cos ? std::cos(d.theta_o[k] * kDeg) : 1.0));
    return d;
}

double AlbedoData::max_error() const {
    double e = 0;
    for (double x : error) e = std::max(e, x);
    return e;
}

AlbedoData directional_albedo(const BrdfSetup& b, int directions, EnvScheme scheme) {
    if (directions < 4) throw std::runtime_error("the albedo needs at least 4 directions");
    AlbedoData d;
    d.directions = directions;
    d.scheme = effective_env_scheme(b.module, scheme);
    std::vector<glm::dvec3> views;
    for (int k = 0; k < 90; ++k) {
        d.theta_v.push_back(k);
        views.push_back(in_plane_direction(k, b.phi_deg));
    }
    Scene scene;
    Light sky;
    sky.type = LightType::Environment; // radiance 1 from every direction: the white furnace
    scene.lights = {sky};
    MaterialOptions opts = plot_options();
    opts.env_scheme = scheme;
    opts.env_samples = directions;
    d.rho = shade_views(b, scene, opts, views);
    d.error.assign(views.size(), 0.0);
    for (int divisor : {2, 4}) {
        opts.env_samples = directions / divisor;
        const std::vector<glm::dvec3> coarse = shade_views(b, scene, opts, views);
        for (size_t k = 0; k < views.size(); ++k) {
            const glm::dvec3 diff = glm::abs(d.rho[k] - coarse[k]);
            d.error[k] = std::max(d.error[k], 2 * std::max({diff.x, diff.y, diff.z}));
        }
    }
    return d;
}

} // namespace lobe::plot
