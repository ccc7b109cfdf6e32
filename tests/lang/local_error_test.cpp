// Per-op local error (lang/analysis/local_error.h, `lobe check --accuracy`): the measure against hand
// computations, the ranking on planted cancellations and their rewrites, the sampling's promises
// (what the renderer guarantees, the hard cases, the ranges), and determinism.
#include "lang/analysis/local_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/lang/test_util.h"

namespace lobe {
namespace {

struct Measured {
    std::unique_ptr<Compilation> comp;
    Module module;
    LocalErrorReport report;
};

Measured measure(const std::string& source, const std::string& material = "", int samples = 4096,
                 uint64_t seed = 1) {
    Measured out;
    out.comp = test::compile_ok(source);
    const MaterialDecl* mat =
        material.empty() ? out.comp->user_materials().at(0) : out.comp->find_material(material);
    EXPECT_NE(mat, nullptr);
    std::string err;
    out.module = local_error_module(out.comp->lower(*mat, MathPolicy::Double), &err);
    EXPECT_EQ(err, "");
    LocalErrorOptions o;
    o.samples = samples;
    o.seed = seed;
    out.report = measure_local_error(out.module, o);
    return out;
}

LineCol where(const Measured& m, const OpLocalError& e) {
    return m.comp->sources().line_col(e.loc.file, e.loc.begin);
}

// The line and column (1-based) of the first occurrence of `needle` in `text`, at `offset` into it.
LineCol find(const std::string& text, const std::string& needle, size_t offset) {
    const size_t at = text.find(needle) + offset;
    LineCol lc{1, 1};
    for (size_t k = 0; k < at; ++k) text[k] == '\n' ? (++lc.line, lc.col = 1) : ++lc.col;
    return lc;
}

// A Beckmann-style lobe whose tan²-like term is written 1 - c², c = N·V: at normal incidence the
// subtraction cancels the rounding of c (the classic hazard of issue 10's hard-case list).
std::string planted(const std::string& s2 = "1.0 - c * c", const std::string& gap = "") {
    return R"(
material planted {
    param color kd = color(0.5);
    param float m = 0.3 in [0.01, 1];

    color brdf(vec3 L, vec3 V, vec3 N) {
        float c = dot(N, V);)" +
           gap + R"(
        float s2 = )" +
           s2 + R"(;
        float d = exp(-s2 / (m * m));
        return kd / PI + color(d * max(dot(N, L), 0.0));
    }
}
)";
}

TEST(LocalError, BitsLostByHand) {
    EXPECT_EQ(bits_lost(1.0, 1.0f), 0);
    EXPECT_EQ(bits_lost(0.1, 0.1f), 0); // the correctly rounded float: nothing lost beyond rounding
    EXPECT_DOUBLE_EQ(bits_lost(1.0, std::nextafter(1.0f, 2.0f)), 1.0);            // 1 ulp: log2(2)
    EXPECT_DOUBLE_EQ(bits_lost(1.5, 1.5f + 3 * 0x1p-23f), 2.0);                   // 3 ulps: log2(4)
    EXPECT_DOUBLE_EQ(bits_lost(-1.5, -1.5f - 7 * 0x1p-23f), 3.0);                 // signs: the same
    EXPECT_DOUBLE_EQ(bits_lost(1.0, std::nextafter(1.0f, 0.0f)), std::log2(1.5)); // half an ulp of 1
    EXPECT_EQ(bits_lost(1e-8, 0.0f), kFloatBits);    // a zero for a non-zero: no bit right
    EXPECT_EQ(bits_lost(1e-8, -1e-8f), kFloatBits);  // the wrong sign
    EXPECT_EQ(bits_lost(0.0, -0.0f), 0);             // +0 and -0 are one
    EXPECT_EQ(bits_lost(1.0, INFINITY), kFloatBits); // finite double, non-finite float
    EXPECT_EQ(bits_lost(1.0, NAN), kFloatBits);
    EXPECT_EQ(bits_lost(NAN, 1.0f), kFloatBits);
    EXPECT_EQ(bits_lost(NAN, NAN), 0);
    EXPECT_EQ(bits_lost(INFINITY, INFINITY), 0);
    EXPECT_EQ(bits_lost(-INFINITY, INFINITY), kFloatBits);
    EXPECT_EQ(bits_lost(1e39, INFINITY), kFloatBits); // float cannot hold it: overflow
    // below the normals the ulp is 2^-149: 0 for the smallest subnormal is 1 ulp, not 24 bits
    EXPECT_DOUBLE_EQ(bits_lost(0x1p-149, 0.0f), 1.0);
    EXPECT_EQ(bits_lost(1e-50, 0.0f), 0); // rounds to 0 itself
}

TEST(LocalError, VectorIsJudgedAsAWhole) {
    // (1, 2^-30) against (1, 0): the small component is all wrong, the vector within 2^-7 ulp of 1
    const double exact[2] = {1.0, 0x1p-30};
    const float computed[2] = {1.0f, 0.0f};
    EXPECT_NEAR(bits_lost(exact, computed), std::log2(1 + 0x1p-7), 1e-12);
    const double cancelled[3] = {1e-6, -2e-6, 3e-6}; // a sum that cancels as a whole
    const float noise[3] = {0.0f, 0.0f, 0.0f};
    EXPECT_EQ(bits_lost(cancelled, noise), kFloatBits);
}

Inst float_op(Op op) {
    Inst i;
    i.op = op;
    i.type = Type::Float;
    i.result = 3;
    i.args = {1, 2};
    return i;
}

TEST(LocalError, OpOnExactlyRoundedInputsByHand) {
    // a - b with a = 1 + 2^-20 + 2^-40 (a double), b = 1: float sees a = 1 + 2^-20 and gives 2^-20;
    // the double result 2^-20 + 2^-40 is a float (2^-20 (1 + 2^-20)), 2^-40 = 8 ulps of 2^-20 away
    const Constant a = Constant::f(1 + 0x1p-20 + 0x1p-40), b = Constant::f(1);
    const Constant args[2] = {a, b};
    Constant f;
    EXPECT_DOUBLE_EQ(op_bits_lost(float_op(Op::Sub), args, Constant::f(0x1p-20 + 0x1p-40), &f),
                     std::log2(9.0));
    EXPECT_EQ(f.v[0], 0x1p-20);
    // a product of floats is exact in double, and float rounds it correctly: 0 bits
    const Constant exact[2] = {Constant::f(1 + 0x1p-23), Constant::f(3 + 0x1p-22)};
    const double p = (1 + 0x1p-23) * (3 + 0x1p-22);
    EXPECT_EQ(op_bits_lost(float_op(Op::Mul), exact, Constant::f(p)), 0);
    // a vector op through the same table: normalize((3, 4)) = (0.6, 0.8), each within rounding
    Inst n;
    n.op = Op::Normalize;
    n.type = Type::Vec2;
    n.result = 2;
    n.args = {1};
    const Constant v[1] = {Constant{Type::Vec2, {3, 4, 0, 0}}};
    EXPECT_EQ(op_bits_lost(n, v, Constant{Type::Vec2, {0.6, 0.8, 0, 0}}), 0);
}

TEST(LocalError, MeasuresComputingFloatOpsOnly) {
    EXPECT_TRUE(measures_local_error(Op::Sub, Type::Float));
    EXPECT_TRUE(measures_local_error(Op::Dot, Type::Float));
    EXPECT_TRUE(measures_local_error(Op::Pow, Type::Vec3));
    EXPECT_TRUE(measures_local_error(Op::Convert, Type::Float));
    EXPECT_FALSE(measures_local_error(Op::Sub, Type::Int));
    EXPECT_FALSE(measures_local_error(Op::Lt, Type::Bool));
    EXPECT_FALSE(measures_local_error(Op::Swizzle, Type::Float));
    EXPECT_FALSE(measures_local_error(Op::Select, Type::Vec3));
    EXPECT_FALSE(measures_local_error(Op::Param, Type::Float));
}

TEST(LocalError, PlantedCancellationRanksFirst) {
    const Measured m = measure(planted());
    ASSERT_FALSE(m.report.ops.empty());
    const OpLocalError& top = m.report.ops[0];
    EXPECT_EQ(top.op, Op::Sub);
    EXPECT_GE(top.max_bits, 15);
    EXPECT_TRUE(top.in_material_file);
    const LineCol lc = where(m, top);
    EXPECT_EQ(lc.line, 8u); // float s2 = 1.0 - c * c;
    EXPECT_EQ(lc.col, 24u); // the '-'
    // its worst case is at or near normal incidence
    const AccuracySample& s = m.report.samples[top.worst_sample];
    EXPECT_GT(s.N[0] * s.V[0] + s.N[1] * s.V[1] + s.N[2] * s.V[2], 0.999);
    EXPECT_EQ(m.report.failed, 0);
}

TEST(LocalError, MovedCancellationMovesTheReport) {
    for (const std::string& gap : {std::string(""), std::string("\n\n        float unused = 2.0;\n")}) {
        for (const std::string& s2 : {std::string("1.0 - c * c"), std::string("1.0   -   c*c")}) {
            const std::string src = planted(s2, gap);
            const Measured m = measure(src, "", 2048);
            const LineCol want = find(src, "1.0 ", s2.find('-'));
            const LineCol got = where(m, m.report.ops.at(0));
            EXPECT_EQ(m.report.ops[0].op, Op::Sub);
            EXPECT_EQ(got.line, want.line) << s2 << gap;
            EXPECT_EQ(got.col, want.col) << s2 << gap;
        }
    }
}

// The samples approaching V = N at theta/1.5 to theta*1.5 radians, of 65536 for the planted
// material's inputs (about 430 each; every spelling of s2 has the same inputs, so the same points).
std::vector<AccuracySample> near_normal(double theta) {
    static const std::vector<AccuracySample> all = accuracy_samples(measure(planted(), "", 1).module, 65536);
    std::vector<AccuracySample> out;
    for (const auto& s : all)
        if (s.kind == SampleKind::VtoN && s.distance >= theta / 1.5 && s.distance <= theta * 1.5)
            out.push_back(s);
    EXPECT_GE(out.size(), 300u);
    return out;
}

// The max bits lost near normal incidence by the op `op` of s2's line (line 8) in the planted material.
double bits_near_normal(const std::string& s2, Op op, double theta) {
    const Measured m = measure(planted(s2), "", 1);
    const LocalErrorReport r = measure_local_error(m.module, near_normal(theta));
    for (const OpLocalError& e : r.ops)
        if (e.op == op && where(m, e).line == 8) return e.max_bits;
    ADD_FAILURE() << "no " << op_name(op) << " on line 8";
    return -1;
}

// docs/local_error.md's table (recorded as properties): 1 - c² loses 2 log2(1/θ) bits, so does
// (1 - c)(1 + c) (c = dot(N, V) is already rounded: 1 - c cancels that rounding as 1 - c*c does),
// and |N × V|² about half as many (cross's error grows as 1/θ, and nothing cancels after it).
TEST(LocalError, RewriteLosesFewerBits) {
    for (double theta : {1e-2, 1e-3, 1e-4}) {
        const double sub = bits_near_normal("1.0 - c * c", Op::Sub, theta);
        const double fac = bits_near_normal("(1.0 - c) * (1.0 + c)", Op::Sub, theta);
        const double sine = bits_near_normal("dot(cross(N, V), cross(N, V))", Op::Cross, theta);
        const std::string at = " at " + std::to_string(theta);
        RecordProperty("one_minus_c2" + at, std::to_string(sub));
        RecordProperty("factored" + at, std::to_string(fac));
        RecordProperty("cross" + at, std::to_string(sine));
        EXPECT_NEAR(sub, std::min(24.0, 2 * std::log2(1 / theta) + 0.5), 2.5) << at; // 1/θ²
        EXPECT_GE(fac, sub - 1) << at;
        EXPECT_LE(sine, sub - 6) << at;
        EXPECT_NEAR(sine, std::log2(1 / theta) - 0.5, 3) << at; // 1/θ
    }
}

TEST(LocalError, ExactOpsLoseNothing) {
    const Measured m = measure(R"(
material exact {
    param color kd = color(0.5);
    param int k = 3 in [0, 1000];
    color brdf(vec3 L, vec3 V, vec3 N) {
        return kd * 0.5 + color(float(k)) * 2.0;
    }
}
)");
    ASSERT_GE(m.report.ops.size(), 3u); // mul, convert, mul, add
    for (const OpLocalError& e : m.report.ops) {
        if (e.op == Op::Add) continue; // kd/2 + 2k: rounds
        EXPECT_EQ(e.max_bits, 0) << op_name(e.op);
        EXPECT_GT(e.count, 0);
    }
}

TEST(LocalError, InlinedStdlibOpsAreMarked) {
    const Measured m = measure(R"(
material mirror {
    param float n = 20.0 in [1, 1000];
    color brdf(vec3 L, vec3 V, vec3 N) {
        vec3 R = reflect_about(L, N);
        return color(pow(max(dot(R, V), 0.0), n));
    }
}
)");
    bool stdlib_dot = false, own_pow = false;
    for (const OpLocalError& e : m.report.ops) {
        const std::string file = m.comp->sources().file(e.loc.file).name;
        EXPECT_EQ(e.in_material_file, file == "test.lobe") << file;
        stdlib_dot |= e.op == Op::Dot && file == "stdlib/common.lobe";
        own_pow |= e.op == Op::Pow && file == "test.lobe";
    }
    EXPECT_TRUE(stdlib_dot);
    EXPECT_TRUE(own_pow);
}

TEST(LocalError, SurfaceFormInsideTheLightLoop) {
    const Measured m = measure(R"(
material lit {
    param color kd = color(0.7);
    color surface() {
        color c = color(0.0);
        for light in lights {
            float ndl = dot(N, light.L);
            float s = 1.0 - ndl * ndl;
            c += light.color * kd * s;
        }
        return c;
    }
}
)");
    const OpLocalError& top = m.report.ops.at(0);
    EXPECT_EQ(top.op, Op::Sub);
    EXPECT_GE(top.max_bits, 15);
    EXPECT_EQ(where(m, top).line, 8u);
}

TEST(LocalError, Deterministic) {
    const Measured a = measure(planted(), "", 1024), b = measure(planted(), "", 1024);
    ASSERT_EQ(a.report.ops.size(), b.report.ops.size());
    for (size_t k = 0; k < a.report.ops.size(); ++k) {
        EXPECT_EQ(a.report.ops[k].loc.begin, b.report.ops[k].loc.begin);
        EXPECT_EQ(a.report.ops[k].max_bits, b.report.ops[k].max_bits);
        EXPECT_EQ(a.report.ops[k].mean_bits, b.report.ops[k].mean_bits);
        EXPECT_EQ(a.report.ops[k].worst_sample, b.report.ops[k].worst_sample);
    }
    const Measured c = measure(planted(), "", 1024, 2); // another seed: other points, same verdict
    EXPECT_NE(a.report.samples[0].N[0], c.report.samples[0].N[0]);
    EXPECT_EQ(c.report.ops.at(0).op, Op::Sub);
}

TEST(LocalError, SamplesKeepTheRenderersPromisesAndReachTheHardCases) {
    const Measured m = measure(planted(), "", 1);
    const auto samples = accuracy_samples(m.module, 4096);
    EXPECT_EQ(samples.size(), 4096u);
    auto d = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    int exact_LN = 0, exact_VN = 0, exact_LV = 0, grazing = 0, lo = 0, hi = 0;
    for (const AccuracySample& s : samples) {
        EXPECT_GE(d(s.N, s.L), 0);
        EXPECT_GE(d(s.N, s.V), 0);
        for (int k = 0; k < 3; ++k) { // float values, as the renderer hands them over (volatile: see
            volatile float l = float(s.L[k]), v = float(s.V[k]), n = float(s.N[k]); // accuracy_sampling.cpp)
            EXPECT_EQ(s.L[k], double(l));
            EXPECT_EQ(s.V[k], double(v));
            EXPECT_EQ(s.N[k], double(n));
        }
        auto same = [](const double* a, const double* b) {
            return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
        };
        exact_LN += same(s.L, s.N);
        exact_VN += same(s.V, s.N);
        exact_LV += same(s.L, s.V);
        grazing += d(s.N, s.L) < 1e-7;
        const double mv = s.inputs.params.at(1).v[0];
        EXPECT_GE(mv, 0.01f);
        EXPECT_LE(mv, 1.0);
        lo += mv == 0.01f;
        hi += mv == 1.0;
        EXPECT_EQ(s.inputs.args.size(), 3u); // brdf(L, V, N)
    }
    EXPECT_GT(exact_LN, 20);
    EXPECT_GT(exact_VN, 20);
    EXPECT_GT(exact_LV, 20);
    EXPECT_GT(grazing, 20);
    EXPECT_GT(lo, 100);
    EXPECT_GT(hi, 100);
}

} // namespace
} // namespace lobe
