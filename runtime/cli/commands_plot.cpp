// lobe plot: what BRDF Explorer's users look at, for a lobe material: the lobe in the plane of
// incidence (--polar), the directional albedo (--albedo) and the lit sphere (--sphere), as SVG or
// PNG (docs/plots.md). The numbers come from runtime/plot/brdf_data.h, the drawing from the plot
// module (cairo, loaded only here).
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "runtime/cli/commands.h"
#include "runtime/cli/report_errors.h"
#include "runtime/cli/compile_helpers.h"
#include "runtime/cli/file_io.h"
#include "runtime/image/backend.h"
#include "runtime/image/image_io.h"
#include "runtime/image/image_path.h"
#include "runtime/image/srgb.h"
#include "runtime/plot/backend.h"
#include "runtime/plot/plot_api.h"
#include "runtime/plot/plot_charts.h"
#include "runtime/plot/plot_csv.h"
#include "runtime/render/material_setup.h"
#include "runtime/render/scene_renderer.h"

namespace lobe {
namespace {

struct PlotArgs {
    std::string file, material, out, csv, env_scheme = std::string(env_scheme_name(kDefaultEnvScheme));
    double polar = NAN, phi = 0;
    bool albedo = false, sphere = false, times_cos = false, log_radius = false;
    int decades = 3, directions = 0, size = 400; // directions 0: chosen by the error (kAlbedo*)
    std::vector<std::string> sets;
    std::vector<double> light{-1, 1, 1};
};

// --albedo without --directions starts at kAlbedoDirections and doubles them, up to the environment
// integral's limit (docs/limits.md), until the stated error is at most kAlbedoTolerance: a narrow
// lobe under the cosine rule (a .brdf file has no sampling function of its own) needs many more
// directions than Lambert does.
constexpr int kAlbedoDirections = 4096, kAlbedoMaxDirections = 32768;
constexpr double kAlbedoTolerance = 0.005;

// --set NAME=VALUE: VALUE is a number, true/false, or R,G,B (a JSON array also reads).
nlohmann::json set_value(const std::string& item, std::string& name) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
        throw std::runtime_error("--set " + item + ": expected NAME=VALUE");
    name = item.substr(0, eq);
    std::string text = item.substr(eq + 1);
    if (text.find(',') != std::string::npos && text.front() != '[') text = "[" + text + "]";
    nlohmann::json v = nlohmann::json::parse(text, nullptr, false);
    if (v.is_discarded() || !(v.is_number() || v.is_boolean() || v.is_array()))
        throw std::runtime_error("--set " + item + ": the value must be a number, true or false, or R,G,B");
    return v;
}

// Renders the sphere with lobe render's own path (a scene of one sphere, one light).
void plot_sphere(const PlotArgs& a, const plot::BrdfSetup& b, const MaterialRef& ref) {
    glm::vec3 to_light(a.light[0], a.light[1], a.light[2]);
    if (!(glm::length(to_light) > 0)) throw std::runtime_error("--light must not be the zero vector");
    to_light = glm::normalize(to_light);
    Scene scene;
    scene.image.width = scene.image.height = a.size;
    scene.image.samples = 4;
    scene.image.background = glm::vec3(0.18f);
    scene.camera.fov = 26.0f; // the unit sphere at 5 fills 87 % of the height
    Light light;
    light.direction = -to_light;
    light.intensity = float(M_PI); // a white Lambert sphere is 1 where the light is normal to it
    scene.lights = {light};
    scene.materials["plot"] = ref;
    Object sphere;
    sphere.material = "plot";
    sphere.params.segments = 128;
    sphere.params.rings = 64;
    scene.objects = {sphere};
    scene.dir = std::filesystem::current_path();
    RenderOptions opts;
    RenderResult r = render_scene(scene, a.file, opts, std::cerr);
    char lighting[160];
    std::snprintf(lighting, sizeof lighting, "one directional light from (%.3g, %.3g, %.3g), radiance π",
                  to_light.x, to_light.y, to_light.z);
    if (plot::chart_format(a.out) == plot::ChartFormat::Svg) {
        plot::ChartImage img{r.image.width, r.image.height, to_srgb8(r.image.rgb.data(), r.image.rgb.size())};
        plot::write_chart(a.out, plot::sphere_chart(b, std::move(img), lighting));
    } else {
        write_image(a.out, r.image.width, r.image.height, r.image.rgb.data());
    }
}

void warn_nonfinite(const std::vector<glm::dvec3>& v) {
    size_t bad = 0;
    for (const glm::dvec3& c : v) bad += !(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z));
    if (bad)
        std::cerr << "lobe: warning: " << bad << " of " << v.size()
                  << " samples are NaN or Inf (left out of the drawing)\n";
}

void write_csv(const std::string& path, const std::string& text) {
    std::string err;
    if (!path.empty() && !write_file_atomic(path, text, &err)) throw std::runtime_error(err);
}

int run_plot(const PlotArgs& a, const CommonOptions& common) {
    const int modes = !std::isnan(a.polar) + a.albedo + a.sphere;
    if (modes != 1) { // a usage error, as CLI11's own
        std::cerr << "lobe: error: plot needs exactly one of --polar THETA_I, --albedo, --sphere\n";
        return kExitUsage;
    }
    if (a.sphere && !a.csv.empty()) throw std::runtime_error("--csv: --sphere writes an image, no numbers");
    if (!std::isnan(a.polar) && !(a.polar >= 0 && a.polar < 90))
        throw std::runtime_error("--polar " + format_number(a.polar, false) +
                                 ": θ_i must be in [0, 90) degrees");
    // refuse a bad output before any work
    const bool chart = !a.sphere || plot::chart_format(a.out) == plot::ChartFormat::Svg;
    if (chart) {
        plot::check_chart_path(a.out);
        plot::check_plot_backend();
    } else {
        check_output_path(a.out);
        if (needs_image_module(a.out)) check_image_backend();
    }
    Compilation comp;
    if (int rc = load_files(comp, {a.file}, common)) return rc;
    std::vector<const MaterialDecl*> mats;
    if (int rc = select_materials(comp, a.material, mats)) return rc;
    if (mats.empty()) throw std::runtime_error(a.file + " declares no material");
    const MaterialDecl* decl = mats.front();

    plot::BrdfSetup b;
    b.module = comp.lower(*decl, MathPolicy::Double);
    b.phi_deg = a.phi;
    for (const IrParam& p : b.module.params) b.params.push_back(p.def);
    MaterialRef ref;
    for (const std::string& item : a.sets) {
        std::string name;
        nlohmann::json v = set_value(item, name);
        std::string err = bind_named_param(decl->name, b.module.params, name, v, b.params);
        if (!err.empty()) throw std::runtime_error("--set " + item + ": " + err);
        ref.params[name] = v;
    }
    if (a.sphere) {
        // lobe render draws a file's first material, or a stdlib one by name
        const auto user = comp.user_materials();
        if (!user.empty() && user.front() == decl)
            ref.file = std::filesystem::absolute(a.file);
        else if (std::find(user.begin(), user.end(), decl) == user.end())
            ref.stdlib = decl->name;
        else
            throw std::runtime_error("--sphere draws the first material of a file ('" + user.front()->name +
                                     "' in " + a.file + "), not '" + decl->name + "'");
        plot_sphere(a, b, ref);
        return kExitOk;
    }
    if (a.albedo) {
        const EnvScheme scheme = *env_scheme_from_name(a.env_scheme);
        plot::AlbedoData d =
            plot::directional_albedo(b, a.directions > 0 ? a.directions : kAlbedoDirections, scheme);
        if (a.directions == 0)
            while (d.max_error() > kAlbedoTolerance && d.directions < kAlbedoMaxDirections)
                d = plot::directional_albedo(b, d.directions * 2, scheme);
        warn_nonfinite(d.rho);
        if (d.max_error() > kAlbedoTolerance)
            std::cerr << "lobe: warning: " << a.file << ": the albedo's quadrature error may reach "
                      << d.max_error() << " with " << d.directions << " directions of the "
                      << env_scheme_name(d.scheme)
                      << " rule (the lobe is narrow for it); the plot states the bound\n";
        const std::string bytes = plot::render_chart(plot::albedo_chart(b, d), plot::check_chart_path(a.out));
        write_csv(a.csv, plot::albedo_csv(d));
        std::string err;
        if (!write_file_atomic(a.out, bytes, &err)) throw std::runtime_error(err);
        return kExitOk;
    }
    const plot::PolarData d = plot::polar_lobe(b, a.polar, a.times_cos);
    warn_nonfinite(d.f);
    const std::string bytes =
        plot::render_chart(plot::polar_chart(b, d, {a.log_radius, a.decades}), plot::check_chart_path(a.out));
    write_csv(a.csv, plot::polar_csv(d));
    std::string err;
    if (!write_file_atomic(a.out, bytes, &err)) throw std::runtime_error(err);
    return kExitOk;
}

} // namespace

void add_plot_command(CLI::App& app, const CommonOptions& common, int& exit_code) {
    auto* cmd = app.add_subcommand(
        "plot",
        "Plot a material's BRDF: the polar lobe, the directional albedo or the lit sphere (docs/plots.md)");
    static PlotArgs a;
    cmd->add_option("file", a.file, "lobe source file")->required()->check(CLI::ExistingFile);
    cmd->add_option("--material,-m", a.material, "the material (default: the file's first)");
    cmd->add_option("--polar", a.polar,
                    "the lobe in the plane of incidence, the light at THETA_I degrees from N, in [0, 90)");
    cmd->add_flag("--albedo", a.albedo, "directional albedo against the view angle, 0 to 89 degrees");
    cmd->add_flag("--sphere", a.sphere, "the lit sphere, rendered by the CPU renderer");
    cmd->add_option("-o,--output", a.out, "output: .svg or .png (--sphere: any image lobe render writes)")
        ->required();
    cmd->add_option("--set", a.sets,
                    "NAME=VALUE: a parameter value (number, true/false, or R,G,B), repeatable");
    cmd->add_option("--phi", a.phi, "the plane of incidence's angle from the tangent T, degrees (default 0)");
    cmd->add_flag("--cos", a.times_cos, "--polar: plot f · cos θo instead of f");
    cmd->add_flag("--log", a.log_radius, "--polar: log10 radius");
    cmd->add_option("--decades", a.decades, "--log: decades shown (default 3)")->check(CLI::Range(1, 12));
    cmd->add_option(
           "--directions", a.directions,
           "--albedo: quadrature directions (default: from 4096, doubled up to 32768 until the stated "
           "error is <= 0.005)")
        ->check(CLI::Range(16, 32768));
    cmd->add_option("--env-scheme", a.env_scheme,
                    "--albedo: the quadrature, an environment scheme: " + env_scheme_names() + " (default " +
                        std::string(env_scheme_name(kDefaultEnvScheme)) + ")")
        ->check(CLI::IsMember(env_scheme_list()));
    cmd->add_option("--light", a.light, "--sphere: direction toward the light, X Y Z (default -1 1 1)")
        ->expected(3);
    cmd->add_option("--size", a.size, "--sphere: image width and height in pixels (default 400)")
        ->check(CLI::Range(16, 4096));
    cmd->add_option("--csv", a.csv, "also write the plotted numbers as CSV");
    cmd->callback([&] { exit_code = run_reporting_errors([&] { return run_plot(a, common); }); });
}

} // namespace lobe
