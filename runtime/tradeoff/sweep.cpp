#include "runtime/tradeoff/sweep.h"

#include "runtime/io/atomic_write.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "runtime/render/scene_renderer.h"
#include "runtime/scene/quality_preset.h"
#include "runtime/tradeoff/metrics.h"
#include "runtime/tradeoff/plot_png.h"
#include "runtime/tradeoff/reading.h"
#include "runtime/tradeoff/svg.h"

namespace lobe::tradeoff {
namespace {

bool has_environment(const Scene& s) {
    for (const auto& l : s.lights)
        if (l.type == LightType::Environment) return true;
    return false;
}

double parse_number(const std::string& knob, const std::string& v) {
    size_t used = 0;
    double x = 0;
    try {
        x = std::stod(v, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != v.size() || !std::isfinite(x))
        throw SceneError("error: tradeoff: " + knob + "=" + v + " is not a number");
    return x;
}

int parse_int(const std::string& knob, const std::string& v) {
    double x = parse_number(knob, v);
    if (x != std::floor(x) || x < 1 || x > 65536)
        throw SceneError("error: tradeoff: " + knob + "=" + v + " must be a whole number in [1, 65536]");
    return static_cast<int>(x);
}

bool all_numeric(const std::vector<std::string>& vals) {
    for (const auto& v : vals) {
        char* end = nullptr;
        std::strtod(v.c_str(), &end);
        if (v.empty() || *end) return false;
    }
    return true;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
    // complete or absent, fsync'd (runtime/io/atomic_write.h)
    std::string error;
    if (!write_bytes_atomic(path.string(), {reinterpret_cast<const unsigned char*>(text.data()), text.size()},
                            &error))
        throw ImageError(error);
}

std::string file_safe(std::string s) {
    for (char& c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '=' || c == '.' || c == '_' || c == '-'))
            c = '_';
    return s;
}

} // namespace

Config scene_config(const Scene& scene) {
    Config c;
    c["env_samples"] = std::to_string(scene.quality.env_samples);
    c["env_scheme"] = std::string(env_scheme_name(scene.quality.env_scheme));
    c["spp"] = std::to_string(scene.image.samples);
    c["shading"] = to_string(scene.shading);
    c["tessellation"] = format_number(scene.quality.tessellation);
    c["math"] = std::string(policy_name(scene.quality.math));
    return c;
}

Config reference_config(const Scene& scene) {
    Config c = scene_config(scene);
    c["env_samples"] = "4096";
    c["env_scheme"] = "lobe"; // importance sampling where the material declares it, else cosine
    c["spp"] = "16";
    c["shading"] = "phong";
    c["tessellation"] = format_number(std::min(16.0, 4 * scene.quality.tessellation));
    c["math"] = "double";
    return c;
}

Scene apply_config(Scene s, const Config& c) {
    for (const auto& [k, v] : c) {
        if (k == "env_samples") {
            s.quality.env_samples = parse_int(k, v);
        } else if (k == "env_scheme") {
            auto scheme = env_scheme_from_name(v);
            if (!scheme)
                throw SceneError("error: tradeoff: env_scheme=" + v + " (schemes: " + env_scheme_names() +
                                 ")");
            s.quality.env_scheme = *scheme;
        } else if (k == "spp") {
            int n = parse_int(k, v), r = static_cast<int>(std::lround(std::sqrt(double(n))));
            if (r * r != n || n > 256)
                throw SceneError("error: tradeoff: spp=" + v + " must be a perfect square in [1, 256]");
            s.image.samples = n;
        } else if (k == "shading") {
            Shading sh = v == "flat"      ? Shading::Flat
                         : v == "gouraud" ? Shading::Gouraud
                         : v == "phong"   ? Shading::Phong
                                          : throw SceneError("error: tradeoff: shading=" + v +
                                                             " (expected flat, gouraud or phong)");
            s.shading = sh;
            for (auto& o : s.objects) o.shading.reset(); // the knob overrides every object
        } else if (k == "tessellation") {
            double t = parse_number(k, v);
            if (!(t >= 0.125 && t <= 16))
                throw SceneError("error: tradeoff: tessellation=" + v + " outside [0.125, 16]");
            s.quality.tessellation = t;
        } else if (k == "math") {
            auto m = policy_from_name(v);
            if (!m) throw SceneError("error: tradeoff: math=" + v + " (expected exact, fast or double)");
            s.quality.math = *m;
        } else {
            throw std::invalid_argument("unknown knob '" + k + "'");
        }
    }
    return s;
}

std::string config_name(const Config& c, const Config& base) {
    std::string name;
    for (auto k : knob_names) {
        auto it = c.find(std::string(k));
        auto jt = base.find(std::string(k));
        if (it == c.end() || (jt != base.end() && jt->second == it->second)) continue;
        name += (name.empty() ? "" : ",") + it->first + "=" + it->second;
    }
    return name.empty() ? "base" : name;
}

Sweep plan_sweep(const Scene& scene, const Config& base,
                 const std::map<std::string, std::vector<std::string>>& knobs) {
    for (const auto& [k, vals] : knobs)
        if (std::find(knob_names.begin(), knob_names.end(), k) == knob_names.end())
            throw std::invalid_argument("unknown knob '" + k +
                                        "' (knobs: env_samples, env_scheme, spp, "
                                        "shading, tessellation, math)");
    std::map<std::string, std::vector<std::string>> axes = knobs;
    if (axes.empty()) {
        if (has_environment(scene)) {
            axes["env_samples"] = {"16", "64", "256", "1024"};
            axes["env_scheme"] = env_scheme_list();
        }
        axes["spp"] = {"1", "4", "16"};
        axes["shading"] = {"flat", "gouraud", "phong"};
        axes["tessellation"] = {"0.5", "1", "2"};
        axes["math"] = {"exact", "fast", "double"};
        for (auto& [k, vals] : axes) // the scene's own value is on every axis
            if (std::find(vals.begin(), vals.end(), base.at(k)) == vals.end()) vals.push_back(base.at(k));
    }
    Sweep sw;
    auto add = [&](const Config& c) {
        auto it = std::find(sw.configs.begin(), sw.configs.end(), c);
        if (it != sw.configs.end()) return static_cast<size_t>(it - sw.configs.begin());
        sw.configs.push_back(c);
        return sw.configs.size() - 1;
    };
    if (knobs.empty()) {
        add(base);
        for (const auto& [k, vals] : axes)
            for (const auto& v : vals) {
                Config c = base;
                c[k] = v;
                add(c);
            }
    } else { // every combination of the values asked for
        std::vector<Config> combos{base};
        for (const auto& [k, vals] : axes) {
            std::vector<Config> next;
            for (const auto& c : combos)
                for (const auto& v : vals) {
                    Config d = c;
                    d[k] = v;
                    next.push_back(d);
                }
            combos = std::move(next);
        }
        for (const auto& c : combos) add(c);
    }
    // one series per knob: the configurations that differ from the base in that knob only
    for (const auto& [k, vals] : axes) {
        Series s{k, {}};
        for (size_t i = 0; i < sw.configs.size(); ++i) {
            bool only_k = true;
            for (const auto& [kk, vv] : sw.configs[i])
                if (kk != k && base.at(kk) != vv) only_k = false;
            if (only_k) s.rows.push_back(i);
        }
        std::vector<std::string> values;
        for (size_t i : s.rows) values.push_back(sw.configs[i].at(k));
        if (all_numeric(values))
            std::stable_sort(s.rows.begin(), s.rows.end(), [&, &k = k](size_t a, size_t b) {
                return std::stod(sw.configs[a].at(k)) < std::stod(sw.configs[b].at(k));
            });
        if (s.rows.size() > 1) sw.series.push_back(std::move(s));
    }
    // a grid of a numeric knob and another one: the numeric knob's curve at every other value of the
    // second ("env_samples (env_scheme=random)"), so each scheme gets its own convergence reading
    if (!knobs.empty())
        for (const auto& [k, vals] : axes) {
            if (!all_numeric(vals)) continue;
            for (const auto& [c, cvals] : axes)
                for (const auto& v : cvals) {
                    if (c == k || v == base.at(c)) continue;
                    Series s{k + " (" + c + "=" + v + ")", {}, k};
                    for (size_t i = 0; i < sw.configs.size(); ++i) {
                        bool on = sw.configs[i].at(c) == v;
                        for (const auto& [kk, vv] : sw.configs[i])
                            if (kk != k && kk != c && base.at(kk) != vv) on = false;
                        if (on) s.rows.push_back(i);
                    }
                    std::stable_sort(s.rows.begin(), s.rows.end(), [&, &k = k](size_t a, size_t b) {
                        return std::stod(sw.configs[a].at(k)) < std::stod(sw.configs[b].at(k));
                    });
                    if (s.rows.size() > 1) sw.series.push_back(std::move(s));
                }
        }
    return sw;
}

void add_presets(Sweep& sw, const Config& base) {
    for (const QualityPreset& p : quality_presets()) {
        Config c = base;
        c["env_samples"] = std::to_string(p.env_samples);
        c["env_scheme"] = std::string(env_scheme_name(p.env_scheme));
        c["spp"] = std::to_string(p.spp);
        c["tessellation"] = format_number(p.tessellation);
        c["math"] = std::string(policy_name(p.math));
        auto it = std::find(sw.configs.begin(), sw.configs.end(), c);
        size_t i = static_cast<size_t>(it - sw.configs.begin());
        if (it == sw.configs.end()) sw.configs.push_back(c);
        sw.labels[i] = "quality=" + std::string(p.name);
    }
}

Measured measure(const Scene& scene, const std::string& scene_name, int runs, int threads,
                 std::ostream& diag) {
    RenderOptions ro;
    ro.threads = threads;
    SceneRenderer r(scene, scene_name, ro, diag);
    raster::Framebuffer fb;
    std::vector<double> times;
    for (int i = 0; i < std::max(1, runs); ++i) {
        auto t0 = std::chrono::steady_clock::now();
        r.render(fb);
        times.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(times.begin(), times.end());
    Measured m;
    m.time_ms = times[times.size() / 2];
    m.image.width = fb.width;
    m.image.height = fb.height;
    m.image.rgb.assign(fb.rgb.begin(), fb.rgb.end());
    return m;
}

TradeoffResult run_tradeoff(const Scene& scene, const std::string& scene_name, const std::string& scene_text,
                            const std::filesystem::path& dir, const TradeoffOptions& opts,
                            std::ostream& diag) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw ImageError(dir.string() + ": cannot create the folder: " + ec.message());

    const Config base = scene_config(scene);
    Config ref_cfg = reference_config(scene);
    for (const auto& [k, v] : opts.reference) ref_cfg[k] = v;
    Sweep sw = plan_sweep(scene, base, opts.knobs);
    if (opts.presets) add_presets(sw, base);
    const int total = static_cast<int>(sw.configs.size()) + 1;
    auto progress = [&](int done, const std::string& what) {
        if (opts.progress) opts.progress(done, total, what);
    };

    // The reference, cached in the folder with what it was made from.
    TradeoffResult out;
    Measured ref;
    nlohmann::json key = {{"scene", scene_text}, {"reference", ref_cfg}, {"version", 1}};
    const fs::path ref_img = dir / "reference.exr", ref_json = dir / "reference.json";
    bool cached = false;
    if (fs::exists(ref_img) && fs::exists(ref_json)) {
        std::ifstream in(ref_json);
        nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
        if (!j.is_discarded() && j.value("key", nlohmann::json()) == key) {
            ref.image = read_image(ref_img);
            ref.time_ms = j.value("time_ms", 0.0);
            cached = true;
        }
    }
    progress(0, cached ? "reference (cached)" : "reference");
    if (!cached) {
        ref = measure(apply_config(scene, ref_cfg), scene_name, 1, opts.threads, diag);
        write_image(ref_img, ref.image);
        write_text(ref_json, nlohmann::json{{"key", key}, {"time_ms", ref.time_ms}}.dump(2) + "\n");
    }
    out.files = {"reference.exr", "reference.json"};

    std::vector<Measured> images;
    for (size_t i = 0; i < sw.configs.size(); ++i) {
        auto label = sw.labels.find(i);
        const std::string name = label != sw.labels.end() ? label->second : config_name(sw.configs[i], base);
        progress(static_cast<int>(i) + 1, name);
        Measured m = measure(apply_config(scene, sw.configs[i]), scene_name, opts.runs, opts.threads, diag);
        ErrorMetrics e = measure_error(m.image, ref.image);
        Row row;
        row.config = name;
        row.knobs = sw.configs[i];
        row.time_ms = m.time_ms;
        row.rmse = e.rmse, row.max_abs = e.max_abs, row.psnr = e.psnr, row.ssim = e.ssim;
        out.table.rows.push_back(row);
        images.push_back(std::move(m));
    }
    {
        Row row;
        row.config = "reference";
        row.knobs = ref_cfg;
        row.time_ms = ref.time_ms;
        ErrorMetrics e = measure_error(ref.image, ref.image);
        row.rmse = e.rmse, row.max_abs = e.max_abs, row.psnr = e.psnr, row.ssim = e.ssim;
        row.is_reference = true;
        out.table.rows.push_back(row);
    }
    progress(total, "report");
    mark_front(out.table);
    out.series = sw.series;

    // false-colour error images on one scale: the largest error of the sweep
    double scale = 0;
    for (const auto& r : out.table.rows)
        if (!r.is_reference && std::isfinite(r.max_abs)) scale = std::max(scale, r.max_abs);
    for (size_t i = 0; i < images.size(); ++i) {
        const std::string f = "err_" + file_safe(out.table.rows[i].config) + ".png";
        write_image(dir / f, error_image(images[i].image, ref.image, ErrorScale{scale}));
        out.files.push_back(f);
    }
    for (const auto& s : out.series) out.readings.push_back(knob_reading(out.table, s));
    out.readings.push_back("error images: |image - reference| (largest channel), viridis from 0 to " +
                           format_number(scale) + "; reference: " + config_name(ref_cfg, {}) +
                           (cached ? " (cached)" : ""));
    write_text(dir / "tradeoff.csv", write_csv(out.table));
    write_text(dir / "tradeoff.md", write_markdown(out.table, out.readings));
    write_text(dir / "tradeoff.svg", write_svg(out.table, out.series));
    write_plot_png(out.table, out.series, dir / "tradeoff.png");
    for (const char* f : {"tradeoff.csv", "tradeoff.md", "tradeoff.svg", "tradeoff.png"})
        out.files.push_back(f);
    return out;
}

} // namespace lobe::tradeoff
