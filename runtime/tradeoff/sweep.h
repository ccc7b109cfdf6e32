// The measuring side of `lobe tradeoff`: a scene rendered under many quality configurations, each
// timed (median of K frames of a prepared SceneRenderer) and compared with a reference rendered at
// the highest setting of every knob in the double policy. The report side is report.h and friends.
#pragma once
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "runtime/image/image_io.h"
#include "runtime/scene/scene.h"
#include "runtime/tradeoff/report.h"

namespace lobe::tradeoff {

// One configuration: a value for each knob (names as report.h's knob_names), as text.
using Config = std::map<std::string, std::string>;

// The scene's own settings of every knob it has.
Config scene_config(const Scene& scene);
// The reference: double, env_samples 4096 of the lobe scheme, spp 16, phong, tessellation 4 x the scene's.
Config reference_config(const Scene& scene);
// Applies a configuration to a copy of the scene. Throws SceneError for a bad knob value.
Scene apply_config(Scene scene, const Config& c);
// "env_samples=64,spp=4"-style name listing the knobs that differ from `base` ("base" if none).
std::string config_name(const Config& c, const Config& base);

struct Sweep {
    std::vector<Config> configs;
    std::map<size_t, std::string> labels; // configs named otherwise than by config_name ("quality=draft")
    std::vector<Series> series;           // per knob: the configurations that vary only that knob
};
// `knobs`: knob -> values. Empty: every knob the scene can vary, swept alone around `base`. One knob
// or several: every combination of the values given (the other knobs at `base`).
// Throws std::invalid_argument for an unknown knob.
Sweep plan_sweep(const Scene& scene, const Config& base,
                 const std::map<std::string, std::vector<std::string>>& knobs);
// Adds each --quality preset as a configuration labelled "quality=NAME" (the shading rate stays the
// base's); a preset equal to a planned configuration only labels it.
void add_presets(Sweep& sweep, const Config& base);

struct Measured {
    ImageData image;
    double time_ms = 0; // median frame time
};
// Renders `scene` `runs` times with a prepared renderer; the image of the last frame.
Measured measure(const Scene& scene, const std::string& scene_name, int runs, int threads,
                 std::ostream& diag);

struct TradeoffOptions {
    int runs = 3;
    int threads = 0;
    std::map<std::string, std::vector<std::string>> knobs;
    Config reference;     // overrides of the reference's knobs
    bool presets = false; // also the --quality presets (runtime/scene/quality_preset.h), as "quality=NAME"
    std::function<void(int done, int total, const std::string& what)> progress;
};
struct TradeoffResult {
    Table table;
    std::vector<Series> series;
    std::vector<std::string> readings;
    std::vector<std::string> files; // written, relative to the output folder
};
// Runs the sweep and writes tradeoff.csv, tradeoff.md, tradeoff.svg, tradeoff.png, err_<config>.png
// and the cached reference (reference.exr + reference.json) into `dir`.
TradeoffResult run_tradeoff(const Scene& scene, const std::string& scene_name, const std::string& scene_text,
                            const std::filesystem::path& dir, const TradeoffOptions& opts,
                            std::ostream& diag);

} // namespace lobe::tradeoff
