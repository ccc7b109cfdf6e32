// One-line readings: numeric sweeps (power-law fits) and categorical comparisons.
#include "runtime/tradeoff/reading.h"
#include "sweep_table.h"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

namespace lobe::tradeoff {
namespace {

using namespace test;

TEST(Reading, NumericExactPowerLaw) {
    std::vector<double> n = {4, 8, 16, 32, 64}, time, err;
    for (double v : n) {
        err.push_back(0.3 * std::pow(v, -0.5));
        time.push_back(2 * v);
    }
    // Halving the error takes 4x the samples, and time is linear in N: 4x the time.
    EXPECT_EQ(
        numeric_reading("env_samples", n, time, err),
        "env_samples: error ∝ N^-0.50 (r² 1.00), time ∝ N^1.00 (r² 1.00); 4× time per halving of error");
}

TEST(Reading, NumericSkipsTheReferenceError) {
    std::vector<double> n = {1, 2, 4, 256}, time = {1, 2, 4, 256}, err = {1, 0.5, 0.25, 0};
    EXPECT_EQ(numeric_reading("spp", n, time, err),
              "spp: error ∝ N^-1.00 (r² 1.00), time ∝ N^1.00 (r² 1.00); 2× time per halving of error");
}

TEST(Reading, NumericErrorNotFalling) {
    EXPECT_EQ(numeric_reading("tessellation", {1, 2, 4}, {1, 2, 4}, {0.1, 0.1, 0.1}),
              "tessellation: error ∝ N^0.00 (r² 1.00), time ∝ N^1.00 (r² 1.00); error does not fall with N "
              "(another knob limits it)");
    // a slope of almost zero is no halving either (2^(1/0.003) would be an absurd ratio)
    EXPECT_NE(numeric_reading("spp", {1, 4, 16}, {1, 4, 16}, {0.1, 0.0996, 0.0992}).find("does not fall"),
              std::string::npos);
    EXPECT_EQ(numeric_reading("spp", {1}, {1}, {0.1}),
              "spp: error: too few points to fit, time: too few points to fit");
}

TEST(Reading, Categorical) {
    std::vector<Option> o = {{"exact", 100, 0.01}, {"fast", 77, 0.021}, {"double", 290, 0, true}};
    EXPECT_EQ(
        categorical_reading("math", o),
        "math: fast is 1.3× faster than exact at 2.1× its error; double is 2.9× slower than exact, error 0 "
        "(reference)");
    // Against a zero-error baseline the errors print as numbers.
    EXPECT_EQ(
        categorical_reading("math", o, 2),
        "math: exact is 2.9× faster than double, error 0.01; fast is 3.8× faster than double, error 0.021");
    EXPECT_EQ(categorical_reading("shading", {{"pixel", 50, 0.1}, {"vertex", 50, 0.1}}),
              "shading: vertex is as fast as pixel at the same error");
    EXPECT_EQ(categorical_reading("shading", {{"pixel", 50, 0.1}}), "shading: only pixel was run");
    EXPECT_THROW(categorical_reading("shading", o, 3), std::invalid_argument);
}

TEST(Reading, FromTableSeries) {
    Table t = sweep_table();
    std::vector<Series> s = sweep_series();
    // spp 1, 4, 16 at 10, 40, 160 ms and 0.08, 0.04, 0.02: error ∝ N^-0.5, time ∝ N.
    EXPECT_EQ(knob_reading(t, s[0]),
              "spp: error ∝ N^-0.50 (r² 1.00), time ∝ N^1.00 (r² 1.00); 4× time per halving of error");
    EXPECT_EQ(knob_reading(t, s[1]),
              "math: fast is 1.3× faster than exact at 1.5× its error; double is 3× slower than exact at the "
              "same error");
    EXPECT_THROW(knob_reading(t, {"spp", {99}}), std::invalid_argument);
    // a series whose name says more than the knob reads the knob it names
    Series named{"spp (math=exact)", s[0].rows, "spp"};
    EXPECT_EQ(knob_reading(t, named),
              "spp (math=exact): error ∝ N^-0.50 (r² 1.00), time ∝ N^1.00 (r² 1.00); 4× "
              "time per halving of error");
}

} // namespace
} // namespace lobe::tradeoff
