// The fast policy's elementary functions keep their documented error bounds (lang/ir/fast_math.h):
// at least 10^7 inputs per function over its range, the error measured in float ulps of the
// double-precision C library result. And the scalar call (the folder's) equals the batch call (the
// interpreter's) on every input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "lang/ir/fast_math.h"

namespace lobe {
namespace {

using sem::LibFn;

double exact(LibFn f, double a, double b) {
    switch (f) {
    case LibFn::Exp: return std::exp(a);
    case LibFn::Exp2: return std::exp2(a);
    case LibFn::Log: return std::log(a);
    case LibFn::Log2: return std::log2(a);
    case LibFn::Sin: return std::sin(a);
    case LibFn::Cos: return std::cos(a);
    case LibFn::Tan: return std::tan(a);
    case LibFn::Asin: return std::asin(a);
    case LibFn::Acos: return std::acos(a);
    case LibFn::Atan: return std::atan(a);
    case LibFn::Atan2: return std::atan2(a, b);
    case LibFn::Pow: return std::pow(a, b);
    }
    return 0;
}

// The size of one float ulp at the magnitude of x (x a normal float value).
double ulp_at(double x) {
    float f = static_cast<float>(std::fabs(x));
    return static_cast<double>(std::nextafter(f, std::numeric_limits<float>::infinity()) - f);
}

struct Range {
    LibFn f;
    const char* name;
    float lo, hi;           // first argument
    float lo2 = 0, hi2 = 0; // second argument (atan2, pow)
    bool log_scale = false; // sample the first argument log-uniformly (positive ranges)
};

double max_ulp_error(sem::FastIsa isa, const Range& r, int count, uint32_t seed, int* checked) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(r.lo, r.hi), u2(r.lo2, r.hi2);
    std::uniform_real_distribution<double> ul(std::log(double(r.lo)), std::log(double(r.hi)));
    constexpr int kBatch = 4096;
    std::vector<float> a(kBatch), b(kBatch), o(kBatch);
    double worst = 0;
    for (int done = 0; done < count; done += kBatch) {
        for (int i = 0; i < kBatch; ++i) {
            a[i] = r.log_scale ? static_cast<float>(std::exp(ul(rng))) : u(rng);
            b[i] = u2(rng);
        }
        sem::fast_call_n_on(isa, r.f, a.data(), b.data(), o.data(), kBatch);
        for (int i = 0; i < kBatch; ++i) {
            const double want = exact(r.f, a[i], b[i]);
            // the bound is stated for results in the normal float range
            if (!std::isfinite(want) || std::fabs(want) < std::numeric_limits<float>::min() ||
                std::fabs(want) > std::numeric_limits<float>::max())
                continue;
            worst = std::max(worst, std::fabs(double(o[i]) - want) / ulp_at(want));
            ++*checked;
        }
    }
    return worst;
}

const Range kRanges[] = {
    {LibFn::Exp, "exp", -87.0f, 88.0f},
    {LibFn::Exp2, "exp2", -125.0f, 127.0f},
    {LibFn::Log, "log", 1.2e-38f, 3.0e38f, 0, 0, true},
    {LibFn::Log2, "log2", 1.2e-38f, 3.0e38f, 0, 0, true},
    {LibFn::Sin, "sin", -1000.0f, 1000.0f},
    {LibFn::Cos, "cos", -1000.0f, 1000.0f},
    {LibFn::Tan, "tan", -1000.0f, 1000.0f},
    {LibFn::Asin, "asin", -1.0f, 1.0f},
    {LibFn::Acos, "acos", -1.0f, 1.0f},
    {LibFn::Atan, "atan", -1.0e4f, 1.0e4f},
    {LibFn::Atan2, "atan2", -10.0f, 10.0f, -10.0f, 10.0f},
    {LibFn::Pow, "pow", 1e-3f, 100.0f, -15.0f, 15.0f, true},
};

// Both widths (AVX2 where this CPU has it): the process uses one of them (fast_math_isa()).
TEST(FastMath, EveryFunctionKeepsItsUlpBound) {
    for (sem::FastIsa isa : {sem::FastIsa::Sse2, sem::FastIsa::Avx2}) {
        if (!sem::fast_isa_available(isa)) continue;
        const std::string isa_name = isa == sem::FastIsa::Sse2 ? "sse2" : "avx2";
        for (const Range& r : kRanges) {
            int checked = 0;
            const double worst =
                max_ulp_error(isa, r, 10'000'000, 1234 + static_cast<uint32_t>(r.f), &checked);
            EXPECT_GE(checked, 9'000'000) << r.name;
            EXPECT_LE(worst, sem::fast_ulp_bound(r.f))
                << isa_name << " " << r.name << ": " << worst << " ulp";
            RecordProperty(isa_name + "_" + r.name, std::to_string(worst));
        }
    }
}

TEST(FastMath, IsAnApproximationNotTheCLibrary) {
    // Some input where SLEEF's u35 function and glibc's differ: the fast policy is really another arithmetic.
    int differ = 0;
    for (float x = 0.001f; x < 50.0f; x += 0.0137f)
        differ += sem::fast_call(LibFn::Log2, x, 0) != std::log2(x);
    EXPECT_GT(differ, 0);
}

TEST(FastMath, ScalarCallEqualsBatchCall) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-30.0f, 30.0f);
    std::vector<float> a(1003), b(1003), o(1003); // not a multiple of 4: the tail path too
    for (const Range& r : kRanges) {
        for (size_t i = 0; i < a.size(); ++i) a[i] = u(rng), b[i] = u(rng);
        sem::fast_call_n(r.f, a.data(), b.data(), o.data(), static_cast<int>(a.size()));
        for (size_t i = 0; i < a.size(); ++i) {
            const float s = sem::fast_call(r.f, a[i], b[i]);
            ASSERT_EQ(std::memcmp(&s, &o[i], sizeof s), 0) << r.name << "(" << a[i] << ", " << b[i] << ")";
        }
    }
}

// SLEEF's sin, cos and tan choose their argument reduction per vector: one lane beyond the fast range
// (or inf, NaN) used to move its neighbours to the other path, a last-bit difference (found by difftest,
// tests/difftest/regressions/fast_*_depends_on_other_lanes.lobe). A lane's value is its own, in both widths.
TEST(FastMath, ALaneDoesNotDependOnItsNeighbours) {
    const float far[] = {1e5f,
                         1e30f,
                         125.0f,
                         62.5f,
                         std::numeric_limits<float>::infinity(),
                         std::numeric_limits<float>::quiet_NaN()};
    for (sem::FastIsa isa : {sem::FastIsa::Sse2, sem::FastIsa::Avx2}) {
        if (!sem::fast_isa_available(isa)) continue;
        for (LibFn f : {LibFn::Sin, LibFn::Cos, LibFn::Tan})
            for (float other : far)
                for (float x = -3.0f; x < 3.0f; x += 0.0173f) {
                    float a[8] = {x, other, x, other, x, x, x, other}, alone[8] = {x}, o[8], p[8];
                    sem::fast_call_n_on(isa, f, a, nullptr, o, 8);
                    sem::fast_call_n_on(isa, f, alone, nullptr, p, 8);
                    ASSERT_EQ(std::memcmp(&o[0], &p[0], sizeof(float)), 0)
                        << "fn " << int(f) << "(" << x << ") beside " << other;
                }
    }
}

} // namespace
} // namespace lobe
