// Specialization to the scene (lang/passes/specialize.h): the same pixels as the generic shader,
// bit for bit, with only the effects the scene calls for left in the IR.
#include <filesystem>

#include "lang/ir/print.h"
#include "lang/passes/specialize.h"
#include "tests/render/render_util.h"

namespace lobe {
namespace {

bool has_op(const Module& m, Op op) {
    bool found = false;
    for (const auto& f : m.functions)
        for_each_inst(f.body, [&](const Inst& i) { found = found || i.op == op; });
    return found;
}

CompiledMaterial compile_in(const std::string& json, const std::string& key = "m", bool specialize = true) {
    Scene scene = parse_scene(json, LOBE_SOURCE_DIR, "s.json");
    MaterialOptions o;
    o.specialize = specialize;
    std::ostringstream diag;
    return compile_material(scene, key, scene.materials.at(key), o, diag);
}

std::string scene_with(const std::string& lights, const std::string& material) {
    return R"({ "camera": { "eye": [0, 0, 4] }, "lights": [ )" + lights + R"( ], "materials": { "m": )" +
           material + R"( }, "objects": [ { "mesh": "sphere", "material": "m" } ] })";
}

TEST(Specialize, ZeroSpecularAndOneDirectionalLightLeaveOnlyLambert) {
    auto m = compile_in(scene_with(R"({ "type": "directional", "direction": [-1, -1, -1] })",
                                   R"({ "shader": "phong_classic", "params": { "ks": [0, 0, 0] } })"));
    EXPECT_FALSE(has_op(m.module, Op::Pow)) << print_module(m.module);
    EXPECT_FALSE(has_op(m.module, Op::Reflect));
    EXPECT_FALSE(has_op(m.module, Op::ForeachLight));
    auto g = globals_read(m.module);
    EXPECT_EQ(g, std::vector<std::string>({"N"})) << print_module(m.module);
}

TEST(Specialize, NoDirectLightsRemoveTheLightLoop) {
    auto m = compile_in(
        scene_with(R"({ "type": "ambient", "color": [0.1, 0.2, 0.3] })", R"({ "shader": "phong_classic" })"));
    EXPECT_FALSE(has_op(m.module, Op::ForeachLight));
    EXPECT_FALSE(has_op(m.module, Op::LightField));
    EXPECT_TRUE(globals_read(m.module).empty()) << print_module(m.module); // ka * ambient is a constant
}

TEST(Specialize, EnvironmentOnlyKeepsTheIntegralAndNothingElse) {
    auto m =
        compile_in(scene_with(R"({ "type": "environment", "intensity": 1 })", R"({ "shader": "lambert" })"));
    EXPECT_TRUE(has_op(m.module, Op::Loop));
    EXPECT_FALSE(has_op(m.module, Op::ForeachLight));
}

TEST(Specialize, PointAndSpotLightsComputeOnlyWhatTheyNeed) {
    auto m = compile_in(
        scene_with(R"({ "type": "directional", "direction": [0, 0, -1] })", R"({ "shader": "lambert" })"));
    EXPECT_FALSE(has_op(m.module, Op::Length)); // a directional light has no distance to compute
    EXPECT_FALSE(has_op(m.module, Op::Smoothstep));
    auto s = compile_in(scene_with(R"({ "type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0] })",
                                   R"({ "shader": "lambert" })"));
    EXPECT_TRUE(has_op(s.module, Op::Smoothstep));
}

// Every example scene: the specialized render equals the generic one bit for bit.
TEST(Specialize, ExampleScenesRenderIdenticallyWithAndWithout) {
    int scenes = 0;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(LOBE_SOURCE_DIR) /
                                                             "examples" / "scenes")) {
        if (e.path().extension() != ".json") continue;
        SCOPED_TRACE(e.path().filename().string());
        Scene scene = load_scene(e.path());
        RenderOptions o;
        o.width = 80, o.height = 60, o.samples = 1;
        std::ostringstream diag;
        RenderResult spec = render_scene(scene, e.path().string(), o, diag);
        o.specialize = false;
        RenderResult gen = render_scene(scene, e.path().string(), o, diag);
        EXPECT_TRUE(spec.image.rgb == gen.image.rgb);
        ++scenes;
    }
    EXPECT_GE(scenes, 1);
}

} // namespace
} // namespace lobe
