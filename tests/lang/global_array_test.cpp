// Arrays at file and material scope (docs/language.md, "Arrays"): what they compute, by hand (the
// back ends share the lowered IR, so CPU = GL cannot see a wrong lowering; these values can).
#include <gtest/gtest.h>

#include "lang/ir/eval.h"
#include "lang/passes/passes.h"
#include "tests/lang/test_util.h"

namespace lobe {
namespace {

TEST(GlobalArrays, ComputeWhatTheSourceSays) {
    auto c = test::compile_ok(R"(
const float kW[3] = float[3](0.25, 0.5, 1.0);
float g[2];
vec2 h[2] = vec2[](vec2(1, 2), vec2(3, 4));
void bump(int i) { g[i] += 1.0; h[i].y *= 10.0; }
material m {
    const int kN[2] = int[2](7, 9);
    color surface() {
        bump(int(P.x));       // P.x = 1: g = (0, 1), h[1] = (3, 40)
        bump(int(P.x) + 5);   // clamped to 1: g = (0, 2), h[1] = (3, 400)
        g[0] = kW[int(P.y)];  // P.y = -3: clamped to kW[0]
        return vec3(g[0] + g[1], h[1].y + h[0].x, float(kN[1]) + float(kW.length()));
    }
})");
    Module m = test::lower_first(*c);
    EvalInputs in;
    in.globals[static_cast<int>(GlobalId::P)] = {Type::Vec3, {1, -3, 0, 0}};
    for (bool optimized : {false, true}) {
        Module run = m;
        if (optimized) {
            ASSERT_EQ(run_passes(run, optimization_pipeline(2), true), "");
        }
        EvalResult r = evaluate(run, in);
        ASSERT_TRUE(r.ok);
        EXPECT_EQ(r.value.v[0], 0.25f + 2.0f) << optimized;
        EXPECT_EQ(r.value.v[1], 400.0f + 1.0f) << optimized;
        EXPECT_EQ(r.value.v[2], 9.0f + 3.0f) << optimized;
    }
}

} // namespace
} // namespace lobe
