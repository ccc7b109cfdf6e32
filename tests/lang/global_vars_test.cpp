// Non-const globals (docs/language.md, "Globals"): per-evaluation values that every function of one
// evaluation shares, the same before and after the inline pass, and each evaluation starting afresh.
#include "lang/ir/eval.h"
#include "lang/ir/verify.h"
#include "lang/passes/passes.h"
#include "lang/pipeline.h"
#include "tests/lang/test_util.h"

namespace lobe {
namespace {

const char* kSource = R"(
float PI = 3.0;           // hides the predefined PI
float total = 1.0;
int calls;
void add(float x) { total += x; calls++; }
float twice(float x) { add(x); add(x); return total; }
material m {
    vec3 tint = vec3(1.0, 2.0, 4.0);
    color surface() {
        float t = twice(0.5);            // total 2, calls 2
        tint.y = PI;                     // a component of a material-scope global
        if (t > 1.5) add(10.0);          // total 12, calls 3
        return color(total, float(calls), tint.y + tint.z);
    }
})";

TEST(GlobalVars, HelpersShareThemWithinOneEvaluation) {
    auto c = test::compile_ok(kSource, false);
    Module lowered = test::lower_first(*c);
    ASSERT_EQ(lowered.global_vars.size(), 4u);
    ASSERT_TRUE(verify_module(lowered).empty());
    for (int level : {0, 1, 2}) {
        SCOPED_TRACE(level);
        Module m = lowered;
        ASSERT_EQ(run_passes(m, {"inline"}, true), ""); // what every back end runs first
        ASSERT_EQ(run_passes(m, optimization_pipeline(level), true), "");
        EXPECT_TRUE(m.global_vars.empty()); // the entry's locals now
        EvalResult r = evaluate(m, {});
        ASSERT_TRUE(r.ok) << r.error;
        EXPECT_EQ(r.value.v[0], 12.0);
        EXPECT_EQ(r.value.v[1], 3.0);
        EXPECT_EQ(r.value.v[2], 7.0);
    }
    EvalResult before = evaluate(lowered, {}); // calls and all: the evaluator shares them too
    ASSERT_TRUE(before.ok) << before.error;
    EXPECT_EQ(before.value.v[0], 12.0);
}

// The brdf runs once per light inside the reflection equation; each call starts from the initializers.
TEST(GlobalVars, EachCallOfTheEntryStartsAfresh) {
    auto c = test::compile_ok(R"(
float seen = 0.0;
material m { color brdf(vec3 L, vec3 V, vec3 N) { seen += 1.0; return color(seen); } })",
                              false);
    PipelineOptions o;
    o.reflection.ambient = true; // the brdf called once for ambient, once per light
    o.reflection.env_samples = 0;
    PreparedModule p = prepare_material(test::lower_first(*c), o);
    EvalInputs in;
    in.globals[static_cast<size_t>(GlobalId::N)] = Constant{Type::Vec3, {0, 0, 1, 0}};
    in.globals[static_cast<size_t>(GlobalId::V)] = Constant{Type::Vec3, {0, 0, 1, 0}};
    in.globals[static_cast<size_t>(GlobalId::Ambient)] = Constant{Type::Vec3, {1, 1, 1, 0}};
    const Constant up{Type::Vec3, {0, 0, 1, 0}}, white{Type::Vec3, {1, 1, 1, 0}};
    in.lights = {{up, white, Constant::f(1)}, {up, white, Constant::f(1)}};
    EvalResult r = evaluate(p.module, in);
    ASSERT_TRUE(r.ok) << r.error;
    // ambient * pi * brdf + two lights * brdf * N.L, with brdf = 1 each time (a counter shared across
    // the calls would give pi * 1 + 2 + 3)
    EXPECT_NEAR(r.value.v[0], 3.14159265 + 2.0, 1e-5);
}

} // namespace
} // namespace lobe
