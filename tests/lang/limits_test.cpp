// The front end's limits beyond nesting and inlining (docs/limits.md): the work per shading point
// (sema on the source, the pipeline on the prepared module with the environment integral), the
// parameters of a material and the functions of a compilation.
#include <gtest/gtest.h>

#include <stdexcept>

#include "lang/pipeline.h"
#include "lang/preprocessor.h"
#include "tests/lang/test_util.h"

namespace lobe {
namespace {

// A loop of `trips` around a body of `terms` additions.
std::string loop_material(int trips, int terms) {
    std::string body = "c = c";
    for (int k = 0; k < terms; ++k) body += " + sin(float(i) * " + std::to_string(k + 1) + ".0)";
    return "material m { color surface() { float c = 0.0; for (int i = 0; i < " + std::to_string(trips) +
           "; i++) { " + body + "; } return color(c); } }";
}

TEST(WorkBudget, SemaWeighsTheLoopBodyBySize) {
    // 60000 trips of a body of about 6 nodes per term: 40 terms is ~15M, 60 is 22140012
    EXPECT_EQ(test::diagnostics_of(loop_material(60000, 40)), "");
    const std::string d = test::diagnostics_of(loop_material(60000, 60));
    EXPECT_NE(d.find("'surface' executes 22140012 operations"), std::string::npos) << d.substr(0, 200);
    EXPECT_NE(d.find("error: 'surface' executes "), std::string::npos) << d;
    EXPECT_NE(d.find("operations per shading point (each loop body's size times its trips, nested loops "
                     "multiplied, calls counted by their callee's work), beyond the 16777216 that lobe runs"),
              std::string::npos)
        << d;
    EXPECT_NE(d.find("1:20: error"), std::string::npos) << d; // at the entry's name
}

TEST(WorkBudget, CallsCountTheirCalleesWork) {
    // h: 100 trips of a body of ~300 nodes, ~30k operations per call. 300 calls are within, 600 beyond
    // (with 61201 loop iterations: within the loop limit, which alone would let them through).
    std::string terms = "s = s";
    for (int k = 0; k < 50; ++k) terms += " + sin(x + float(j) * " + std::to_string(k + 1) + ".0)";
    const std::string helper =
        "float h(float x) { float s = 0.0; for (int j = 0; j < 100; j++) { " + terms + "; } return s; }\n";
    auto src = [&](int trips) {
        return helper + "material m { color surface() { float c = 0.0; for (int i = 0; i < " +
               std::to_string(trips) + "; i++) { c += h(float(i)); } return color(c); } }";
    };
    EXPECT_EQ(test::diagnostics_of(src(300)), "");
    const std::string d = test::diagnostics_of(src(600));
    EXPECT_NE(d.find("'surface' executes "), std::string::npos) << d.substr(0, 300);
    EXPECT_EQ(d.find("iterations per shading point"), std::string::npos) << d.substr(0, 300);
}

TEST(WorkBudget, ThePipelineCountsTheEnvironmentIntegral) {
    // A brdf whose own code is small enough for sema, but whose environment integral of 32768
    // directions runs it beyond the budget on the prepared module: refused before anything runs.
    std::string lobe = "0.0";
    for (int k = 0; k < 200; ++k) lobe = "sin(" + lobe + " + L.x * " + std::to_string(k + 1) + ".0)";
    auto c =
        test::compile_ok("material m { color brdf(vec3 L, vec3 V, vec3 N) { return color(" + lobe + "); } }");
    PipelineOptions opts;
    opts.reflection.env_samples = 32768;
    PreparedModule p = prepare_material(test::lower_first(*c), opts);
    EXPECT_GT(work_per_point(p.module), kMaxWorkPerPoint);
    EXPECT_LE(loop_iterations(p.module), kMaxLoopIterations); // the loop limit alone lets it through
    try {
        check_loop_budget(p.module, "material 'm'");
        ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("material 'm': it executes "), std::string::npos) << e.what();
    }
    // with 1024 directions it fits
    opts.reflection.env_samples = 1024;
    EXPECT_NO_THROW(check_loop_budget(prepare_material(test::lower_first(*c), opts).module, "m"));
}

TEST(WorkBudget, EveryStdlibMaterialFitsWithTheLargestEnvironmentIntegral) {
    auto c = test::compile_ok("");
    for (const std::string& name : c->material_names()) {
        const MaterialDecl* m = c->find_material(name);
        ASSERT_NE(m, nullptr);
        PipelineOptions opts;
        opts.reflection.env_samples = 32768; // the most a scene may ask (docs/limits.md)
        for (EnvScheme s : {EnvScheme::Cosine, EnvScheme::Lobe}) {
            opts.reflection.env_scheme = s;
            const Module p = prepare_material(c->lower(*m), opts).module;
            EXPECT_NO_THROW(check_loop_budget(p, name)) << name << ": " << work_per_point(p);
        }
    }
}

TEST(Limits, ParametersPerMaterial) {
    auto params = [](int n) {
        std::string s = "material m {\n";
        for (int k = 0; k < n; ++k) s += "    param float p" + std::to_string(k) + " = 1.0;\n";
        return s + "    color surface() { return color(p0); }\n}\n";
    };
    EXPECT_EQ(test::diagnostics_of(params(kMaxParams)), "");
    const std::string d = test::diagnostics_of(params(kMaxParams + 1));
    EXPECT_NE(d.find(std::to_string(kMaxParams + 2) + ":17: error: material 'm' declares 97 parameters, "
                                                      "beyond the 96 that fit the uniforms"),
              std::string::npos)
        << d;
}

TEST(Limits, FunctionsPerCompilation) {
    auto funcs = [](int n) {
        std::string s;
        for (int k = 0; k < n; ++k) s += "float f" + std::to_string(k) + "(float x) { return x; }\n";
        return s + "material m { color surface() { return color(f0(1.0)); } }\n";
    };
    EXPECT_EQ(test::diagnostics_of(funcs(kMaxFunctions - 1)), ""); // + surface
    const std::string d = test::diagnostics_of(funcs(kMaxFunctions + 5));
    EXPECT_NE(d.find(std::to_string(kMaxFunctions + 1) +
                     ":7: error: more than 4096 functions in one compilation, the most lobe takes"),
              std::string::npos)
        << d.substr(0, 400);
}

// Untrusted input to the preprocessor: `#define A{k} A{k-1} A{k-1}` doubles at each level; the
// tokens expansion produces per file are bounded (kMaxMacroTokens), quickly, with one error.
TEST(Limits, MacroExpansionSize) {
    std::string src = "#define A0 1.0\n";
    for (int k = 1; k <= 40; ++k)
        src += "#define A" + std::to_string(k) + " A" + std::to_string(k - 1) + " + A" +
               std::to_string(k - 1) + "\n";
    src += "float f() { return A40; }\n";
    const std::string d = test::diagnostics_of(src);
    EXPECT_NE(d.find("error: macro expansion produces more than " + std::to_string(kMaxMacroTokens) +
                     " tokens in this file (docs/limits.md)"),
              std::string::npos)
        << d.substr(0, 300);
    EXPECT_EQ(d.find("error", d.find("error") + 1), std::string::npos) << d.substr(0, 600); // one error
}

// Nesting: a chain of macros (each frame stays on the expander's stack while its body is rescanned)
// and arguments that call macros (expanded by recursion) are bounded by kMaxMacroDepth, no crash.
TEST(Limits, MacroExpansionDepth) {
    std::string chain = "#define M0 1.0\n";
    for (int k = 1; k <= 300; ++k)
        chain += "#define M" + std::to_string(k) + " M" + std::to_string(k - 1) + "\n";
    EXPECT_EQ(test::diagnostics_of(chain + "float f() { return M150; }\n"), "");
    const std::string depth_error = "macro expansion nested more than " + std::to_string(kMaxMacroDepth) +
                                    " levels deep (docs/limits.md)";
    std::string d = test::diagnostics_of(chain + "float f() { return M300; }\n");
    EXPECT_NE(d.find(depth_error), std::string::npos) << d.substr(0, 300);
    std::string args = "#define F(x) x\nfloat f() { return ";
    for (int k = 0; k < 1000; ++k) args += "F(";
    args += "1.0" + std::string(1000, ')') + "; }\n";
    d = test::diagnostics_of(args);
    EXPECT_NE(d.find(depth_error), std::string::npos) << d.substr(0, 300);
}

} // namespace
} // namespace lobe
