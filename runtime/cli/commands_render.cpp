// lobe render: draw a scene with the CPU renderer and write the image.
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <unistd.h>

#include "runtime/cli/commands.h"
#include "runtime/cli/report_errors.h"
#include "runtime/cli/srgb8_tiles.h"
#include "runtime/image/backend.h"
#include "runtime/image/image_io.h"
#include "runtime/image/image_path.h"
#include "runtime/render/gl_render.h"
#include "runtime/render/scene_renderer.h"
#include "runtime/scene/quality_preset.h"

namespace lobe {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// out.png -> out.nonfinite.png
std::string nonfinite_aov_path(const std::string& out) {
    std::filesystem::path p(out);
    return (p.parent_path() / (p.stem().string() + ".nonfinite" + p.extension().string())).string();
}

// Never silent: a material that produced NaN, Inf or negative colours says so.
void warn_bad_samples(std::ostream& err, const std::vector<MaterialNumerics>& numerics, bool debug_nan) {
    for (const MaterialNumerics& n : numerics) {
        if (!n.any()) continue;
        err << "lobe: warning: material '" << n.material << "': " << n.nan << " NaN, " << n.inf << " Inf and "
            << n.negative << " negative sample colours of " << n.shaded << " shaded"
            << (debug_nan ? "" : " (--debug-nan finds the op)") << "\n";
    }
}

// A light whose colour x intensity overflows float makes every material it lights non-finite.
void warn_bad_lights(std::ostream& err, const std::string& scene_path, const Scene& scene) {
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        const glm::vec3 r = scene.lights[i].radiance();
        if (!(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z)))
            err << "lobe: warning: " << scene_path << ": /lights/" << i
                << ": colour x intensity is not finite in float (" << r.x << ", " << r.y << ", " << r.z
                << "): what it lights will be too\n";
    }
}

void warn_bad_pixels(std::ostream& err, const std::string& out, size_t nonfinite, size_t negative,
                     size_t pixels) {
    if (nonfinite + negative > 0)
        err << "lobe: warning: " << out << ": " << nonfinite << " pixels NaN or Inf, " << negative
            << " negative (of " << pixels << ")\n";
}

void warn_bad_pixels(std::ostream& err, const std::string& out, const raster::Framebuffer& image) {
    size_t nonfinite = 0, negative = 0;
    for (size_t i = 0; i + 2 < image.rgb.size(); i += 3) count_bad_pixel(&image.rgb[i], nonfinite, negative);
    warn_bad_pixels(err, out, nonfinite, negative, image.rgb.size() / 3);
}

} // namespace

void add_render_command(CLI::App& app, const CommonOptions& common, int& exit_code) {
    auto* cmd =
        app.add_subcommand("render", "Render a scene (JSON) with the CPU renderer and write an image");
    static std::string scene_path, out_path, shading, backend = "cpu", math, env_scheme, quality, aov;
    static int samples = 0, threads = 0, width = 0, height = 0, env_samples = 0;
    static double tessellation = 0;
    static bool cull_back = false, quiet = false, explain = false, no_specialize = false, debug_nan = false;
    cmd->add_option("scene", scene_path, "scene file (docs/scene.md)")->required()->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", out_path,
                    "output image: .png .jpg .tif (sRGB 8-bit), .exr .hdr (linear float)")
        ->required();
    cmd->add_option("--shading", shading, "override every object's shading rate")
        ->check(CLI::IsMember({"flat", "gouraud", "phong"}));
    cmd->add_option("--samples,--spp", samples, "samples per pixel (a perfect square: 1, 4, 9, 16, ...)")
        ->check(CLI::Range(1, 256));
    cmd->add_option("--threads", threads,
                    "worker threads (default: all cores, at most 256); the image does not depend on it")
        ->check(CLI::Range(0, 256));
    // the scene's own limits (docs/scene.md): width, height and width x sqrt(samples) <= 16384
    cmd->add_option("--width", width, "image width (overrides the scene)")->check(CLI::Range(1, 16384));
    cmd->add_option("--height", height, "image height (overrides the scene)")->check(CLI::Range(1, 16384));
    cmd->add_option("--env-samples", env_samples,
                    "directions for an environment light's integral (overrides the scene; default 64)")
        ->check(CLI::Range(1, 32768));
    cmd->add_option("--quality", quality,
                    "preset of every quality knob but the shading rate: draft, default or final "
                    "(docs/accuracy.md); the options below override it")
        ->check(CLI::IsMember(quality_preset_names()));
    cmd->add_option("--env-scheme", env_scheme,
                    "how those directions are chosen: " + env_scheme_names() +
                        " (overrides the scene; default " + std::string(env_scheme_name(kDefaultEnvScheme)) +
                        "; docs/accuracy.md)")
        ->check(CLI::IsMember(env_scheme_list()));
    cmd->add_option("--math", math,
                    "arithmetic policy: exact (float, <= 1 ulp, the default), fast (float, SLEEF "
                    "approximations), double (the reference; CPU only)")
        ->check(CLI::IsMember({"exact", "fast", "double"}));
    cmd->add_option("--tessellation", tessellation,
                    "factor on built-in meshes' segments, rings and subdivisions (overrides the scene)")
        ->check(CLI::Range(0.125, 16.0));
    cmd->add_flag("--cull-back", cull_back, "do not draw back faces");
    cmd->add_option("--backend", backend,
                    "cpu: the rasterizer + interpreter; gl: the emitted GLSL on Mesa llvmpipe")
        ->check(CLI::IsMember({"cpu", "gl"}));
    cmd->add_flag("-q,--quiet", quiet, "no summary line");
    cmd->add_flag("--explain", explain,
                  "print, per material, the effects simulated and removed, op counts and globals needed");
    cmd->add_flag("--debug-nan", debug_nan,
                  "for each material whose colour is NaN, Inf or negative somewhere: the first such "
                  "pixel, the op that made it so, its source line and operand values (CPU; "
                  "docs/debugging.md)");
    cmd->add_option("--aov", aov,
                    "nonfinite[=FILE]: also write a mask, red where a sample was NaN or Inf, blue where "
                    "one was negative (default FILE: the output's name with .nonfinite before the "
                    "extension; CPU)");
    cmd->add_flag("--no-specialize", no_specialize,
                  "render with the generic shaders (same pixels; for tests and benchmarks)");
    cmd->callback([&] {
        const Clock::time_point t_command = Clock::now();
        exit_code = run_reporting_errors([&] {
            check_output_path(out_path); // refuse before rendering, not after
            std::string aov_path;
            if (!aov.empty()) {
                if (aov != "nonfinite" && aov.rfind("nonfinite=", 0) != 0)
                    throw std::runtime_error("--aov " + aov +
                                             ": the one AOV is `nonfinite` (or nonfinite=FILE)");
                if (backend == "gl") throw std::runtime_error("--aov needs the CPU back end");
                aov_path = aov.size() > 10 ? aov.substr(10) : nonfinite_aov_path(out_path);
                check_output_path(aov_path);
            }
            if (debug_nan && backend == "gl") throw std::runtime_error("--debug-nan needs the CPU back end");
            const Clock::time_point t_load = Clock::now();
            Scene scene = load_scene(scene_path);
            const double load_ms = ms_since(t_load); // the scene file and its OBJ meshes (with their normals)
            warn_bad_lights(std::cerr, scene_path, scene);
            if (!quality.empty()) apply_quality_preset(scene, *quality_preset(quality));
            if (tessellation > 0) scene.quality.tessellation = tessellation;
            if (!env_scheme.empty()) scene.quality.env_scheme = *env_scheme_from_name(env_scheme);
            RenderOptions opts;
            if (shading == "flat") opts.shading = Shading::Flat;
            if (shading == "gouraud") opts.shading = Shading::Gouraud;
            if (shading == "phong") opts.shading = Shading::Phong;
            if (samples > 0) opts.samples = samples;
            if (width > 0) opts.width = width;
            if (height > 0) opts.height = height;
            {
                const int w = opts.width.value_or(scene.image.width),
                          h = opts.height.value_or(scene.image.height);
                const int k = static_cast<int>(
                    std::lround(std::sqrt(double(opts.samples.value_or(scene.image.samples)))));
                if (std::max(w, h) * k > 16384)
                    throw std::runtime_error("the image size " + std::to_string(w) + "x" + std::to_string(h) +
                                             " at " + std::to_string(k * k) +
                                             " samples per pixel is beyond the limit: width, height "
                                             "x sqrt(samples) <= 16384 (docs/scene.md)");
            }
            opts.threads = threads;
            if (env_samples > 0) opts.env_samples = env_samples;
            if (!math.empty()) opts.math = policy_from_name(math);
            opts.cull_back = cull_back;
            opts.specialize = !no_specialize;
            opts.debug_nan = debug_nan;
            opts.nonfinite_aov = !aov_path.empty();
            // the image module (OpenImageIO) is loaded when the image is written, after the render:
            // a missing one is reported now (docs/performance.md, "Start-up", on why not earlier).
            // PNG is written in-process (libpng) and needs no module.
            if (needs_image_module(out_path) || (!aov_path.empty() && needs_image_module(aov_path)))
                check_image_backend();
            // a progress bar on stderr when it is a terminal (quiet otherwise)
            std::atomic<int> shown{-1};
            if (isatty(2) && !quiet)
                opts.progress = [&shown](int done, int total) {
                    int pct = static_cast<int>(100LL * done / total);
                    int prev = shown.load();
                    if (pct > prev && shown.compare_exchange_strong(prev, pct)) {
                        int bar = pct * 30 / 100;
                        std::fprintf(stderr, "\r[%.*s%*s] %3d%%", bar,
                                     "==============================", 30 - bar, "", pct);
                        if (done == total) std::fprintf(stderr, "\r%*s\r", 40, "");
                    }
                };
            if (backend == "gl") {
                GlRenderResult g = render_scene_gl(scene, scene_path, opts, std::cerr);
                write_image(out_path, g.image.width, g.image.height, g.image.rgb.data());
                warn_bad_pixels(std::cerr, out_path, g.image);
                if (explain)
                    for (const auto& line : g.stats.explain) std::cout << line << "\n";
                if (!quiet)
                    std::fprintf(stderr,
                                 "lobe: %s: %dx%d on %s, %zu triangles; context %.1f ms, compile %.1f ms, "
                                 "draw %.1f ms (first, with JIT)\n",
                                 out_path.c_str(), g.image.width, g.image.height, g.gl.renderer.c_str(),
                                 g.stats.triangles, g.gl.context_ms, g.gl.compile_ms, g.gl.first_draw_ms);
                return kExitOk;
            }
            // A PNG (written in-process) gets its bytes tile by tile: no float image of the frame
            // (docs/performance.md, "Whole-process specialization").
            std::unique_ptr<Srgb8Tiles> png;
            if (!needs_image_module(out_path)) {
                png = std::make_unique<Srgb8Tiles>(opts.width.value_or(scene.image.width),
                                                   opts.height.value_or(scene.image.height));
                opts.tile_pixels = [p = png.get()](const raster::TilePixels& t) { p->take(t); };
            }
            RenderResult r = render_scene(scene, scene_path, opts, std::cerr);
            const Clock::time_point t_write = Clock::now();
            if (png)
                write_png_srgb8(out_path, png->width(), png->height(), png->bytes());
            else
                write_image(out_path, r.image.width, r.image.height, r.image.rgb.data());
            if (!aov_path.empty())
                write_image(aov_path, r.nonfinite.width, r.nonfinite.height, r.nonfinite.rgb.data());
            const double write_ms = ms_since(t_write);
            warn_bad_samples(std::cerr, r.stats.numerics, debug_nan);
            if (png)
                warn_bad_pixels(std::cerr, out_path, png->nonfinite(), png->negative(),
                                size_t(png->width()) * size_t(png->height()));
            else
                warn_bad_pixels(std::cerr, out_path, r.image);
            for (const auto& report : r.stats.debug_nan) std::cerr << report;
            if (explain)
                for (const auto& line : r.stats.explain) std::cout << line << "\n";
            if (!quiet) {
                // Every stage of the command: wall-clock times, except those marked *, which are
                // summed over the worker threads (docs/rendering.md, "The summary line").
                const RenderStats& s = r.stats;
                std::fprintf(
                    stderr,
                    "lobe: %s: %dx%d, %zu triangles, %llu samples shaded, %d threads; load %.1f ms, "
                    "compile %.1f ms, meshes %.1f ms, set-up %.1f ms, raster %.1f ms*, shade %.1f ms* "
                    "(material %.1f ms*), resolve %.1f ms*, write %.1f ms; render %.1f ms, command "
                    "%.1f ms (* summed over threads)\n",
                    out_path.c_str(), r.image.width, r.image.height, s.triangles,
                    static_cast<unsigned long long>(s.frame.samples_shaded), s.frame.threads, load_ms,
                    s.compile_ms, s.mesh_ms, s.frame.setup_ms, s.frame.raster_ms, s.frame.shade_ms,
                    s.material_ms, s.frame.resolve_ms, write_ms, s.total_ms, ms_since(t_command));
            }
            return kExitOk;
        });
    });
    (void)common;
}

} // namespace lobe
