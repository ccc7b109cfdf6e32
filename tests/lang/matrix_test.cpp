// Matrices (docs/language.md, "Matrices"): lowered to column vectors, checked against oracles in
// double (inverse(m) * m = I for random well-conditioned m, determinants of known matrices,
// transpose twice = m bit for bit) and against hand-computed values for the constructors,
// products, indexing (the dynamic index clamped) and assignments.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lang/ir/eval.h"
#include "lang/passes/passes.h"
#include "tests/lang/test_util.h"

namespace lobe {
namespace {

// A mat4 from four vec4 parameters; the surface colour is (inverse(m) * m)[col][row],
// determinant(m) and transpose(transpose(m))[col][row] - m[col][row] (as `n` selects, mat2..mat4).
const char* kOracle = R"(
material oracle {
    param vec4 c0 = vec4(1.0, 0.0, 0.0, 0.0);
    param vec4 c1 = vec4(0.0, 1.0, 0.0, 0.0);
    param vec4 c2 = vec4(0.0, 0.0, 1.0, 0.0);
    param vec4 c3 = vec4(0.0, 0.0, 0.0, 1.0);
    param int n = 4;
    param int col = 0;
    param int row = 0;
    color surface() {
        mat4 m = mat4(c0, c1, c2, c3);
        if (n == 2) {
            mat2 a = mat2(m);
            mat2 p = inverse(a) * a;
            return color(p[col][row], determinant(a), transpose(transpose(a))[col][row] - a[col][row]);
        }
        if (n == 3) {
            mat3 a = mat3(m);
            mat3 p = inverse(a) * a;
            return color(p[col][row], determinant(a), transpose(transpose(a))[col][row] - a[col][row]);
        }
        mat4 p = inverse(m) * m;
        return color(p[col][row], determinant(m), transpose(transpose(m))[col][row] - m[col][row]);
    }
})";

struct Oracle {
    Module module;
    explicit Oracle(MathPolicy policy) {
        auto c = test::compile_ok(kOracle, false);
        module = c->lower(*c->user_materials().at(0), policy);
        module.math = policy;
        EXPECT_EQ(run_passes(module, {"inline"}, true), "");
    }
    // m[c][r] = cols[c][r]
    Constant at(const double (&cols)[4][4], int n, int col, int row, MathPolicy policy) {
        EvalInputs in;
        for (int c = 0; c < 4; ++c)
            in.params.push_back(Constant{Type::Vec4, {cols[c][0], cols[c][1], cols[c][2], cols[c][3]}});
        in.params.push_back(Constant::i(n));
        in.params.push_back(Constant::i(col));
        in.params.push_back(Constant::i(row));
        EvalResult r = evaluate(module, in, policy);
        EXPECT_TRUE(r.ok) << r.error;
        return r.value;
    }
};

TEST(Matrices, InverseTimesMatrixIsTheIdentityInDouble) {
    Oracle o(MathPolicy::Double);
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> u(-1, 1);
    double worst = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const int n = 2 + trial % 3;
        double m[4][4] = {};
        for (int c = 0; c < 4; ++c) // diagonally dominant: well conditioned
            for (int r = 0; r < 4; ++r) m[c][r] = float(c == r ? 3.0 + u(rng) : u(rng)); // float data
        for (int c = 0; c < n; ++c)
            for (int r = 0; r < n; ++r) {
                const double got = o.at(m, n, c, r, MathPolicy::Double).v[0];
                worst = std::max(worst, std::fabs(got - (c == r ? 1.0 : 0.0)));
            }
    }
    EXPECT_LT(worst, 1e-13);
}

TEST(Matrices, DeterminantsOfKnownMatrices) {
    Oracle o(MathPolicy::Double);
    const double diag[4][4] = {{2, 0, 0, 0}, {0, 3, 0, 0}, {0, 0, 5, 0}, {0, 0, 0, 7}};
    EXPECT_EQ(o.at(diag, 2, 0, 0, MathPolicy::Double).v[1], 6.0);
    EXPECT_EQ(o.at(diag, 3, 0, 0, MathPolicy::Double).v[1], 30.0);
    EXPECT_EQ(o.at(diag, 4, 0, 0, MathPolicy::Double).v[1], 210.0);
    // columns (1,2,3,4) (5,6,7,8) (2,6,4,8) (3,1,1,2): a mat2 block 1*6 - 5*2 = -4, the mat3 block
    // 1(6*4 - 6*7) - 5(2*4 - 6*3) + 2(2*7 - 6*3) = -18 + 50 - 8 = 24; the mat4 determinant is 72
    const double m[4][4] = {{1, 2, 3, 4}, {5, 6, 7, 8}, {2, 6, 4, 8}, {3, 1, 1, 2}};
    EXPECT_EQ(o.at(m, 2, 0, 0, MathPolicy::Double).v[1], -4.0);
    EXPECT_EQ(o.at(m, 3, 0, 0, MathPolicy::Double).v[1], 24.0);
    EXPECT_EQ(o.at(m, 4, 0, 0, MathPolicy::Double).v[1], 72.0);
    // a repeated column: singular, determinant exactly 0, inverse the zero matrix (docs/hard_cases.md)
    const double s[4][4] = {{1, 2, 3, 4}, {1, 2, 3, 4}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    for (int n : {2, 3, 4}) {
        EXPECT_EQ(o.at(s, n, 0, 0, MathPolicy::Double).v[1], 0.0) << n;
        for (int c = 0; c < n; ++c)
            for (int r = 0; r < n; ++r) EXPECT_EQ(o.at(s, n, c, r, MathPolicy::Double).v[0], 0.0) << n;
    }
}

TEST(Matrices, TransposeTwiceIsTheMatrixInEveryPolicy) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-10, 10);
    for (MathPolicy policy : {MathPolicy::Exact, MathPolicy::Fast, MathPolicy::Double}) {
        Oracle o(policy);
        double m[4][4];
        for (auto& c : m)
            for (double& x : c) x = float(u(rng));
        for (int n : {2, 3, 4})
            for (int c = 0; c < n; ++c)
                for (int r = 0; r < n; ++r) EXPECT_EQ(o.at(m, n, c, r, policy).v[2], 0.0);
    }
}

// Hand-computed values of each construct, at -O0 (the evaluator runs every op) and folded at -O2.
const char* kSemantics = R"(
material sem {
    param int i = 0;
    param int which = 0;
    color surface() {
        mat2 a = mat2(1.0, 2.0, 3.0, 4.0);       // columns (1, 2), (3, 4)
        mat3 d = mat3(2);                         // 2 on the diagonal
        mat3 up = mat3(a);                        // a in the upper left of the identity
        mat2 down = mat2(mat4(5.0));              // the upper left of diag(5)
        vec2 v = vec2(1.0, 10.0);
        mat2 b = a;
        b[1] = vec2(7.0, 8.0);                    // columns (1, 2), (7, 8)
        b[0][1] = 9.0;                            // columns (1, 9), (7, 8)
        mat2 c = a;
        c[i] = vec2(-1.0);                        // dynamic: clamped
        mat2 e = a;
        e[i][1] = 6.0;
        e *= 2.0;
        vec2 w = v;
        w *= a;                                   // v * a
        if (which == 0) return color(a * v, 0.0);                     // (31, 42)
        if (which == 1) return color(v * a, 0.0);                     // (21, 43)
        if (which == 2) return color((a * a)[1], (a * a)[0][0]);      // a*a = (7, 10), (15, 22)
        if (which == 3) return color(d[1][1], up[2][2], up[1][0]);    // 2, 1, 3
        if (which == 4) return color(down[1], down[0].y);             // (0, 5), 0
        if (which == 5) return color(b[0], b[1].y);                   // (1, 9), 8
        if (which == 6) return color(c[0].x, c[1].x, c[i].y);
        if (which == 7) return color(e[0].y, e[1].y, w.y);
        if (which == 8) return color((a - a / 2.0)[1], float(a == a) + float(a != b));
        if (which == 9) return color(outerProduct(vec2(1.0, 2.0), vec2(3.0, 4.0))[1], matrixCompMult(a, a)[1][1]);
        if (which == 10) return color((-a)[1], (1.0 + a)[0].x);
        return color(a[i], (true ? a : b)[1].y);
    }
})";

TEST(Matrices, EveryConstructHasItsGlslValue) {
    auto c = test::compile_ok(kSemantics, false);
    Module lowered = c->lower(*c->user_materials().at(0));
    struct Want {
        int which, i;
        double r, g, b;
    };
    const Want wants[] = {
        {0, 0, 31, 42, 0}, {1, 0, 21, 43, 0},  {2, 0, 15, 22, 7}, {3, 0, 2, 1, 3},    {4, 0, 0, 5, 0},
        {5, 0, 1, 9, 8},   {6, -5, -1, 3, -1}, {6, 9, 1, -1, -1}, {6, 1, 1, -1, -1},  {7, 0, 12, 8, 43},
        {7, 1, 4, 12, 43}, {8, 0, 1.5, 2, 2},  {9, 0, 4, 8, 16},  {10, 0, -3, -4, 2}, {11, 3, 3, 4, 4},
    };
    for (int level : {0, 2}) {
        Module m = lowered;
        ASSERT_EQ(run_passes(m, {"inline"}, true), "");
        ASSERT_EQ(run_passes(m, optimization_pipeline(level), true), "");
        for (const Want& w : wants) {
            EvalInputs in;
            in.params = {Constant::i(w.i), Constant::i(w.which)};
            EvalResult r = evaluate(m, in);
            ASSERT_TRUE(r.ok) << r.error;
            SCOPED_TRACE("which " + std::to_string(w.which) + " i " + std::to_string(w.i) + " -O" +
                         std::to_string(level));
            EXPECT_EQ(r.value.v[0], w.r);
            EXPECT_EQ(r.value.v[1], w.g);
            EXPECT_EQ(r.value.v[2], w.b);
        }
    }
}

// File- and material-scope matrices: a const is its initializer at each use, a global variable N
// column globals that each evaluation starts from its initializer, shared with the helpers.
TEST(Matrices, ConstAndGlobalMatrices) {
    auto c = test::compile_ok(R"(
const mat2 R = mat2(0.0, 1.0, -1.0, 0.0);   // a quarter turn
mat2 acc = mat2(1.0);
void turn() { acc = R * acc; }
material g {
    const mat3 K = mat3(2.0);
    color surface() {
        turn();
        turn();                                 // acc = R R = -I
        acc[1][0] += 0.5;
        return color(acc[0][0], acc[1][1], acc[1][0] + K[2][2] + determinant(R));
    }
})",
                              false);
    Module lowered = c->lower(*c->user_materials().at(0));
    EXPECT_EQ(lowered.global_vars.size(), 2u); // acc's two columns
    for (int level : {-1, 0, 2}) {
        Module m = lowered;
        if (level >= 0) {
            ASSERT_EQ(run_passes(m, {"inline"}, true), "");
            ASSERT_EQ(run_passes(m, optimization_pipeline(level), true), "");
        }
        for (int run = 0; run < 2; ++run) { // each evaluation starts afresh
            EvalResult r = evaluate(m, {});
            ASSERT_TRUE(r.ok) << r.error;
            EXPECT_EQ(r.value.v[0], -1.0) << level;
            EXPECT_EQ(r.value.v[1], -1.0) << level;
            EXPECT_EQ(r.value.v[2], 3.5) << level;
        }
    }
}

// A call of a function returning a mat4 is lowered as 4 calls (one per column): the inlined-size
// budget counts it so, or chains of such calls would pass sema 4^depth times too small.
TEST(Matrices, TheInlineBudgetCountsAMatrixCallOncePerColumn) {
    std::string src = "mat4 f0(mat4 m) { return m * m; }\n";
    for (int k = 1; k <= 7; ++k)
        src += "mat4 f" + std::to_string(k) + "(mat4 m) { return f" + std::to_string(k - 1) + "(m) * f" +
               std::to_string(k - 1) + "(m); }\n";
    src += "material m { color surface() { return f7(mat4(1.0))[0].xyz; } }\n";
    EXPECT_NE(test::diagnostics_of(src).find("once its calls are inlined"), std::string::npos)
        << test::diagnostics_of(src);
}

} // namespace
} // namespace lobe
