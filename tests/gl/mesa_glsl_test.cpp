// What Mesa (the compiler that runs the GLSL on llvmpipe) accepts and computes, next to glslang: the
// reserved-word table in lang/glsl/reserved.cpp and the undefined-case table in docs/gl.md.
#include "lang/glsl/reserved.h"
#include "lang/glsl/validate.h"
#include "runtime/gl/draw.h"
#include "tests/gl/gl_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <set>

namespace lobe::gl {
namespace {

using glsl::Target;
constexpr Target kTargets[] = {Target::Glsl450, Target::Glsl330, Target::Essl300};

std::string local_variable_shader(Target target, std::string_view name) {
    const std::string n(name);
    return std::string(glsl::version_directive(target)) + "\n" +
           (target == Target::Essl300 ? "precision highp float;\n" : "") +
           "out vec4 o;\nvoid main() { float " + n + " = 1.0; o = vec4(" + n + "); }\n";
}

TEST(GlMesaGlsl, ReservedListIsWhatGlslangOrMesaRejects) {
    ASSERT_TRUE(test::require_context());
    std::set<std::string_view> words = {"color",  "light",     "texture", "normalize",
                                        "demote", "float16_t", "x_"};
    for (Target target : kTargets)
        for (std::string_view word : glsl::reserved_words(target)) words.insert(word);
    for (Target target : kTargets) {
        SCOPED_TRACE(std::string(glsl::target_name(target)));
        for (std::string_view word : words) {
            const std::string source = local_variable_shader(target, word);
            const bool mesa = ShaderProgram::compiles(ShaderStage::Fragment, source);
            const bool glslang = glsl::validate(source, glsl::Stage::Fragment, target, "w.frag").ok;
            EXPECT_EQ(glsl::is_reserved_identifier(word, target), !mesa || !glslang)
                << word << ": mesa " << mesa << ", glslang " << glslang;
        }
    }
}

TEST(GlMesaGlsl, DoubleUnderscoreIsAWarning) {
    ASSERT_TRUE(test::require_context());
    for (Target target : kTargets) {
        std::string log;
        EXPECT_TRUE(
            ShaderProgram::compiles(ShaderStage::Fragment, local_variable_shader(target, "a__b"), &log));
        EXPECT_NE(log.find("reserved `__'"), std::string::npos) << log;
    }
}

TEST(GlMesaGlsl, AcceptsEveryTargetInTheCoreContext) {
    ASSERT_TRUE(test::require_context());
    // #version 300 es runs in the 4.5 core context (ARB_ES3_compatibility).
    for (Target target : kTargets) {
        const std::string source = local_variable_shader(target, "x");
        std::string log;
        EXPECT_TRUE(ShaderProgram::compiles(ShaderStage::Fragment, source, &log))
            << glsl::target_name(target) << log;
    }
}

// Evaluates each expression of a, b, c on llvmpipe (inputs from uniforms: computed at run time) and with
// the inputs as constants (folded by Mesa's compiler). One program, pixel i = expression i.
struct Probe {
    const char* expression;
    float a, b, c;
    float runtime; // what llvmpipe computes; NaN = any NaN
    float folded;  // what Mesa's constant folder computes
};

void check(const std::vector<Probe>& probes) {
    std::string uniform_body, constant_body;
    for (size_t i = 0; i < probes.size(); ++i) {
        const Probe& p = probes[i];
        char line[512];
        std::snprintf(line, sizeof line,
                      "    if (px == %zu) { float a = u[%zu].x, b = u[%zu].y, c = u[%zu].z; r = %s; }\n", i,
                      i, i, i, p.expression);
        uniform_body += line;
        std::snprintf(line, sizeof line,
                      "    if (px == %zu) { const float a = %.9g, b = %.9g, c = %.9g; r = %s; }\n", i,
                      double(p.a), double(p.b), double(p.c), p.expression);
        constant_body += line;
    }
    const auto shader = [&](const std::string& declarations, const std::string& body) {
        return "#version 450 core\n" + declarations +
               "layout(location = 0) out vec4 o;\nvoid main() {\n"
               "    int px = int(gl_FragCoord.x);\n    float r = 0.0;\n" +
               body + "    o = vec4(r, 0.0, 0.0, 1.0);\n}\n";
    };
    ShaderProgram runtime = ShaderProgram::from_source(
        test::kPassThroughVertex,
        shader("uniform vec3 u[" + std::to_string(probes.size()) + "];\n", uniform_body));
    ShaderProgram folded = ShaderProgram::from_source(test::kPassThroughVertex, shader("", constant_body));
    ASSERT_TRUE(runtime.ok()) << runtime.log();
    ASSERT_TRUE(folded.ok()) << folded.log();
    std::vector<float> inputs;
    for (const Probe& p : probes) inputs.insert(inputs.end(), {p.a, p.b, p.c});
    const Uniform u = Uniform::array("u", UniformType::Vec3, inputs);
    const Mesh mesh = test::fullscreen_triangle();
    DrawOptions o;
    o.width = int(probes.size());
    o.height = 1;
    DrawResult r = draw(runtime, {&mesh, 1}, {&u, 1}, o);
    DrawResult f = draw(folded, {&mesh, 1}, {}, o);
    ASSERT_TRUE(r.ok && f.ok) << r.error << f.error;
    const auto same = [](float got, float want) { return std::isnan(want) ? std::isnan(got) : got == want; };
    for (size_t i = 0; i < probes.size(); ++i) {
        const Probe& p = probes[i];
        SCOPED_TRACE(std::string(p.expression) + " with a=" + std::to_string(p.a) +
                     " b=" + std::to_string(p.b) + " c=" + std::to_string(p.c));
        EXPECT_TRUE(same(r.rgb[i * 3], p.runtime))
            << "runtime " << r.rgb[i * 3] << ", documented " << p.runtime;
        EXPECT_TRUE(same(f.rgb[i * 3], p.folded)) << "folded " << f.rgb[i * 3] << ", documented " << p.folded;
    }
}

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

TEST(GlMesaGlsl, UndefinedCasesOnLlvmpipe) {
    ASSERT_TRUE(test::require_context());
    check({
        // pow is exp2(y * log2(x)) at run time: NaN for any x < 0, 0 for x = 0; the folder uses C pow.
        {"pow(a, b)", -2, 2, 0, kNaN, 4},
        {"pow(a, b)", -2, 0.5f, 0, kNaN, kNaN},
        {"pow(a, b)", -8, 1.0f / 3.0f, 0, kNaN, kNaN},
        {"pow(a, b)", 0, 0, 0, 0, 1},
        {"pow(a, b)", 0, -1, 0, 0, kInf},
        {"sqrt(a)", -1, 0, 0, kNaN, kNaN},
        {"inversesqrt(a)", 0, 0, 0, kInf, kInf},
        {"log(a)", 0, 0, 0, -kInf, -kInf},
        {"log(a)", -1, 0, 0, kNaN, kNaN},
        {"log2(a)", 0, 0, 0, -kInf, -kInf},
        {"inversesqrt(a)", -1, 0, 0, kNaN, kNaN},
        {"acos(a)", 2, 0, 0, kNaN, kNaN},
        {"asin(a)", -2, 0, 0, kNaN, kNaN},
        {"exp(a)", 1000, 0, 0, kInf, kInf},
        {"normalize(vec3(a)).x", 0, 0, 0, kNaN, kNaN},
        {"a / b", 1, 0, 0, kInf, kInf},
        {"a / b", 0, 0, 0, kNaN, kNaN},
        {"mod(a, b)", 1, 0, 0, kNaN, kNaN},
        // min/max/clamp return the non-NaN operand at run time; the folder depends on the order.
        {"min(a / b, c)", 0, 0, 1, 1, 1},
        {"min(c, a / b)", 0, 0, 1, 1, kNaN},
        {"max(a / b, c)", 0, 0, 1, 1, 1},
        {"max(c, a / b)", 0, 0, 1, 1, kNaN},
        {"clamp(a / b, 0.0, c)", 0, 0, 1, 0, 0},
        {"sign(a / b)", 0, 0, 0, 0, 0},
        {"atan(a, b)", 0, 0, 0, 2.35619116f, 0}, // 3π/4 at run time
        {"smoothstep(a, a, b)", 0.5f, 0.5f, 0, 0, 0},
        {"float(int(a) / int(b))", 1, 0, 0, 0, 0},
        {"float(int(a) % int(b))", 5, 0, 0, -1, 0},
        {"float(uint(a))", -1, 0, 0, 4294967295.0f, 4294967295.0f},
        // Mesa's folder saturates to INT_MIN like glslang; at run time float(int(x)) becomes trunc(x).
        {"float(int(a))", 1e20f, 0, 0, 1e20f, -2147483648.0f},
        // Denormals: kept by a plain copy, flushed to zero by arithmetic (inputs and results).
        {"a", 1e-40f, 0, 0, 1e-40f, 1e-40f},
        {"a + b", 1e-40f, 0, 0, 0, 1e-40f},
        {"a * b", 1e-39f, 1e10f, 0, 0, 1e-39f * 1e10f},
        {"a * b", 1e-20f, 1e-20f, 0, 0, 1e-20f * 1e-20f},
        // No contraction: a*b+c and fma() both round the product first (the fused result is 2^-24).
        {"a * b + c", 1.000244140625f, 1.000244140625f, -1.00048828125f, 0, 0},
        {"fma(a, b, c)", 1.000244140625f, 1.000244140625f, -1.00048828125f, 0, 0},
        // Division and sqrt are correctly rounded; exp/pow are not.
        {"a / b", 22, 7, 0, 22.0f / 7.0f, 22.0f / 7.0f},
        {"sqrt(a)", 2, 0, 0, std::sqrt(2.0f), std::sqrt(2.0f)},
        {"exp(a)", 1, 0, 0, 2.71828198f, 2.71828175f},
        {"pow(a, b)", 2, 0.5f, 0, 1.41421378f, 1.41421354f},
    });
}

} // namespace
} // namespace lobe::gl
