// lobe tradeoff end to end on a small scene: every requested configuration is rendered, the CSV has
// the documented columns, the reference row has zero error, the front is marked, the SVG is
// well-formed, the PNGs open, and a second run reuses the cached reference.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "runtime/image/image_io.h"
#include "runtime/scene/quality_preset.h"
#include "runtime/tradeoff/sweep.h"
#include "tests/tradeoff/xml_check.h"

namespace lobe::tradeoff {
namespace {

const char* kScene = R"({
  "image": {"width": 48, "height": 36, "samples": 1},
  "camera": {"type": "orthographic", "eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0], "height": 2.4},
  "lights": [{"type": "environment", "color": [1, 1, 1], "intensity": 1},
             {"type": "directional", "direction": [-1, -1, -1], "intensity": 2}],
  "materials": {"m": {"shader": "blinn_phong", "params": {"kd": [0.5, 0.5, 0.5], "ks": [0.4, 0.4, 0.4], "shininess": 60}}},
  "objects": [{"mesh": "sphere", "segments": 16, "rings": 8, "material": "m"}]
})";

std::string read(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    for (std::string l; std::getline(ss, l);) out.push_back(l);
    return out;
}

TEST(Sweep, WritesTheTableThePlotsAndTheErrorImages) {
    const auto dir = std::filesystem::temp_directory_path() / "lobe_sweep_test";
    std::filesystem::remove_all(dir);
    Scene scene = parse_scene(kScene, std::filesystem::temp_directory_path(), "small.json");
    TradeoffOptions opts;
    opts.runs = 1;
    opts.threads = 1;
    opts.knobs["env_samples"] = {"4", "16"};
    opts.knobs["math"] = {"exact", "fast"};
    opts.reference["env_samples"] = "256";
    opts.reference["spp"] = "4";
    std::ostringstream diag;
    TradeoffResult r = run_tradeoff(scene, "small.json", kScene, dir, opts, diag);

    // every combination asked for, plus the reference
    ASSERT_EQ(r.table.rows.size(), 5u) << diag.str();
    const auto csv = lines(read(dir / "tradeoff.csv"));
    ASSERT_EQ(csv.size(), 6u);
    EXPECT_EQ(csv[0],
              "config,env_samples,env_scheme,spp,shading,tessellation,math,time_ms,rmse,max_abs,psnr,ssim");
    for (const char* want : {"env_samples=4,", "env_samples=16,", "\"env_samples=4,math=fast\",",
                             "\"env_samples=16,math=fast\","})
        EXPECT_TRUE(std::any_of(csv.begin(), csv.end(), [&](const std::string& l) {
            return l.rfind(want, 0) == 0;
        })) << want;
    const Row& ref = r.table.rows.back();
    EXPECT_TRUE(ref.is_reference);
    EXPECT_EQ(ref.rmse, 0.0);
    EXPECT_EQ(ref.max_abs, 0.0);
    EXPECT_EQ(ref.ssim, 1.0);
    int on_front = 0;
    for (const Row& row : r.table.rows) {
        EXPECT_GT(row.time_ms, 0.0);
        if (!row.is_reference) {
            EXPECT_GT(row.rmse, 0.0) << row.config; // 4 or 16 directions are not 256
        }
        on_front += row.on_front;
    }
    EXPECT_GE(on_front, 1);
    // more directions, less error (a glossy lobe under the sky)
    auto rmse_of = [&](const std::string& name) {
        for (const Row& row : r.table.rows)
            if (row.config == name) return row.rmse;
        return -1.0;
    };
    EXPECT_LT(rmse_of("env_samples=16"), rmse_of("env_samples=4"));
    EXPECT_EQ(test::xml_problem(read(dir / "tradeoff.svg")), "");
    EXPECT_NE(read(dir / "tradeoff.md").find("| front"), std::string::npos);
    ImageData plot = read_image(dir / "tradeoff.png");
    EXPECT_GT(plot.width, 100);
    ImageData err = read_image(dir / "err_env_samples=4.png");
    EXPECT_EQ(err.width, 48);
    EXPECT_EQ(err.height, 36);

    // the reference is cached: the second run says so and gives the same errors
    TradeoffResult again = run_tradeoff(scene, "small.json", kScene, dir, opts, diag);
    EXPECT_NE(again.readings.back().find("(cached)"), std::string::npos);
    EXPECT_EQ(again.table.rows[0].rmse, r.table.rows[0].rmse);
    std::filesystem::remove_all(dir);
}

TEST(Sweep, DefaultSweepVariesOneKnobAtATime) {
    Scene scene = parse_scene(kScene, std::filesystem::temp_directory_path(), "small.json");
    Sweep sw = plan_sweep(scene, scene_config(scene), {});
    const Config base = scene_config(scene);
    for (const Config& c : sw.configs) {
        int differ = 0;
        for (const auto& [k, v] : c) differ += base.at(k) != v;
        EXPECT_LE(differ, 1);
    }
    std::vector<std::string> names;
    for (const auto& s : sw.series) names.push_back(s.name);
    EXPECT_EQ(names, (std::vector<std::string>{"env_samples", "env_scheme", "math", "shading", "spp",
                                               "tessellation"}));
}

TEST(Sweep, AGridGivesTheNumericKnobOneCurvePerValueOfTheOther) {
    Scene scene = parse_scene(kScene, std::filesystem::temp_directory_path(), "small.json");
    Sweep sw =
        plan_sweep(scene, scene_config(scene),
                   {{"env_samples", {"16", "64", "256"}}, {"env_scheme", {"lobe", "cosine", "random"}}});
    EXPECT_EQ(sw.configs.size(), 9u);
    std::map<std::string, std::vector<std::string>> curves; // series -> its env_samples in order
    for (const Series& s : sw.series)
        for (size_t i : s.rows) curves[s.name].push_back(sw.configs[i].at("env_samples"));
    const std::vector<std::string> all = {"16", "64", "256"};
    EXPECT_EQ(curves["env_samples"], all); // the base scheme (lobe)
    EXPECT_EQ(curves["env_samples (env_scheme=cosine)"], all);
    EXPECT_EQ(curves["env_samples (env_scheme=random)"], all);
    for (const Series& s : sw.series)
        if (s.name == "env_samples (env_scheme=random)") {
            EXPECT_EQ(s.knob, "env_samples");
            for (size_t i : s.rows) EXPECT_EQ(sw.configs[i].at("env_scheme"), "random");
        }
}

TEST(Sweep, PresetsAreLabelledConfigurations) {
    Scene scene = parse_scene(kScene, std::filesystem::temp_directory_path(), "small.json");
    const Config base = scene_config(scene);
    Sweep sw = plan_sweep(scene, base, {{"spp", {"1", "4"}}});
    ASSERT_EQ(sw.configs.size(), 2u);
    add_presets(sw, base);
    // the small scene has lobe's defaults, so the default preset is its base configuration
    EXPECT_EQ(sw.labels.at(0), "quality=default");
    ASSERT_EQ(sw.configs.size(), 4u);
    EXPECT_EQ(sw.labels.at(2), "quality=draft");
    EXPECT_EQ(sw.labels.at(3), "quality=final");
    EXPECT_EQ(sw.configs[2].at("math"), "fast");
    EXPECT_EQ(sw.configs[3].at("spp"), "16");
    EXPECT_EQ(sw.configs[3].at("shading"), base.at("shading"));
    Scene final_scene = apply_config(scene, sw.configs[3]);
    Scene preset_scene = scene;
    apply_quality_preset(preset_scene, *quality_preset("final"));
    EXPECT_EQ(final_scene.quality, preset_scene.quality);
    EXPECT_EQ(final_scene.image.samples, preset_scene.image.samples);
}

TEST(Sweep, BadKnobsAreErrors) {
    Scene scene = parse_scene(kScene, std::filesystem::temp_directory_path(), "small.json");
    EXPECT_THROW(plan_sweep(scene, scene_config(scene), {{"bogus", {"1"}}}), std::invalid_argument);
    EXPECT_THROW(apply_config(scene, {{"spp", "3"}}), SceneError);
    EXPECT_THROW(apply_config(scene, {{"math", "quad"}}), SceneError);
    EXPECT_THROW(apply_config(scene, {{"env_samples", "0"}}), SceneError);
    EXPECT_THROW(apply_config(scene, {{"env_scheme", "spiral"}}), SceneError);
    EXPECT_EQ(apply_config(scene, {{"env_scheme", "stratified"}}).quality.env_scheme, EnvScheme::Stratified);
}

} // namespace
} // namespace lobe::tradeoff
