// What glslang 12's constant folder does with the cases GLSL leaves undefined. These pin the behaviour
// documented in docs/gl.md: if a glslang upgrade changes one, the table there must change too.
// The folded value is read back from the SPIR-V constant of `o = EXPR;`.
#include "lang/glsl/validate.h"
#include "tests/gl/spirv_words.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace lobe::glsl {
namespace {

struct Folded {
    bool ok = false;
    bool folded = false; // exactly one float constant and no GLSL.std.450 call left
    float value = 0.0f;
    std::string log;
};

Folded fold(const std::string& expression) {
    const std::string source =
        "#version 450 core\nlayout(location = 0) out float o;\nvoid main() { o = " + expression + "; }\n";
    SpirvResult result = to_spirv(source, Stage::Fragment, Target::Glsl450, "fold.frag");
    Folded out;
    out.ok = result.ok;
    out.log = result.log;
    if (!result.ok) return out;
    test::SpirvSummary summary = test::summarize(result.words);
    out.folded = summary.float_constants.size() == 1 && summary.ext_inst_count == 0;
    if (!summary.float_constants.empty()) out.value = test::bits_to_float(summary.float_constants.back());
    return out;
}

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

struct Case {
    const char* expression;
    float expected; // NaN means "any NaN"
};

TEST(GlFolding, UndefinedCasesFoldLikeThis) {
    const Case cases[] = {
        {"pow(-2.0, 2.0)", 4.0f}, // defined by C pow, not by GLSL (x < 0 is undefined)
        {"pow(-2.0, 3.0)", -8.0f},
        {"pow(-2.0, 0.5)", kNaN},
        {"pow(-8.0, 1.0 / 3.0)", kNaN},
        {"pow(0.0, 0.0)", 1.0f},
        {"pow(0.0, -1.0)", kInf},
        {"sqrt(-1.0)", kNaN},
        {"inversesqrt(0.0)", kInf},
        {"inversesqrt(-1.0)", kNaN},
        {"log(0.0)", -kInf},
        {"log(-1.0)", kNaN},
        {"log2(0.0)", -kInf},
        {"acos(2.0)", kNaN},
        {"asin(-2.0)", kNaN},
        {"normalize(vec3(0.0)).x", kNaN},
        {"1.0 / 0.0", kInf},
        {"-1.0 / 0.0", -kInf},
        {"0.0 / 0.0", kNaN},
        {"mod(1.0, 0.0)", kNaN},
        {"atan(0.0, 0.0)", 0.0f},
        {"smoothstep(0.5, 0.5, 0.5)", kNaN}, // edge0 >= edge1 is undefined: 0/0
        {"smoothstep(1.0, 0.0, 0.25)", 0.84375f},
        // min/max/clamp with NaN: the result depends on the operand order (b < a ? b : a).
        {"min(0.0 / 0.0, 1.0)", kNaN},
        {"min(1.0, 0.0 / 0.0)", 1.0f},
        {"max(0.0 / 0.0, 1.0)", kNaN},
        {"max(1.0, 0.0 / 0.0)", 1.0f},
        {"clamp(0.0 / 0.0, 0.0, 1.0)", kNaN},
        {"mix(1.0, 2.0, 0.0 / 0.0)", kNaN},
        {"sign(0.0 / 0.0)", 1.0f}, // not NaN
        {"step(0.0 / 0.0, 1.0)", 1.0f},
        {"exp(1000.0)", kInf},
        {"exp(-1000.0)", 0.0f},
        {"float(int(1e20))", -2147483648.0f}, // out-of-range conversion saturates to INT_MIN
        {"float(int(-1e20))", -2147483648.0f},
        {"float(uint(-1.0))", 4294967295.0f}, // UINT_MAX
        {"float(1 / 0)", 2147483647.0f},      // integer division by zero: no error
        {"float(5 % 0)", 5.0f},
        {"1e-45", 1.40129846e-45f}, // denormals are kept, not flushed
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.expression);
        Folded f = fold(c.expression);
        ASSERT_TRUE(f.ok) << f.log;
        EXPECT_TRUE(f.folded);
        if (std::isnan(c.expected))
            EXPECT_TRUE(std::isnan(f.value)) << f.value;
        else
            EXPECT_EQ(f.value, c.expected);
    }
}

TEST(GlFolding, FoldsInDoublePrecision) {
    // A float folder gives 0 and inf here; glslang keeps doubles until the SPIR-V constant is written.
    EXPECT_EQ(fold("(1.0 + 1e-10) - 1.0").value, float((1.0 + 1e-10) - 1.0));
    EXPECT_NE(fold("(1.0 + 1e-10) - 1.0").value, (1.0f + 1e-10f) - 1.0f);
    EXPECT_EQ(fold("exp2(200.0) * 1e-50").value, float(std::exp2(200.0) * 1e-50));
    EXPECT_EQ(fold("exp2(200.0)").value, kInf);  // rounded to float only at the end
    EXPECT_EQ(fold("1e39 / 1e10").value, 1e29f); // an out-of-range float literal is accepted
}

TEST(GlFolding, SomeBuiltinsAreNotFolded) {
    for (const char* expression : {"cosh(1.0)", "atanh(0.5)", "acosh(2.0)", "ldexp(1.0, 3)"}) {
        SCOPED_TRACE(expression);
        Folded f = fold(expression);
        ASSERT_TRUE(f.ok) << f.log;
        EXPECT_FALSE(f.folded);
    }
}

} // namespace
} // namespace lobe::glsl
