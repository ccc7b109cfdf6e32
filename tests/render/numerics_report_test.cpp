// Never silent about bad colours: the per-material counts of NaN, Inf and negative samples
// (RenderStats::numerics), --debug-nan's origin op and line, the nonfinite AOV and the scene's
// negative_radiance option (docs/debugging.md).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "runtime/render/scene_renderer.h"
#include "tests/temp_dir.h"

namespace lobe::test {
namespace {

// A material file in `dir` and a scene that shows it on a sphere lit head-on (plus a lambert sphere).
struct Planted {
    TempDir dir{"lobe_numerics"};
    std::string scene_text(const std::string& material, const std::string& light_color = "[1, 1, 1]",
                           const std::string& top = "") {
        std::ofstream(dir.path / "m.lobe") << material;
        return "{ " + top + R"( "image": { "width": 24, "height": 12 },
  "camera": { "type": "orthographic", "eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0], "height": 2.2 },
  "lights": [ { "type": "directional", "direction": [0, 0, -1], "color": )" +
               light_color + R"(, "intensity": 20 } ],
  "materials": { "bad": { "shader": "m.lobe" }, "good": { "shader": "lambert" } },
  "objects": [ { "mesh": "sphere", "material": "bad", "transform": { "translate": [-1.05, 0, 0] } },
               { "mesh": "sphere", "material": "good", "transform": { "translate": [1.05, 0, 0] } } ] })";
    }
    RenderResult render(const std::string& json, RenderOptions o = {}) {
        Scene scene = parse_scene(json, dir.path, "t.json");
        std::ostringstream diag;
        RenderResult r = render_scene(scene, "t.json", o, diag);
        EXPECT_EQ(diag.str(), "");
        return r;
    }
};

const MaterialNumerics& of(const RenderStats& s, const std::string& key) {
    for (const auto& n : s.numerics)
        if (n.material == key) return n;
    throw std::runtime_error("no numerics for " + key);
}

// `lines` blank lines before the material move every op down by as many lines
std::string negative_lobe(int lines) {
    return std::string(size_t(lines), '\n') + R"(material neg {
    param float ks = 0.8 in [0, 1];
    color brdf(vec3 L, vec3 V, vec3 N) {
        float c = dot(N, V);
        float g = 0.3 - ks * c;
        return color(g);
    }
}
)";
}

std::string overflow_lobe(int lines) {
    return std::string(size_t(lines), '\n') + R"(material big {
    color brdf(vec3 L, vec3 V, vec3 N) {
        float c = dot(N, V) + 0.5;
        float e = 1e30 * c;
        float x = e * 1e30;
        return color(x - x);
    }
}
)";
}

std::string exp_lobe(int lines) {
    return std::string(size_t(lines), '\n') + R"(material ex {
    color brdf(vec3 L, vec3 V, vec3 N) {
        float k = 100.0 * dot(N, L);
        float e = exp(k);
        return color(0.5) + color(e - e);
    }
}
)";
}

// "m.lobe:LINE:COL: warning: WHAT: `OP` ..." in the report
std::smatch located(const std::string& report) {
    std::smatch m;
    std::regex re(R"(m\.lobe:(\d+):(\d+): warning: ([a-z -]+): `([a-z_0-9]+)`)");
    EXPECT_TRUE(std::regex_search(report, m, re)) << report;
    return m;
}

TEST(NumericsReport, CountsNegativeSamplesPerMaterial) {
    Planted p;
    RenderResult r = p.render(p.scene_text(negative_lobe(0)));
    const MaterialNumerics& bad = of(r.stats, "bad");
    EXPECT_GT(bad.negative, 0u);
    EXPECT_EQ(bad.nan + bad.inf, 0u);
    EXPECT_GT(bad.shaded, bad.negative); // the rim (N.V small) stays positive
    const MaterialNumerics& good = of(r.stats, "good");
    EXPECT_GT(good.shaded, 0u);
    EXPECT_FALSE(good.any());
    EXPECT_TRUE(r.stats.debug_nan.empty()); // only with the option
}

TEST(NumericsReport, AnOverflowingLightIsCountedForEveryMaterialItLights) {
    Planted p;
    RenderResult r = p.render(p.scene_text(negative_lobe(0), "[3e38, 3e38, 3e38]"));
    EXPECT_GT(of(r.stats, "good").inf, 0u);
    EXPECT_GT(of(r.stats, "bad").inf, 0u);
}

TEST(NumericsReport, DebugNanNamesTheSubtractionThatGoesNegative) {
    RenderOptions o;
    o.debug_nan = true;
    for (int shift : {0, 3}) {
        Planted p;
        RenderResult r = p.render(p.scene_text(negative_lobe(shift)), o);
        ASSERT_EQ(r.stats.debug_nan.size(), 1u);
        const std::string& rep = r.stats.debug_nan[0];
        EXPECT_NE(rep.find("material 'bad' (neg): pixel ("), std::string::npos) << rep;
        std::smatch m = located(rep);
        EXPECT_EQ(std::stoi(m[1]), 5 + shift) << rep;
        EXPECT_EQ(std::stoi(m[2]), 23) << rep;
        EXPECT_EQ(m[3], "the negative value starts here");
        EXPECT_EQ(m[4], "sub");
        EXPECT_NE(rep.find("from 0.3, "), std::string::npos) << rep; // the operands
    }
}

TEST(NumericsReport, DebugNanNamesTheMultiplyThatOverflows) {
    RenderOptions o;
    o.debug_nan = true;
    for (int shift : {0, 2}) {
        Planted p;
        RenderResult r = p.render(p.scene_text(overflow_lobe(shift)), o);
        ASSERT_EQ(r.stats.debug_nan.size(), 1u);
        EXPECT_GT(of(r.stats, "bad").nan, 0u);
        std::smatch m = located(r.stats.debug_nan[0]);
        EXPECT_EQ(std::stoi(m[1]), 5 + shift) << r.stats.debug_nan[0]; // e * 1e30, not x - x
        EXPECT_EQ(m[3], "the first non-finite value");
        EXPECT_EQ(m[4], "mul");
    }
}

TEST(NumericsReport, DebugNanNamesTheExpThatOverflows) {
    RenderOptions o;
    o.debug_nan = true;
    o.specialize = false; // the generic shader: the light comes through the light loop
    for (int shift : {0, 4}) {
        Planted p;
        RenderResult r = p.render(p.scene_text(exp_lobe(shift)), o);
        ASSERT_EQ(r.stats.debug_nan.size(), 1u);
        std::smatch m = located(r.stats.debug_nan[0]);
        EXPECT_EQ(std::stoi(m[1]), 4 + shift) << r.stats.debug_nan[0];
        EXPECT_EQ(m[4], "exp");
    }
}

TEST(NumericsReport, TheAovMarksExactlyTheBadPixels) {
    Planted p;
    RenderOptions o;
    o.nonfinite_aov = true;
    RenderResult r = p.render(p.scene_text(negative_lobe(0)), o);
    ASSERT_EQ(r.nonfinite.width, r.image.width);
    ASSERT_EQ(r.nonfinite.rgb.size(), r.image.rgb.size());
    size_t marked = 0;
    for (size_t i = 0; i < r.image.rgb.size(); i += 3) {
        const bool neg = r.image.rgb[i] < 0 || r.image.rgb[i + 1] < 0 || r.image.rgb[i + 2] < 0;
        EXPECT_EQ(r.nonfinite.rgb[i + 2] == 1.0f, neg) << i / 3;
        EXPECT_EQ(r.nonfinite.rgb[i], 0.0f);
        marked += neg;
    }
    EXPECT_EQ(marked, of(r.stats, "bad").negative); // one sample per pixel
}

TEST(NumericsReport, ClampingNegativeRadianceKeepsNaN) {
    Planted p;
    RenderResult keep = p.render(p.scene_text(negative_lobe(0)));
    RenderResult clamp =
        p.render(p.scene_text(negative_lobe(0), "[1, 1, 1]", R"("negative_radiance": "clamp",)"));
    EXPECT_EQ(of(clamp.stats, "bad").negative, 0u);
    size_t zeroed = 0;
    for (size_t i = 0; i < keep.image.rgb.size(); ++i) {
        const float k = keep.image.rgb[i], c = clamp.image.rgb[i];
        if (k < 0) {
            EXPECT_EQ(c, 0.0f);
            ++zeroed;
        } else {
            EXPECT_EQ(k, c); // nothing else moves
        }
    }
    EXPECT_GT(zeroed, 0u);
    RenderResult nan =
        p.render(p.scene_text(overflow_lobe(0), "[1, 1, 1]", R"("negative_radiance": "clamp",)"));
    EXPECT_GT(of(nan.stats, "bad").nan, 0u);
}

} // namespace
} // namespace lobe::test
