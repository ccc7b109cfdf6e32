// Shading rates, light types, determinism and bad material bindings of the CPU renderer.
#include <cstring>
#include <set>
#include <tuple>

#include "tests/render/render_util.h"

namespace lobe {
namespace {

const char* kGlossy = R"({ "image": { "width": 96, "height": 96 },
  "camera": { "type": "perspective", "eye": [0, 0, 4], "target": [0, 0, 0], "fov": 35 },
  "lights": [ { "type": "directional", "direction": [-0.3, -0.2, -1], "intensity": 3 },
              { "type": "ambient", "color": [0.02, 0.02, 0.02] } ],
  "materials": { "m": { "shader": "blinn_phong", "params": { "kd": [0.3, 0.3, 0.6], "ks": [1, 1, 1], "shininess": 200 } } },
  "objects": [ { "mesh": "sphere", "segments": 10, "rings": 5, "material": "m" } ] })";

float max_red(const RenderResult& r) {
    float m = 0;
    for (size_t i = 0; i < r.image.rgb.size(); i += 3) m = std::max(m, r.image.rgb[i]);
    return m;
}

TEST(ShadingRates, GouraudMissesAHighlightInsideAFaceThatPhongShows) {
    RenderOptions phong, gouraud;
    phong.shading = Shading::Phong;
    gouraud.shading = Shading::Gouraud;
    float p = max_red(test::render_json(kGlossy, phong));
    float g = max_red(test::render_json(kGlossy, gouraud));
    EXPECT_GT(p, 2.0f * g) << "phong " << p << ", gouraud " << g;
}

TEST(ShadingRates, FlatGivesOneColourPerFace) {
    RenderOptions flat;
    flat.shading = Shading::Flat;
    RenderResult r = test::render_json(kGlossy, flat);
    std::set<std::tuple<float, float, float>> colours;
    for (size_t i = 0; i < r.image.rgb.size(); i += 3)
        colours.insert({r.image.rgb[i], r.image.rgb[i + 1], r.image.rgb[i + 2]});
    EXPECT_LE(colours.size(), 10u * 5u * 2u + 1u); // at most one per triangle, plus the background
    EXPECT_GT(colours.size(), 10u);
}

TEST(ShadingRates, AllRatesAgreeOnAConstantMaterial) {
    // an unlit constant: every rate must give the same colour everywhere the sphere covers
    const char* scene = R"({ "image": { "width": 32, "height": 32 },
  "camera": { "type": "perspective", "eye": [0, 0, 4], "target": [0, 0, 0], "fov": 35 },
  "lights": [ { "type": "ambient", "color": [0.25, 0.5, 1.0] } ],
  "materials": { "m": { "shader": "lambert", "params": { "kd": [1, 1, 1] } } },
  "objects": [ { "mesh": "sphere", "segments": 12, "rings": 6, "material": "m" } ] })";
    for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        RenderOptions o;
        o.shading = s;
        RenderResult r = test::render_json(scene, o);
        glm::vec3 c = r.image.at(16, 16);
        EXPECT_NEAR(c.x, 0.25f, 1e-6);
        EXPECT_NEAR(c.y, 0.5f, 1e-6);
        EXPECT_NEAR(c.z, 1.0f, 1e-6);
    }
}

TEST(Determinism, ImagesAreBitIdenticalForAnyThreadCount) {
    std::string scene = R"({ "image": { "width": 120, "height": 90, "samples": 4 },
  "camera": { "type": "perspective", "eye": [0, 1, 4], "target": [0, 0, 0], "fov": 40 },
  "lights": [ { "type": "point", "position": [2, 2, 2], "intensity": 20 },
              { "type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "angle": 30, "intensity": 10 },
              { "type": "directional", "direction": [1, -1, 0], "intensity": 0.5 },
              { "type": "environment", "intensity": 0.1 } ],
  "materials": { "a": { "shader": "phong_classic" }, "b": { "shader": "blinn_phong_exact" },
                 "c": { "shader": "materials/toon.lobe" } },
  "objects": [ { "mesh": "sphere", "segments": 32, "rings": 16, "material": "a", "transform": { "translate": [-1, 0, 0] } },
               { "mesh": "torus", "material": "b", "transform": { "translate": [1, 0, 0] } },
               { "mesh": "plane", "size": 6, "material": "c", "shading": "gouraud", "transform": { "translate": [0, -1, 0] } } ] })";
    raster::PixelBuffer first;
    for (int t : {1, 2, 3, 7}) {
        RenderOptions o;
        o.threads = t;
        Scene sc = parse_scene(scene, std::string(LOBE_SOURCE_DIR) + "/examples", "t.json");
        std::ostringstream diag;
        RenderResult r = render_scene(sc, "t.json", o, diag);
        if (first.empty())
            first = r.image.rgb;
        else
            EXPECT_TRUE(r.image.rgb == first) << t << " threads";
        for (float v : r.image.rgb) ASSERT_TRUE(std::isfinite(v));
    }
}

TEST(Lights, SpotIsDarkOutsideItsCone) {
    const char* scene = R"({ "image": { "width": 65, "height": 65 },
  "camera": { "type": "orthographic", "eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, 0, -1], "height": 8 },
  "lights": [ { "type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "angle": 30, "inner_angle": 20, "intensity": 4 } ],
  "materials": { "m": { "shader": "lambert", "params": { "kd": [1, 1, 1] } } },
  "objects": [ { "mesh": "plane", "size": 8, "material": "m" } ] })";
    RenderResult r = test::render_json(scene);
    EXPECT_NEAR(r.image.at(32, 32).x, 4.0 / 4.0 / 3.14159265, 1e-4); // below the light: I / d^2 / pi
    EXPECT_EQ(r.image.at(2, 32).x, 0.0f);                            // far outside the cone
}

TEST(Materials, SceneParametersAreCheckedAgainstTheMaterial) {
    auto error_of = [](const std::string& params, const std::string& shader = "blinn_phong") {
        std::string json =
            R"({ "camera": { "eye": [0, 0, 5] }, "lights": [], "materials": { "m": { "shader": ")" + shader +
            R"(", "params": )" + params + R"( } }, "objects": [ { "mesh": "sphere", "material": "m" } ] })";
        try {
            Scene s = parse_scene(json, LOBE_SOURCE_DIR, "s.json");
            std::ostringstream diag;
            render_scene(s, "s.json", {}, diag);
        } catch (const SceneError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(error_of(R"({ "shinyness": 3 })"), "s.json: error: /materials/m/params/shinyness: material "
                                                 "'blinn_phong' has no parameter 'shinyness'; did you "
                                                 "mean 'shininess'? (parameters: kd, ks, shininess)");
    EXPECT_EQ(
        error_of(R"({ "shininess": 20000 })"),
        "s.json: error: /materials/m/params/shininess: 20000 is outside the range [1.0, 10000.0] (parameter "
        "'shininess' of material 'blinn_phong' is float)");
    EXPECT_EQ(
        error_of(R"({ "kd": 0.5 })"),
        "s.json: error: /materials/m/params/kd: expected an array of 3 numbers (write [x, x, x] for a grey) "
        "(parameter 'kd' of material 'blinn_phong' is vec3)");
    // a bound that float cannot represent (0.001): the scene may give the bound itself, as written
    const std::string ward = "examples/materials/ward_brushed.lobe";
    EXPECT_EQ(error_of(R"({ "alpha_b": 0.001, "alpha_t": 1 })", ward), "no error");
    EXPECT_EQ(
        error_of(R"({ "alpha_b": 0.000999 })", ward),
        "s.json: error: /materials/m/params/alpha_b: 0.000999 is outside the range [0.001, 1.0] (parameter "
        "'alpha_b' of material 'ward_brushed' is float)");
    // a parameter without a range: a value beyond float's range is refused, not bound as inf
    EXPECT_EQ(error_of(R"({ "k": 1e39 })", "tests/render_gl/reassociation.lobe"),
              "s.json: error: /materials/m/params/k: 1e+39 does not fit in a 32-bit float (the largest is "
              "3.40282347e38) (parameter 'k' of material 'reassociation' is float)");
    EXPECT_EQ(error_of(R"({ "k": 3e38 })", "tests/render_gl/reassociation.lobe"), "no error");
    EXPECT_EQ(error_of(R"({})", "blin_phong"), "s.json: error: /materials/m/shader: no stdlib material named "
                                               "'blin_phong'; did you mean 'blinn_phong'?");
}

// A prepared scene drawn again and again into one framebuffer: every frame writes every pixel (shaded
// or background) and equals the one-shot render, for every shading rate and for supersampling.
TEST(SceneRenderer, FramesIntoAReusedFramebufferEqualAFreshRender) {
    const char* json = R"({ "image": { "width": 70, "height": 50, "background": [0.1, 0.2, 0.3] },
  "camera": { "type": "perspective", "eye": [0, 0, 4], "target": [0, 0, 0], "fov": 35 },
  "lights": [ { "type": "point", "position": [2, 2, 3], "intensity": 10 } ],
  "materials": { "m": { "shader": "phong_classic" } },
  "objects": [ { "mesh": "sphere", "segments": 12, "rings": 6, "material": "m" } ] })";
    Scene scene = parse_scene(json, LOBE_SOURCE_DIR, "t.json");
    for (int samples : {1, 4})
        for (Shading shading : {Shading::Phong, Shading::Gouraud, Shading::Flat}) {
            RenderOptions o;
            o.samples = samples;
            o.shading = shading;
            std::ostringstream diag;
            RenderResult fresh = render_scene(scene, "t.json", o, diag);
            SceneRenderer renderer(scene, "t.json", o, diag);
            raster::Framebuffer fb;
            fb.width = 70, fb.height = 50;
            fb.rgb.assign(70 * 50 * 3, std::nanf("")); // whatever the last user left there
            for (int frame = 0; frame < 3; ++frame) {
                RenderStats st = renderer.render(fb);
                EXPECT_EQ(st.frame.samples_shaded, fresh.stats.frame.samples_shaded);
                ASSERT_EQ(fb.rgb.size(), fresh.image.rgb.size());
                EXPECT_EQ(std::memcmp(fb.rgb.data(), fresh.image.rgb.data(), fb.rgb.size() * sizeof(float)),
                          0)
                    << "samples " << samples << ", frame " << frame;
            }
            EXPECT_EQ(fb.at(0, 0), glm::vec3(0.1f, 0.2f, 0.3f));
        }
}

} // namespace
} // namespace lobe
