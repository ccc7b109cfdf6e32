// Every pass preserves the meaning of every stdlib and example material bit for bit (checked
// with the reference evaluator at random shading points), and the verifier accepts its output.
// Constant folding agrees with run-time evaluation on the hard cases.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <filesystem>
#include <random>

#include "lang/ir/eval.h"
#include "lang/ir/print.h"
#include "lang/ir/verify.h"
#include "lang/passes/passes.h"
#include "tests/lang/hard_cases.h"
#include "lang/pipeline.h"
#include "tests/lang/test_util.h"

namespace lobe {
namespace {

Constant vec3(double x, double y, double z) {
    return {Type::Vec3, {x, y, z, 0}};
}

Constant random_unit(std::mt19937& rng) {
    std::normal_distribution<double> n(0, 1);
    double x = n(rng), y = n(rng), z = n(rng), l = std::sqrt(x * x + y * y + z * z);
    return vec3(x / l, y / l, z / l);
}

EvalInputs random_inputs(const Module& m, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0, 1);
    EvalInputs in;
    for (const auto& p : m.params) {
        Constant c = p.def;
        for (int k = 0; k < width(c.type); ++k) {
            double lo = p.lo ? p.lo->v[0] : 0, hi = p.hi ? std::min(p.hi->v[0], 200.0) : 1;
            if (c.type == Type::Float || is_vector(c.type)) c.v[k] = lo + (hi - lo) * u(rng);
        }
        in.params.push_back(round_to(c, MathPolicy::Exact));
    }
    auto g = [](GlobalId id) { return static_cast<size_t>(id); };
    in.globals[g(GlobalId::P)] = vec3(u(rng) * 4 - 2, u(rng) * 4 - 2, u(rng) * 4 - 2);
    in.globals[g(GlobalId::N)] = random_unit(rng);
    in.globals[g(GlobalId::Ng)] = in.globals[g(GlobalId::N)];
    in.globals[g(GlobalId::V)] = random_unit(rng);
    in.globals[g(GlobalId::UV)] = {Type::Vec2, {u(rng), u(rng), 0, 0}};
    in.globals[g(GlobalId::T)] = random_unit(rng);
    in.globals[g(GlobalId::B)] = random_unit(rng);
    in.globals[g(GlobalId::Ambient)] = vec3(u(rng) * 0.2, u(rng) * 0.2, u(rng) * 0.2);
    int lights = static_cast<int>(u(rng) * 4);
    for (int k = 0; k < lights; ++k)
        in.lights.push_back(
            {random_unit(rng), vec3(u(rng) * 3, u(rng) * 3, u(rng) * 3), Constant::f(1 + u(rng) * 9)});
    if (m.form == MaterialForm::Brdf) in.args = {random_unit(rng), random_unit(rng), random_unit(rng)};
    return in;
}

bool same_bits(const Constant& a, const Constant& b) {
    if (a.type != b.type) return false;
    for (int k = 0; k < width(a.type); ++k)
        if (std::memcmp(&a.v[k], &b.v[k], sizeof(double)) != 0) return false;
    return true;
}

struct MaterialCase {
    std::string name;
    std::string file;
};

std::vector<MaterialCase> all_materials() {
    std::vector<MaterialCase> out;
    for (const auto& s : stdlib_sources()) out.push_back({s.name, ""});
    std::filesystem::path ex = std::filesystem::path(LOBE_SOURCE_DIR) / "examples" / "materials";
    if (std::filesystem::exists(ex))
        for (const auto& e : std::filesystem::directory_iterator(ex))
            if (e.path().extension() == ".lobe")
                out.push_back({e.path().filename().string(), e.path().string()});
    return out;
}

void check_passes_preserve(const Compilation& c, const MaterialDecl& mat) {
    const Module original = c.lower(mat);
    ASSERT_TRUE(verify_module(original).empty()) << print_module(original);
    std::mt19937 rng(1234);
    std::vector<EvalInputs> points;
    std::vector<Constant> expected;
    for (int k = 0; k < 64; ++k) {
        points.push_back(random_inputs(original, rng));
        EvalResult r = evaluate(original, points.back());
        ASSERT_TRUE(r.ok) << r.error;
        expected.push_back(r.value);
    }
    auto check = [&](const Module& m, const std::string& after) {
        auto errs = verify_module(m);
        ASSERT_TRUE(errs.empty()) << "after " << after << ": " << errs[0] << "\n" << print_module(m);
        for (size_t k = 0; k < points.size(); ++k) {
            EvalResult r = evaluate(m, points[k]);
            ASSERT_TRUE(r.ok) << r.error;
            ASSERT_TRUE(same_bits(r.value, expected[k]))
                << mat.name << " after " << after << " at point " << k << ": " << r.value.to_string()
                << " vs " << expected[k].to_string() << "\n"
                << print_module(m);
        }
    };
    // each pass alone (after inlining) and the full pipeline
    for (const auto& p : pass_registry()) {
        if (!p.run || p.needs_scene) continue; // specialize: tests/render/specialize_test.cpp
        Module m = original;
        if (p.name != "inline") inline_calls(m);
        p.run(m, {});
        check(m, std::string(p.name));
    }
    Module o2 = original;
    ASSERT_EQ(run_passes(o2, optimization_pipeline(2), true), "");
    check(o2, "-O2");
}

TEST(Passes, PreserveEveryStdlibAndExampleMaterial) {
    for (const auto& mc : all_materials()) {
        SCOPED_TRACE(mc.name);
        std::vector<SourceInput> user;
        if (!mc.file.empty()) user.push_back({mc.name, test::read_text(mc.file)});
        Compilation c;
        ASSERT_TRUE(c.load(user, test::stdlib_inputs())) << c.diagnostics().render_to_string();
        if (mc.file.empty()) {
            for (const auto& u : c.program().units)
                if (c.sources().file(u.file).name == mc.name)
                    for (const auto& m : u.materials) check_passes_preserve(c, *m);
        } else {
            for (const MaterialDecl* m : c.user_materials()) check_passes_preserve(c, *m);
        }
    }
}

// Folding a hard case at compile time gives exactly what the evaluator computes at run time:
// the same expression is compiled once with literal operands (folded to one constant at -O2)
// and once reading them from the shading global P (evaluated), and the bits must agree.
TEST(Passes, FoldingAgreesWithRunTimeEvaluation) {
    const auto& exprs = test::hard_case_expressions();
    const auto& values = test::hard_case_values();
    auto lit = [](double v) {
        std::string s = format_number(static_cast<float>(v), true);
        if (s == "inf") s = "3e38 * 10.0"; // folds to +inf (a literal beyond the float range is an error)
        return "(" + s + ")";
    };
    auto subst = test::substitute;
    int checked = 0;
    for (const auto& e : exprs)
        for (size_t i = 0; i < values.size(); ++i)
            for (size_t j = 0; j < values.size(); j += 2) {
                double a = values[i], b = values[j], cv = values[(i + j + 1) % values.size()];
                std::string folded_src = test::hard_case_prelude() +
                                         "material k { color surface() { return vec3(" +
                                         subst(e, lit(a), lit(b), lit(cv)) + "); } }";
                std::string runtime_src = test::hard_case_prelude() +
                                          "material r { color surface() { return vec3(" +
                                          subst(e, "P.x", "P.y", "P.z") + "); } }";
                SCOPED_TRACE(folded_src);
                Compilation ck, cr;
                ASSERT_TRUE(ck.load({{"k.lobe", folded_src}}, {})) << ck.diagnostics().render_to_string();
                ASSERT_TRUE(cr.load({{"r.lobe", runtime_src}}, {})) << cr.diagnostics().render_to_string();
                Module mk = test::lower_first(ck), mr = test::lower_first(cr);
                ASSERT_EQ(run_passes(mk, optimization_pipeline(2), true), "");
                ASSERT_EQ(mk.functions[0].body.insts.size(), 2u) << "not folded:\n" << print_module(mk);
                ASSERT_EQ(mk.functions[0].body.insts[0].op, Op::Const);
                EvalInputs in;
                in.globals[static_cast<size_t>(GlobalId::P)] = vec3(a, b, cv);
                EvalResult rk = evaluate(mk, {}), rr = evaluate(mr, in);
                ASSERT_TRUE(rk.ok && rr.ok);
                ASSERT_TRUE(same_bits(rk.value, rr.value))
                    << rk.value.to_string() << " folded vs " << rr.value.to_string();
                ++checked;
            }
    EXPECT_GT(checked, 500);
}

// Identities the folder applies to run-time values must hold for -0, ±inf and NaN too.
TEST(Passes, IdentitiesAreExactForSpecialValues) {
    const std::vector<std::string> exprs = {"P.x + 0.0",
                                            "P.x + (-0.0)",
                                            "0.0 + P.x",
                                            "P.x - 0.0",
                                            "P.x - (-0.0)",
                                            "P.x * 1.0",
                                            "1.0 * P.x",
                                            "P.x * 0.0",
                                            "P.x / 1.0",
                                            "-(-P.x)",
                                            "P.x - P.x",
                                            "P.x * 2.0 * 0.5",
                                            "min(P.x, P.x)",
                                            "max(P.x, 0.0)",
                                            "(P.x > 0.0 || true) ? P.x : 1.0",
                                            "(P.x > 0.0 && false) ? P.x : 1.0",
                                            "vec3(P.x).y",
                                            "vec3(P.x, P.y, P.z).zyx.z",
                                            "pow(P.x, 1.0)",
                                            "sqrt(P.x * P.x)"};
    const double inf = std::numeric_limits<double>::infinity(),
                 nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> values = {0.0, -0.0, 1.0, -3.5, inf, -inf, nan, 1e-45};
    for (const auto& e : exprs) {
        SCOPED_TRACE(e);
        Compilation c;
        ASSERT_TRUE(c.load({{"t.lobe", "material t { color surface() { return vec3(" + e + "); } }"}}, {}))
            << c.diagnostics().render_to_string();
        Module o0 = test::lower_first(c), o2 = o0;
        ASSERT_EQ(run_passes(o2, optimization_pipeline(2), true), "");
        for (double v : values) {
            EvalInputs in;
            in.globals[static_cast<size_t>(GlobalId::P)] = vec3(v, 2.0, v);
            EvalResult r0 = evaluate(o0, in), r2 = evaluate(o2, in);
            ASSERT_TRUE(r0.ok && r2.ok);
            EXPECT_TRUE(same_bits(r0.value, r2.value)) << "at P.x = " << v << ": -O0 " << r0.value.to_string()
                                                       << ", -O2 " << r2.value.to_string() << "\n"
                                                       << print_module(o2);
        }
    }
}

// Return elimination: a return inside a loop nested in a loop leaves both loops at once.
TEST(Passes, EarlyReturnFromNestedLoops) {
    auto c = test::compile_ok(R"(
float f() { for (int i = 0; i < 3; i++) { for (int j = 0; j < 3; j++) { if (j == 1) return float(i) + 0.5; } } return 9.0; }
float g(float x) { for (int i = 0; i < 4; i++) { if (x > 0.0) { for (int j = 0; j < 2; j++) { if (j == 1) return float(i * 10 + j); } } } return -1.0; }
material m { color surface() { return color(f(), g(1.0), g(-1.0)); } })");
    Module m = test::lower_first(*c);
    for (int level : {0, 2}) {
        Module o = m;
        ASSERT_EQ(run_passes(o, optimization_pipeline(level), true), "");
        EvalResult r = evaluate(o, {});
        ASSERT_TRUE(r.ok) << r.error;
        EXPECT_EQ(r.value.v[0], 0.5) << print_module(o);
        EXPECT_EQ(r.value.v[1], 1.0);
        EXPECT_EQ(r.value.v[2], -1.0);
    }
}

TEST(Verifier, RejectsBrokenModules) {
    auto c = test::compile_ok("material m { color surface() { color c = N; for light in lights { c += "
                              "light.color; } return c; } }");
    Module good = test::lower_first(*c);
    ASSERT_TRUE(verify_module(good).empty());
    {
        Module m = good; // a use before its definition
        std::swap(m.functions[0].body.insts[0], m.functions[0].body.insts[1]);
        EXPECT_FALSE(verify_module(m).empty());
    }
    {
        Module m = good; // wrong result type
        m.functions[0].body.insts[0].type = Type::Float;
        EXPECT_FALSE(verify_module(m).empty());
    }
    {
        Module m = good; // a light field outside the light loop
        Inst i;
        i.op = Op::LightField;
        i.type = Type::Vec3;
        i.result = m.functions[0].new_value(Type::Vec3);
        m.functions[0].body.insts.insert(m.functions[0].body.insts.begin(), i);
        EXPECT_FALSE(verify_module(m).empty());
    }
    {
        Module m = good; // break outside a loop
        Inst i;
        i.op = Op::Break;
        m.functions[0].body.insts.insert(m.functions[0].body.insts.end() - 1, i);
        EXPECT_FALSE(verify_module(m).empty());
    }
    {
        Module m = good; // no ret at the end
        m.functions[0].body.insts.pop_back();
        EXPECT_FALSE(verify_module(m).empty());
    }
}

} // namespace
// The loop iterations a GL driver counts (docs/limits.md): trips plus the exit test per loop
// instance, nested loops multiplied.
TEST(LoopBudget, CountsTripsAndExitTestsOfNestedLoops) {
    auto iterations = [](const std::string& body) {
        auto c = test::compile_ok("material m { color surface() { float c = 0.0; " + body +
                                  " return color(c); } }");
        std::string err;
        Module m = library_module(test::lower_first(*c), &err);
        EXPECT_TRUE(err.empty()) << err;
        return loop_iterations(m);
    };
    EXPECT_EQ(iterations(""), 0);
    EXPECT_EQ(iterations("for (int i = 0; i < 10; i++) { c += 1.0; }"), 11);
    EXPECT_EQ(iterations("for (int i = 0; i < 200; i++) { for (int j = 0; j < 300; j++) { c += 1.0; } }"),
              201 + 200 * 301);
    EXPECT_EQ(
        iterations("for (int i = 0; i < 3; i++) { c += 1.0; } for (int j = 0; j < 4; j++) { c += 2.0; }"), 9);
}

} // namespace lobe
