// Power-law fits on exact power laws.
#include "runtime/tradeoff/fit.h"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

namespace lobe::tradeoff {
namespace {

TEST(Fit, ExactPowerLaw) {
    std::vector<double> n = {1, 2, 4, 8, 16, 32, 64}, err, time;
    for (double v : n) {
        err.push_back(0.8 * std::pow(v, -0.5));
        time.push_back(3.0 * std::pow(v, 1.0));
    }
    PowerFit e = fit_power_law(n, err), t = fit_power_law(n, time);
    ASSERT_TRUE(e.ok());
    EXPECT_NEAR(e.slope, -0.5, 1e-12);
    EXPECT_NEAR(e.intercept, std::log(0.8), 1e-12);
    EXPECT_NEAR(e.r2, 1.0, 1e-12);
    EXPECT_EQ(e.points, 7u);
    EXPECT_NEAR(t.slope, 1.0, 1e-12);
    EXPECT_NEAR(t.intercept, std::log(3.0), 1e-12);
}

TEST(Fit, NonDyadicSamples) {
    std::vector<double> n = {3, 7, 50, 1000}, y;
    for (double v : n) y.push_back(2.5 * std::pow(v, -1.7));
    PowerFit f = fit_power_law(n, y);
    EXPECT_NEAR(f.slope, -1.7, 1e-12);
    EXPECT_NEAR(std::exp(f.intercept), 2.5, 1e-11);
}

TEST(Fit, SkipsZeroAndNonFinite) {
    std::vector<double> n = {1, 2, 4, 8, 16, 0, -4, 32}, y;
    for (double v : n) y.push_back(v > 0 ? std::pow(v, -1.0) : 1.0);
    y[2] = 0;        // the reference's error
    y[3] = NAN;      // a failed run
    y[4] = INFINITY; // likewise
    PowerFit f = fit_power_law(n, y);
    EXPECT_EQ(f.points, 3u); // n = 1, 2, 32
    EXPECT_NEAR(f.slope, -1.0, 1e-12);
    EXPECT_NEAR(f.r2, 1.0, 1e-12);
}

TEST(Fit, R2BelowOneForScatter) {
    // ln y = 0, 1, 0, 1 against ln n = 0, 1, 2, 3: slope 0.2, r2 = 0.2.
    std::vector<double> n = {1, std::exp(1.0), std::exp(2.0), std::exp(3.0)};
    std::vector<double> y = {1, std::exp(1.0), 1, std::exp(1.0)};
    PowerFit f = fit_power_law(n, y);
    EXPECT_NEAR(f.slope, 0.2, 1e-12);
    EXPECT_NEAR(f.intercept, 0.2, 1e-12);
    EXPECT_NEAR(f.r2, 0.2, 1e-12);
}

TEST(Fit, ConstantIsSlopeZeroR2One) {
    PowerFit f = fit_power_law({1, 10, 100}, {5, 5, 5});
    EXPECT_NEAR(f.slope, 0, 1e-15);
    EXPECT_EQ(f.r2, 1.0);
}

TEST(Fit, TooFewPoints) {
    EXPECT_FALSE(fit_power_law({}, {}).ok());
    EXPECT_FALSE(fit_power_law({4}, {1}).ok());
    EXPECT_FALSE(fit_power_law({4, 4, 4}, {1, 2, 3}).ok()); // all n equal
    EXPECT_FALSE(fit_power_law({1, 2}, {0, 1}).ok());       // one usable pair
    EXPECT_TRUE(std::isnan(fit_power_law({4}, {1}).slope));
    EXPECT_THROW(fit_power_law({1, 2}, {1}), std::invalid_argument);
}

} // namespace
} // namespace lobe::tradeoff
