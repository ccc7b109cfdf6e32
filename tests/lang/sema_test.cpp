#include <gtest/gtest.h>

#include "lang/builtins.h"
#include "lang/pipeline.h"
#include "lang/ir/eval.h"
#include "tests/lang/test_util.h"

namespace lobe {
namespace {

using test::compile_ok;
using test::diagnostics_of;

const Stmt& body_stmt(const Compilation& c, size_t func, size_t k) {
    return *c.program().units.back().funcs.at(func)->body->body.at(k);
}

TEST(Sema, ImplicitIntToFloatBecomesAConvertNode) {
    auto c = compile_ok("float f() { float x = 1; return x + 2; }");
    const Stmt& decl = body_stmt(*c, 0, 0);
    EXPECT_EQ(decl.vars[0]->init->kind, ExprKind::Convert);
    EXPECT_EQ(decl.vars[0]->init->type, Type::Float);
    const Stmt& ret = body_stmt(*c, 0, 1);
    EXPECT_EQ(ret.value->type, Type::Float);
    EXPECT_EQ(ret.value->args[1]->kind, ExprKind::Convert);
}

TEST(Sema, ScalarOperandsOfVectorArithmeticAreSplatted) {
    auto c = compile_ok("vec3 f(vec3 v) { return v * 2.0 + 1; }");
    const Stmt& ret = body_stmt(*c, 0, 0);
    EXPECT_EQ(ret.value->type, Type::Vec3);
    EXPECT_EQ(ret.value->args[1]->kind, ExprKind::Convert); // 1 -> 1.0 -> vec3(1.0)
    EXPECT_EQ(ret.value->args[1]->type, Type::Vec3);
}

TEST(Sema, OverloadResolutionPrefersExactMatches) {
    auto c = compile_ok("vec3 f(vec3 v) { return max(v, 0.0); }  float g(float x) { return max(x, 1); }");
    const Expr& call = *body_stmt(*c, 0, 0).value;
    ASSERT_EQ(call.ref, RefKind::Builtin);
    EXPECT_EQ(builtin(call.index).args[1], Type::Float); // the G(G, float) overload
    const Expr& call2 = *body_stmt(*c, 1, 0).value;
    EXPECT_EQ(call2.type, Type::Float);
}

TEST(Sema, UserFunctionsShadowBuiltins) {
    auto c = compile_ok("vec3 normalize(vec3 v) { return v; }  vec3 f(vec3 v) { return normalize(v); }");
    const Expr& call = *body_stmt(*c, 1, 0).value;
    EXPECT_EQ(call.ref, RefKind::UserFunc);
}

TEST(Sema, LoopTripCountsUseTheCountersArithmetic) {
    auto c = compile_ok(R"(float f() {
    float s = 0.0;
    for (int i = 0; i < 8; i++) s += 1.0;
    for (int i = 8; i >= 0; i -= 2) s += 1.0;
    for (float x = 0.0; x < 1.0; x += 0.1) s += 1.0;
    return s;
})");
    EXPECT_EQ(body_stmt(*c, 0, 1).trip_count, 8);
    EXPECT_EQ(body_stmt(*c, 0, 2).trip_count, 5);
    int trips = 0;
    for (float x = 0.0f; x < 1.0f; x += 0.1f) ++trips; // the same float steps as the shader
    EXPECT_EQ(body_stmt(*c, 0, 3).trip_count, trips);
}

TEST(Sema, MaterialFormsAreDetected) {
    auto c = compile_ok(R"(material a { color brdf(vec3 L, vec3 V, vec3 N) { return color(1.0) / PI; } }
material b { color surface() { return ambient; } })");
    auto mats = c->user_materials();
    ASSERT_EQ(mats.size(), 2u);
    EXPECT_EQ(c->lower(*mats[0]).form, MaterialForm::Brdf);
    EXPECT_EQ(c->lower(*mats[1]).form, MaterialForm::Surface);
}

TEST(Sema, ParamDefaultsAndRangesAreFolded) {
    auto c = compile_ok(R"(const float K = 2.0;
material m {
    param float n = K * 16.0 in [1, 2 * 500];
    param color kd = color(0.25, 0.5, 1);
    color surface() { return kd * n; }
})");
    Module mod = c->lower(*c->user_materials()[0]);
    EXPECT_EQ(mod.params[0].def.v[0], 32.0);
    EXPECT_EQ(mod.params[0].hi->v[0], 1000.0);
    EXPECT_EQ(mod.params[1].def.v[2], 1.0);
}

TEST(Sema, ErrorsAreReportedWithLocations) {
    std::string out = diagnostics_of("float f() { return nromalize(vec3(1.0)).x; }");
    EXPECT_NE(out.find("test.lobe:1:20: error: unknown function 'nromalize'"), std::string::npos) << out;
    EXPECT_NE(out.find("note: did you mean 'normalize'?"), std::string::npos) << out;
}

TEST(Sema, StdlibChecksClean) {
    Compilation c;
    EXPECT_TRUE(c.load({}, test::stdlib_inputs())) << c.diagnostics().render_to_string();
    EXPECT_EQ(c.diagnostics().warning_count(), 0) << c.diagnostics().render_to_string();
}

} // namespace
// Lines end with \n, \r\n or a lone \r (classic Mac files): diagnostics give the same line, column
// and source line for all three, and a // comment ends at any of them.
TEST(Diagnostics, EveryLineEndingCountsLines) {
    const std::vector<std::string> lines = {"material m {",
                                            "    param color kd = color(0.5); // the albedo",
                                            "    color brdf(vec3 L, vec3 V, vec3 N) {",
                                            "        return kd * undefined_name;",
                                            "    }",
                                            "}"};
    std::string first;
    for (const std::string eol : {"\n", "\r\n", "\r"}) {
        std::string src;
        for (const auto& l : lines) src += l + eol;
        const std::string d = test::diagnostics_of(src);
        EXPECT_NE(d.find("test.lobe:4:21: error:"), std::string::npos) << d;
        EXPECT_NE(d.find("        return kd * undefined_name;\n"), std::string::npos) << d;
        EXPECT_EQ(d.find('\r'), std::string::npos) << d;
        if (first.empty()) first = d;
        EXPECT_EQ(d, first); // the very same report
    }
}

// Inlining is bounded before any pass runs: functions that each call the next twice, 40 deep,
// would inline 2^40 copies (and used to run for ever); a long chain of single calls is fine.
TEST(Sema, InlinedSizeHasABudget) {
    std::string src = "float f0(float x) { return x; }\n";
    for (int i = 1; i <= 40; ++i)
        src += "float f" + std::to_string(i) + "(float x) { return f" + std::to_string(i - 1) + "(x) + f" +
               std::to_string(i - 1) + "(x * 0.5); }\n";
    const std::string d =
        test::diagnostics_of(src + "material m { color surface() { return color(f40(1.0)); } }");
    EXPECT_NE(d.find("'surface' would grow to more than 4194304 nodes once its calls are inlined, beyond the "
                     "limit of 1048576 (docs/limits.md)"),
              std::string::npos)
        << d;
    EXPECT_NE(d.find("note: the call to 'f40' alone inlines more than 4194304 nodes"), std::string::npos)
        << d;
    // 12 levels of doubling stay inside the budget
    std::string small = "float f0(float x) { return x; }\n";
    for (int i = 1; i <= 12; ++i)
        small += "float f" + std::to_string(i) + "(float x) { return f" + std::to_string(i - 1) + "(x) + f" +
                 std::to_string(i - 1) + "(x * 0.5); }\n";
    EXPECT_EQ(test::diagnostics_of(small + "material m { color surface() { return color(f12(1.0)); } }"), "");
}

TEST(Sema, ALongCallChainInlinesCompletely) {
    std::string src = "float f0(float x) { return x; }\n";
    for (int i = 1; i < 3000; ++i)
        src +=
            "float f" + std::to_string(i) + "(float x) { return f" + std::to_string(i - 1) + "(x) + 1.0; }\n";
    auto c = test::compile_ok(src + "material m { color surface() { return color(f2999(1.0)); } }");
    std::string err;
    Module m = library_module(test::lower_first(*c), &err);
    ASSERT_TRUE(err.empty()) << err; // the inline pass no longer gives up after 1000 levels
    ASSERT_EQ(m.functions.size(), 1u);
    EvalResult r = evaluate(m, {});
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.value.v[0], 3000.0);
}

} // namespace lobe
