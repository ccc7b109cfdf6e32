// Cross-back-end: every example scene, every stdlib material on a test scene, and run-time hard
// cases, rendered by the CPU renderer and by the emitted GLSL on llvmpipe, compared with OSL's
// thresholds (fail 0.004, hardfail 0.01, failpercent 0.02 %), at every shading rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <unistd.h>
#include <fstream>
#include <sstream>

#include "runtime/image/compare.h"
#include "runtime/render/gl_render.h"
#include "tests/render/brdf_files.h"

namespace lobe {
namespace {

ImageData to_image(const raster::Framebuffer& f) {
    return {f.width, f.height, {f.rgb.begin(), f.rgb.end()}};
}

// `warnings`: the material may warn (a .brdf's ignored isFunc), never fail
void expect_same_picture(const Scene& scene, const std::string& name, RenderOptions o,
                         bool warnings = false) {
    std::ostringstream diag;
    RenderResult cpu = render_scene(scene, name, o, diag);
    GlRenderResult gl = render_scene_gl(scene, name, o, diag);
    if (warnings)
        ASSERT_EQ(diag.str().find("error"), std::string::npos) << diag.str();
    else
        ASSERT_EQ(diag.str(), "");
    CompareResult c = compare_images(to_image(cpu.image), to_image(gl.image));
    EXPECT_TRUE(c.pass) << name << ": " << c.summary();
    for (float v : gl.image.rgb) ASSERT_TRUE(std::isfinite(v)) << name << ": GL produced a non-finite value";
    // the comparison must see something: a black-on-black pass proves nothing
    double sum = 0;
    for (float v : cpu.image.rgb) sum += v;
    EXPECT_GT(sum, 1.0) << name;
}

// Every scene of examples/scenes at 160x120, 4 spp, in one arithmetic policy.
void every_example_scene(MathPolicy math) {
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(LOBE_SOURCE_DIR) /
                                                             "examples" / "scenes")) {
        if (e.path().extension() != ".json") continue;
        SCOPED_TRACE(e.path().filename().string());
        Scene scene = load_scene(e.path());
        RenderOptions o;
        o.width = 160;
        o.height = 120;
        o.samples = 4;
        o.math = math;
        expect_same_picture(scene, e.path().filename().string(), o);
        ++n;
    }
    EXPECT_GE(n, 5);
}

TEST(CpuVsGl, EveryExampleScene) {
    every_example_scene(MathPolicy::Exact);
}

// The fast policy on both back ends: SLEEF on the CPU, the driver's built-ins in the GLSL (dot,
// length, mix, ... instead of the order-fixing helpers); the same thresholds hold.
TEST(CpuVsGl, EveryExampleSceneInTheFastPolicy) {
    every_example_scene(MathPolicy::Fast);
}

// Every environment scheme on both back ends: the integer generators (Park-Miller, the radical
// inverse, the lattice's fixed point) and the sampling functions must run alike in GLSL.
TEST(CpuVsGl, EveryEnvironmentScheme) {
    Scene scene =
        load_scene(std::filesystem::path(LOBE_SOURCE_DIR) / "examples" / "scenes" / "glossy_sky.json");
    for (const std::string& name : env_scheme_list()) {
        SCOPED_TRACE(name);
        scene.quality.env_scheme = *env_scheme_from_name(name);
        RenderOptions o;
        o.width = 96;
        o.height = 72;
        o.env_samples = 37; // not a power of two nor a square: the stratified grid is 1 x 37
        expect_same_picture(scene, "glossy_sky.json", o);
    }
}

// Loops: llvmpipe stops a shader's loops after about 65535 iterations in all, silently (300 x 300
// nested loops gave 65101 instead of 90000). Both back ends refuse what it cannot run, and agree on
// what they accept (200 x 300, 60401 iterations counting the exit tests).
TEST(CpuVsGl, LoopsBeyondWhatLlvmpipeRunsAreRefusedByBoth) {
    auto scene_with_loops = [](int outer, int inner) {
        const std::string dir =
            std::filesystem::temp_directory_path() / ("lobe_loops_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        std::ofstream(dir + "/loops.lobe") << "material loops { color surface() { float c = 0.0; "
                                              "for (int i = 0; i < "
                                           << outer << "; i++) { for (int j = 0; j < " << inner
                                           << "; j++) { c += 1.0; } } return color(c / 100000.0); } }";
        return parse_scene(R"({ "image": {"width": 16, "height": 16}, "camera": {"type": "orthographic",
            "eye": [0, 0, 3], "target": [0, 0, 0], "height": 1}, "materials": {"m": {"shader": "loops.lobe"}},
            "objects": [{"mesh": "plane", "size": 4, "material": "m", "transform": {"rotate": [90, 0, 0]}}] })",
                           dir, "loops.json");
    };
    {
        Scene ok = scene_with_loops(200, 300);
        RenderOptions o;
        expect_same_picture(ok, "loops.json", o); // 60000 / 100000 on both
        std::ostringstream diag;
        RenderResult cpu = render_scene(ok, "loops.json", o, diag);
        EXPECT_FLOAT_EQ(cpu.image.rgb[3 * (8 * 16 + 8)], 0.6f);
    }
    // the material's own loops: sema refuses them, so neither back end compiles the material
    Scene too_many = scene_with_loops(300, 300);
    for (bool gl : {false, true}) {
        std::ostringstream diag;
        EXPECT_THROW(gl ? (void)render_scene_gl(too_many, "loops.json", {}, diag)
                        : (void)render_scene(too_many, "loops.json", {}, diag),
                     SceneError);
        EXPECT_NE(diag.str().find("the loops of 'surface' run 90601 iterations per shading point"),
                  std::string::npos)
            << diag.str();
    }
    // a brdf's loop inside the environment integral: 4096 directions x (32 + 1) is the pipeline's to refuse
    const std::string dir =
        std::filesystem::temp_directory_path() / ("lobe_loops_" + std::to_string(::getpid()));
    std::ofstream(dir + "/looped_brdf.lobe")
        << "material looped { color brdf(vec3 L, vec3 V, vec3 N) { float c = 0.0; "
           "for (int i = 0; i < 32; i++) { c += 0.01; } return color(c / PI); } }";
    Scene env =
        parse_scene(R"({ "image": {"width": 16, "height": 16}, "env_samples": 4096, "env_scheme": "cosine",
        "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]}, "lights": [{"type": "environment"}],
        "materials": {"m": {"shader": "looped_brdf.lobe"}}, "objects": [{"mesh": "sphere", "material": "m"}] })",
                    dir, "env.json");
    for (bool gl : {false, true}) {
        std::ostringstream diag;
        try {
            if (gl)
                render_scene_gl(env, "env.json", {}, diag);
            else
                render_scene(env, "env.json", {}, diag);
            ADD_FAILURE() << (gl ? "GL" : "CPU") << " rendered 4096 x 33 loop iterations";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("its loops run 139265 iterations per shading point"),
                      std::string::npos)
                << e.what();
        }
    }
}

// The GL back end's 16 direct lights are counted before any material is compiled (specializing a
// material to 1000 lights first took minutes, then failed).
TEST(CpuVsGl, TheGlLightLimitIsCheckedBeforeCompiling) {
    std::string lights;
    for (int i = 0; i < 1000; ++i)
        lights += std::string(i ? ", " : "") + R"({"type": "directional", "direction": [0, -1, -1]})";
    Scene s = parse_scene(
        R"({ "image": {"width": 8, "height": 8}, "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
        "lights": [)" +
            lights + R"(], "materials": {"m": {"shader": "blinn_phong"}},
        "objects": [{"mesh": "sphere", "material": "m"}] })",
        LOBE_SOURCE_DIR, "many.json");
    std::ostringstream diag;
    try {
        render_scene_gl(s, "many.json", {}, diag);
        ADD_FAILURE() << "rendered 1000 lights on GL";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "--backend gl draws at most 16 direct lights; the scene has 1000");
    }
}

std::string test_scene(const std::string& material, const std::string& params = "{}",
                       const std::string& shading = "phong") {
    return R"({ "image": { "width": 128, "height": 96, "samples": 4, "background": [0.1, 0.1, 0.1] },
  "camera": { "eye": [0, 0.5, 3.5], "target": [0, 0, 0], "fov": 40 },
  "shading": ")" +
           shading + R"(",
  "lights": [ { "type": "directional", "direction": [-1, -0.5, -1], "intensity": 2 },
              { "type": "point", "position": [2, 2, 2], "color": [1, 0.8, 0.6], "intensity": 15 },
              { "type": "spot", "position": [-2, 3, 1], "direction": [1, -1.5, -0.5], "angle": 35, "intensity": 20 },
              { "type": "ambient", "color": [0.03, 0.03, 0.03] } ],
  "materials": { "m": { "shader": ")" +
           material + R"(", "params": )" + params + R"( } },
  "objects": [ { "mesh": "sphere", "segments": 48, "rings": 24, "material": "m" },
               { "mesh": "torus", "material": "m", "transform": { "translate": [0, -0.9, 0], "scale": 1.2 } } ] })";
}

TEST(CpuVsGl, EveryStdlibMaterialAtEveryRate) {
    for (const char* m :
         {"lambert", "phong", "phong_normalized", "blinn_phong", "blinn_phong_exact", "phong_classic", "ggx",
          "ggx_anisotropic", "cook_torrance", "oren_nayar", "ashikhmin_shirley", "disney"})
        for (const char* rate : {"phong", "gouraud", "flat"}) {
            SCOPED_TRACE(std::string(m) + " " + rate);
            Scene s = parse_scene(test_scene(m, "{}", rate), LOBE_SOURCE_DIR, "t.json");
            expect_same_picture(s, std::string(m) + "/" + rate, {});
        }
}

TEST(CpuVsGl, GenericShadersToo) {
    // --no-specialize: parameters as uniforms and the light loop over the uniform array
    Scene s = parse_scene(test_scene("phong_classic", R"({ "ks": [0.3, 0.3, 0.3], "n": 20 })"),
                          LOBE_SOURCE_DIR, "t.json");
    RenderOptions o;
    o.specialize = false;
    expect_same_picture(s, "phong_classic generic", o);
}

TEST(CpuVsGl, HardCasesAtRunTime) {
    // a light exactly at grazing (perpendicular to the view), normalize(0), pow with a zero base, x/0
    std::string json = R"({ "image": { "width": 96, "height": 96, "samples": 4 },
  "camera": { "type": "orthographic", "eye": [0, 0, 5], "target": [0, 0, 0], "height": 2.4 },
  "lights": [ { "type": "directional", "direction": [-1, 0, 0], "intensity": 3 },
              { "type": "point", "position": [0.3, 0.4, 1.6], "intensity": 2 } ],
  "materials": { "h": { "shader": "tests/render_gl/hard_cases.lobe" },
                 "b": { "shader": "blinn_phong", "params": { "shininess": 1 } } },
  "objects": [ { "mesh": "sphere", "segments": 64, "rings": 32, "material": "h" },
               { "mesh": "plane", "size": 6, "material": "b", "transform": { "rotate": [90, 0, 0], "translate": [0, 0, -2] } } ] })";
    Scene s = parse_scene(json, LOBE_SOURCE_DIR, "hard.json");
    expect_same_picture(s, "hard cases", {});
}

// One material of tests/render_gl on a lit sphere, specialized and generic: a language feature's
// CPU = GL check.
void expect_same_sphere(const std::string& shader) {
    const std::string json = R"({ "image": { "width": 96, "height": 96, "samples": 4 },
  "camera": { "type": "orthographic", "eye": [0, 0, 5], "target": [0, 0, 0], "height": 2.4 },
  "lights": [ { "type": "directional", "direction": [-0.4, -0.3, -1], "intensity": 3 },
              { "type": "point", "position": [0.8, 0.6, 1.8], "intensity": 2 } ],
  "materials": { "o": { "shader": "tests/render_gl/)" +
                             shader + R"(.lobe" } },
  "objects": [ { "mesh": "sphere", "segments": 64, "rings": 32, "material": "o" } ] })";
    Scene s = parse_scene(json, LOBE_SOURCE_DIR, shader + ".json");
    expect_same_picture(s, shader, {});
    RenderOptions generic;
    generic.specialize = false;
    expect_same_picture(s, shader + " generic", generic);
}

// out / inout parameters, modf and frexp in a material (docs/language.md).
TEST(CpuVsGl, OutParameters) {
    expect_same_sphere("out_params");
}

// frexp on vectors: vec3 frexp(vec3, out ivec3), per component as the scalar (docs/language.md).
TEST(CpuVsGl, VectorFrexp) {
    expect_same_sphere("frexp_vectors");
}

// Fixed-size arrays with constant, dynamic and out-of-range (clamped) indices (docs/language.md).
TEST(CpuVsGl, Arrays) {
    expect_same_sphere("arrays");
}

// Arrays at file and material scope, const and not (docs/language.md).
TEST(CpuVsGl, GlobalArrays) {
    expect_same_sphere("global_arrays");
}

// Structs: nested, returned, in / out / inout parameters, field writes, ==, globals (docs/language.md).
TEST(CpuVsGl, Structs) {
    expect_same_sphere("structs");
}

// Specialization puts the bound parameter beside a literal; without `precise` Mesa regroups the
// constants into an infinity (measured: 148 of 256 pixels Inf). Both back ends keep lobe's order.
TEST(CpuVsGl, ConstantsAreNotRegroupedIntoAnOverflow) {
    std::string json = R"({ "image": { "width": 32, "height": 32 },
  "camera": { "type": "orthographic", "eye": [0, 0, 5], "target": [0, 0, 0], "height": 2.4 },
  "lights": [ { "type": "directional", "direction": [0, 0, -1], "intensity": 3 } ],
  "materials": { "r": { "shader": "tests/render_gl/reassociation.lobe", "params": { "k": 3.18e37 } } },
  "objects": [ { "mesh": "sphere", "segments": 32, "rings": 16, "material": "r" } ] })";
    Scene s = parse_scene(json, LOBE_SOURCE_DIR, "reassociation.json");
    expect_same_picture(s, "reassociation", {});
}

// negative_radiance: clamp is part of the module, so llvmpipe clamps exactly where the CPU does.
TEST(CpuVsGl, NegativeRadianceIsClampedAlike) {
    std::string json = R"({ "image": { "width": 48, "height": 48 }, "negative_radiance": "clamp",
  "camera": { "type": "orthographic", "eye": [0, 0, 5], "target": [0, 0, 0], "height": 2.4 },
  "lights": [ { "type": "directional", "direction": [-0.3, -0.2, -1], "intensity": 3 } ],
  "materials": { "n": { "shader": "tests/render_gl/negative_lobe.lobe" } },
  "objects": [ { "mesh": "sphere", "segments": 32, "rings": 16, "material": "n" } ] })";
    Scene s = parse_scene(json, LOBE_SOURCE_DIR, "clamp.json");
    expect_same_picture(s, "clamped", {});
    RenderResult cpu = render_scene(s, "clamp.json", {}, std::cerr);
    for (float v : cpu.image.rgb) EXPECT_GE(v, 0.0f);
    s.clamp_negative = false; // the same scene kept: negative pixels exist, so the clamp did something
    RenderResult kept = render_scene(s, "clamp.json", {}, std::cerr);
    EXPECT_LT(*std::min_element(kept.image.rgb.begin(), kept.image.rgb.end()), 0.0f);
}

// Every BRDF Explorer file of the repository, read as a lobe material (docs/brdf.md).
TEST(CpuVsGl, EveryBrdfFile) {
    int n = 0;
    for (const auto& f : repository_brdf_files()) {
        SCOPED_TRACE(f.string());
        Scene s = parse_scene(brdf_test_scene(f.string()), LOBE_SOURCE_DIR, "brdf.json");
        expect_same_picture(s, f.filename().string(), {}, true);
        ++n;
    }
    EXPECT_GE(n, 8);
}

} // namespace
} // namespace lobe
