// Every scene of examples/scenes/ (globbed at run time) renders at a reduced size without a SceneError
// or a diagnostic, to a finite, not-all-background image; and the claims the scene files document
// are checked where that is cheap (one test per claim, on the same reduced renders).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "tests/render/render_util.h"

namespace lobe {
namespace {

namespace fs = std::filesystem;

const fs::path kScenes = fs::path(LOBE_SOURCE_DIR) / "examples" / "scenes";
constexpr int kWidth = 96; // the reduced width; the height keeps the scene's aspect ratio

std::vector<std::string> scene_names() {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(kScenes, ec))
        if (e.is_regular_file() && e.path().extension() == ".json") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

struct Rendered {
    Scene scene;
    RenderResult result;
    std::string diag;
};

// Renders examples/scenes/NAME.json at kWidth x (aspect-preserving height), once per process.
const Rendered& render_example(const std::string& name) {
    static std::map<std::string, Rendered> cache;
    auto it = cache.find(name);
    if (it != cache.end()) return it->second;
    Rendered r;
    r.scene = load_scene(kScenes / (name + ".json"));
    RenderOptions o;
    o.width = kWidth;
    o.height = std::max(8, int(std::lround(double(kWidth) * r.scene.image.height / r.scene.image.width)));
    std::ostringstream diag;
    r.result = render_scene(r.scene, name + ".json", o, diag);
    r.diag = diag.str();
    return cache.emplace(name, std::move(r)).first->second;
}

// The screen-space disc of a sphere object (centre = its translate, radius = radius * scale.x).
struct Disc {
    float x, y, r;
};
Disc disc_of(const Scene& s, const Object& o, int w, int h) {
    glm::mat4 vp = s.camera.projection(float(w) / float(h)) * s.camera.view();
    auto to_pixel = [&](glm::vec3 p) {
        glm::vec4 c = vp * glm::vec4(p, 1.0f);
        return glm::vec2((c.x / c.w + 1.0f) * 0.5f * float(w), (1.0f - c.y / c.w) * 0.5f * float(h));
    };
    glm::vec3 centre = o.transform.translate;
    float radius = o.params.radius * std::abs(o.transform.scale.x);
    glm::vec3 up =
        glm::normalize(glm::cross(glm::cross(s.camera.forward(), s.camera.up), s.camera.forward()));
    glm::vec2 c = to_pixel(centre), e = to_pixel(centre + radius * up);
    return {c.x, c.y, glm::length(e - c)};
}

// Pixels whose centre lies within `frac` of the disc's radius.
std::vector<glm::vec3> pixels_in(const RenderResult& r, Disc d, float frac) {
    std::vector<glm::vec3> out;
    for (int y = 0; y < r.image.height; ++y)
        for (int x = 0; x < r.image.width; ++x) {
            float dx = float(x) + 0.5f - d.x, dy = float(y) + 0.5f - d.y;
            if (dx * dx + dy * dy <= frac * frac * d.r * d.r) out.push_back(r.image.at(x, y));
        }
    return out;
}

float luminance(glm::vec3 c) {
    return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z;
}
float max_luminance(const std::vector<glm::vec3>& px) {
    float m = 0;
    for (auto c : px) m = std::max(m, luminance(c));
    return m;
}

// The objects of a scene that use material `key`, in file order.
std::vector<const Object*> objects_with(const Scene& s, const std::string& key) {
    std::vector<const Object*> v;
    for (const auto& o : s.objects)
        if (o.material == key) v.push_back(&o);
    return v;
}

// ---------------------------------------------------------------------------------------------------
// Every scene

class ExampleScene : public ::testing::TestWithParam<std::string> {};

TEST_P(ExampleScene, RendersFiniteAndNotBlack) {
    const std::string name = GetParam();
    const Rendered* r = nullptr;
    try {
        r = &render_example(name);
    } catch (const SceneError& e) {
        FAIL() << "SceneError: " << e.what();
    }
    EXPECT_EQ(r->diag, "") << name;
    const auto& img = r->result.image;
    ASSERT_EQ(img.width, kWidth);
    ASSERT_EQ(img.rgb.size(), size_t(img.width) * size_t(img.height) * 3);
    size_t non_finite = 0, lit = 0;
    glm::vec3 bg = r->scene.image.background;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            glm::vec3 c = img.at(x, y);
            if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z))
                ++non_finite;
            else if (std::max({c.x, c.y, c.z}) > 0.02f && glm::length(c - bg) > 0.02f)
                ++lit;
        }
    EXPECT_EQ(non_finite, 0u) << name << ": pixels with NaN or Inf";
    EXPECT_GT(lit, size_t(img.width) * size_t(img.height) / 50)
        << name << ": (almost) nothing but background";
    EXPECT_GT(r->result.stats.triangles, 0u);
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleScene, ::testing::ValuesIn(scene_names()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

TEST(Examples, TheDocumentedScenesExist) {
    std::vector<std::string> names = scene_names();
    std::set<std::string> have(names.begin(), names.end());
    for (const char* n : {"shading_rates", "phong_vs_blinn", "three_lights", "lambert_sky", "obj_mesh",
                          "materials", "microfacet", "brdf"})
        EXPECT_TRUE(have.count(n)) << "examples/scenes/" << n << ".json is missing";
}

// ---------------------------------------------------------------------------------------------------
// The claims of the individual scenes

// Flat, Gouraud and Phong spheres left to right: Gouraud misses the highlight in the middle of a facet.
TEST(Examples, ShadingRatesGouraudMissesTheHighlight) {
    const Rendered& r = render_example("shading_rates");
    const auto& objs = r.scene.objects;
    ASSERT_EQ(objs.size(), 3u);
    ASSERT_EQ(r.scene.shading_of(objs[0]), Shading::Flat);
    ASSERT_EQ(r.scene.shading_of(objs[1]), Shading::Gouraud);
    ASSERT_EQ(r.scene.shading_of(objs[2]), Shading::Phong);
    const auto& res = r.result;
    float flat =
        max_luminance(pixels_in(res, disc_of(r.scene, objs[0], res.image.width, res.image.height), 1.0f));
    float gouraud =
        max_luminance(pixels_in(res, disc_of(r.scene, objs[1], res.image.width, res.image.height), 1.0f));
    float phong =
        max_luminance(pixels_in(res, disc_of(r.scene, objs[2], res.image.width, res.image.height), 1.0f));
    EXPECT_GT(phong, 2.0f * gouraud) << "phong " << phong << ", gouraud " << gouraud;
    EXPECT_GT(flat, 2.0f * gouraud) << "flat " << flat << ", gouraud "
                                    << gouraud; // the facet's face normal is near H
}

// Blinn-Phong with Phong's exponent has a much larger highlight than with 4x the exponent; with 4x it
// is about Phong's size. Highlight = pixels where the (white) specular term dominates the red diffuse.
TEST(Examples, PhongVsBlinnHighlightSizes) {
    const Rendered& r = render_example("phong_vs_blinn");
    const auto& res = r.result;
    auto highlight_pixels = [&](const std::string& material) {
        auto objs = objects_with(r.scene, material);
        EXPECT_EQ(objs.size(), 1u) << material;
        if (objs.empty()) return 0;
        int n = 0;
        for (auto c : pixels_in(res, disc_of(r.scene, *objs[0], res.image.width, res.image.height), 1.0f))
            n += c.y > 0.15f; // the diffuse green is at most 0.12/pi * 3 = 0.115
        return n;
    };
    int phong = highlight_pixels("phong_32"), blinn_4x = highlight_pixels("blinn_128"),
        blinn_1x = highlight_pixels("blinn_32");
    EXPECT_GT(blinn_4x, 0);
    EXPECT_GT(blinn_1x, 2 * blinn_4x) << "blinn n=32 " << blinn_1x << ", blinn n=128 " << blinn_4x;
    EXPECT_GT(blinn_1x, phong) << "blinn n=32 " << blinn_1x << ", phong n=32 " << phong;
    EXPECT_LT(std::abs(phong - blinn_4x), std::max(phong, blinn_4x))
        << "phong " << phong << ", blinn n=128 " << blinn_4x;
}

// Left sphere: uniform sky only, exactly rho * L_env everywhere; right: the same plus a spot, whose
// unlit side keeps the left sphere's colour.
TEST(Examples, LambertSkyIsUniform) {
    const Rendered& r = render_example("lambert_sky");
    const auto& res = r.result;
    ASSERT_EQ(r.scene.objects.size(), 2u);
    glm::vec3 expected(0.8f * 0.3f, 0.8f * 0.4f, 0.8f * 0.55f);
    auto left =
        pixels_in(res, disc_of(r.scene, r.scene.objects[0], res.image.width, res.image.height), 0.85f);
    auto right =
        pixels_in(res, disc_of(r.scene, r.scene.objects[1], res.image.width, res.image.height), 0.85f);
    ASSERT_GT(left.size(), 50u);
    ASSERT_GT(right.size(), 50u);
    for (auto c : left) {
        EXPECT_NEAR(c.x, expected.x, 1e-5);
        EXPECT_NEAR(c.y, expected.y, 1e-5);
        EXPECT_NEAR(c.z, expected.z, 1e-5);
    }
    float lo = 1e9f, hi = 0;
    for (auto c : right) lo = std::min(lo, luminance(c)), hi = std::max(hi, luminance(c));
    EXPECT_NEAR(lo, luminance(expected), 1e-5) << "the unlit side of the right sphere is the sky term alone";
    EXPECT_GT(hi, luminance(expected) + 0.2f) << "the right sphere is lit by the spot";
}

// Three coloured lights: somewhere red, somewhere green and somewhere blue dominate.
TEST(Examples, ThreeLightsEachShowTheirColour) {
    const auto& img = render_example("three_lights").result.image;
    bool red = false, green = false, blue = false;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            glm::vec3 c = img.at(x, y);
            red |= c.x > 0.1f && c.x > 1.5f * c.y && c.x > 1.5f * c.z;
            green |= c.y > 0.1f && c.y > 1.5f * c.x && c.y > 1.5f * c.z;
            blue |= c.z > 0.1f && c.z > 1.1f * c.x && c.z > 1.1f * c.y;
        }
    EXPECT_TRUE(red);
    EXPECT_TRUE(green);
    EXPECT_TRUE(blue);
}

// The OBJ is loaded whole (2560 triangles + the 2 of the floor) and the knot is green plastic.
TEST(Examples, ObjMeshLoadsTheKnot) {
    const Rendered& r = render_example("obj_mesh");
    ASSERT_EQ(r.scene.objects.size(), 2u);
    EXPECT_EQ(r.scene.objects[0].kind, MeshKind::Obj);
    EXPECT_EQ(r.result.stats.triangles, 2560u + 2u);
    const auto& img = r.result.image;
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            glm::vec3 c = img.at(x, y);
            n += c.y > 1.5f * c.x && c.y > 1.5f * c.z;
        }
    EXPECT_GT(n, img.width * img.height / 20) << "green knot pixels";
}

// One sphere per example material; each sphere's centre region looks like its material.
TEST(Examples, MaterialsRowShowsEveryMaterial) {
    const Rendered& r = render_example("materials");
    const auto& res = r.result;
    std::set<fs::path> files;
    for (const auto& [key, m] : r.scene.materials)
        if (!m.is_stdlib()) files.insert(m.file.filename());
    for (const char* f : {"plastic.lobe", "metal.lobe", "toon.lobe", "gooch.lobe", "ward_brushed.lobe"})
        EXPECT_TRUE(files.count(f)) << f;
    auto mean_of = [&](const std::string& key) {
        auto objs = objects_with(r.scene, key);
        EXPECT_EQ(objs.size(), 1u) << key;
        glm::vec3 s(0.0f);
        if (objs.empty()) return s;
        auto px = pixels_in(res, disc_of(r.scene, *objs[0], res.image.width, res.image.height), 0.8f);
        for (auto c : px) s += c;
        return px.empty() ? s : s / float(px.size());
    };
    glm::vec3 plastic = mean_of("plastic"), metal = mean_of("metal"), toon = mean_of("toon"),
              gooch = mean_of("gooch"), steel = mean_of("steel");
    EXPECT_GT(plastic.x, 3.0f * plastic.y) << "red plastic";
    EXPECT_GT(metal.x, metal.z * 1.5f) << "gold";
    EXPECT_GT(metal.y, metal.z) << "gold";
    EXPECT_GT(toon.z, 1.5f * toon.x) << "blue toon";
    EXPECT_GT(gooch.x + gooch.y + gooch.z, 0.5f) << "gooch is bright (not a BRDF)";
    EXPECT_LT(std::abs(steel.x - steel.z), 0.2f * (steel.x + steel.z) + 1e-3f) << "grey steel";
    EXPECT_GT(steel.x + steel.y + steel.z, 0.0f);
}

// The microfacet stdlib side by side: every sphere shows its material's colour, and the gold row keeps
// its colour at every α (the lobe's energy is spread, not lost: the means stay within a factor 3).
TEST(Examples, MicrofacetRowsShowEveryModel) {
    const Rendered& r = render_example("microfacet");
    const auto& res = r.result;
    auto mean_of = [&](const std::string& key) {
        auto objs = objects_with(r.scene, key);
        EXPECT_EQ(objs.size(), 1u) << key;
        glm::vec3 s(0.0f);
        if (objs.empty()) return s;
        auto px = pixels_in(res, disc_of(r.scene, *objs[0], res.image.width, res.image.height), 0.8f);
        for (auto c : px) s += c;
        return px.empty() ? s : s / float(px.size());
    };
    std::vector<float> gold;
    for (const char* k : {"gold_003", "gold_01", "gold_02", "gold_04", "gold_08"}) {
        const glm::vec3 g = mean_of(k);
        EXPECT_GT(g.x, 1.5f * g.z) << k << " is gold";
        gold.push_back(g.x + g.y + g.z);
    }
    EXPECT_LT(*std::max_element(gold.begin(), gold.end()),
              3.0f * *std::min_element(gold.begin(), gold.end()));
    const glm::vec3 plastic = mean_of("plastic"), steel = mean_of("steel"), as = mean_of("as"),
                    clay = mean_of("clay"), disney = mean_of("disney");
    EXPECT_GT(plastic.x, 3.0f * plastic.y) << "red plastic";
    EXPECT_LT(std::abs(steel.x - steel.z), 0.2f * (steel.x + steel.z) + 1e-3f) << "grey steel";
    EXPECT_GT(as.y, as.x) << "green ashikhmin_shirley";
    EXPECT_GT(clay.x, clay.z) << "clay";
    EXPECT_GT(disney.z, disney.x) << "blue disney";
}

} // namespace
} // namespace lobe
