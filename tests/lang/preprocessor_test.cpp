// The preprocessor (lang/preprocessor.h): what the parser receives, spelled back as text, and where
// diagnostics point. The errors themselves have diagnostics goldens (tests/golden/diag/pp_*.lobe).
#include "lang/preprocessor.h"

#include <gtest/gtest.h>

#include "tests/lang/test_util.h"

namespace lobe {
namespace {

// The preprocessed tokens of `src`, one space apart; diagnostics in *diag.
std::string pp(const std::string& src, std::string* diag = nullptr) {
    SourceManager sm;
    Diagnostics d(sm);
    const uint32_t f = sm.add("t.lobe", src);
    LexResult r = preprocess(sm, f, d);
    std::string out;
    for (const Token& t : r.tokens)
        if (t.kind != Tok::Eof) out += (out.empty() ? "" : " ") + std::string(sm.text(t.span));
    if (diag)
        *diag = d.render_to_string();
    else
        EXPECT_FALSE(d.has_errors()) << d.render_to_string();
    return out;
}

// Each case: a source and the tokens the parser gets from it.
struct Case {
    const char* source;
    const char* tokens;
};
void expect_all(std::initializer_list<Case> cases) {
    for (const Case& c : cases) EXPECT_EQ(pp(c.source), c.tokens) << c.source;
}

TEST(Preprocessor, ObjectAndFunctionLikeMacros) {
    expect_all({
        {"#define PI 3.14\nx = PI;", "x = 3.14 ;"},
        {"#define SQR(x) ((x) * (x))\nSQR(a + 1)", "( ( a + 1 ) * ( a + 1 ) )"},
        {"#define F(a, b) a - b\nF((1, 2), 3)", "( 1 , 2 ) - 3"},
        {"#define F(x) x\nF", "F"}, // not followed by '(': not a call
        {"#define F() 7\nF()", "7"},
        {"#define E\nE a E", "a"},
        {"#define A 1\n#undef A\nA", "A"},
        // a `\` line continuation and a block comment carry a directive over to the next line
        {"#define TWO(x) \\\n    (x + \\\r\n x)\nTWO(y)", "( y + y )"},
        {"#define C 1 /* one\n */ + 2\nC", "1 + 2"},
    });
}

TEST(Preprocessor, RescanningFollowsC) {
    expect_all({
        // no re-expansion inside its own expansion, even through another macro
        {"#define a a b\na", "a b"},
        {"#define x y\n#define y x\nx y", "x y"},
        // arguments are expanded before substitution, and the result is rescanned
        {"#define N 4\n#define ID(x) x\nID(N)", "4"},
        {"#define f(x) x\nf(f(1))", "1"},
        {"#define g f\n#define f(x) [x]\ng(2)", "[ 2 ]"},
        // next to '##' the operands are not expanded
        {"#define N 4\n#define CAT(a, b) a ## b\nCAT(N, 2) CAT(x, N)", "N2 xN"},
        {"#define CAT(a, b) a ## b\nCAT(1, 5) CAT(<, =)", "15 <="},
    });
}

TEST(Preprocessor, ConditionalsAndIntegerExpressions) {
    expect_all({
        {"#if 1\na\n#else\nb\n#endif", "a"},
        {"#if 0\na\n#elif 2 > 1\nb\n#else\nc\n#endif", "b"},
        {"#define X\n#ifdef X\na\n#endif\n#ifndef X\nb\n#endif", "a"},
        {"#if defined X || defined(Y)\na\n#else\nb\n#endif", "b"},
        {"#if (0x10 | 010) == 24 && (~0 & 7) == 7 && -3 / 2 == -1 && -7 % 3 == -1\na\n#endif", "a"},
        {"#if (1 << 4) >> 2 == 4 && (5 ^ 3) == 6 && !0 && 2 * 3 + 1 == 7 && 1 < 2 && 2 <= 2\na\n#endif", "a"},
        // a skipped group's directives are not read (only their nesting)
        {"#if 0\n#if garbage (\n#error no\n#endif\n#bogus\n#endif\nz", "z"},
        // an #elif after a taken branch is not evaluated
        {"#if 1\na\n#elif UNDEFINED_NAME\nb\n#endif", "a"},
    });
}

TEST(Preprocessor, PredefinedMacrosAndLine) {
    expect_all({
        {"a\n__LINE__\n__FILE__ __VERSION__", "a 2 0 450"},
        {"#version 300 es\n__VERSION__", "300"},
        {"#line 40 3\n__LINE__ __FILE__\n__LINE__", "40 3 41"},
        {"#define L __LINE__\n\nL", "3"}, // the line of the use
    });
}

TEST(Preprocessor, PragmaAndExtensionAreIgnored) {
    expect_all({
        {"#pragma optimize(on)\n#extension GL_OES_standard_derivatives : enable\n# \na", "a"},
    });
}

TEST(Preprocessor, DiagnosticsPointAtTheUse) {
    const std::string d = test::diagnostics_of(
        "#define BAD(x) (x + nope)\nmaterial m { color surface() {\n    return color(BAD(1.0));\n} }\n");
    EXPECT_NE(d.find("test.lobe:3:18: error: unknown name 'nope'"), std::string::npos) << d;
    EXPECT_NE(d.find("test.lobe:1:9: note: in expansion of macro 'BAD' defined at test.lobe:1:9"),
              std::string::npos)
        << d;
    // #line renumbers the lines diagnostics show
    const std::string l = test::diagnostics_of("#line 200\nfloat f() { return nope; }\n");
    EXPECT_NE(l.find("test.lobe:200:20: error"), std::string::npos) << l;
}

TEST(Preprocessor, ProgramsUseMacrosThroughTheWholeFrontEnd) {
    auto c = test::compile_ok(R"(#version 300 es
precision highp float;
#define PI 3.14159265
#define SQR(x) ((x) * (x))
#ifndef LOBE_NO_HELPERS
highp float lambert(mediump float k) { return k / PI; }
#endif
material m {
    param float rough = 0.5;
    color brdf(vec3 L, vec3 V, highp vec3 N) {
        precision lowp float;
        return color(lambert(SQR(rough)) * max(dot(N, L), 0.0));
    }
})");
    EXPECT_FALSE(c->diagnostics().has_errors());
}

} // namespace
} // namespace lobe
