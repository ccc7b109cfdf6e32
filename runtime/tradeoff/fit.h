// Least-squares power laws: y = exp(intercept) * n^slope, fitted as a line through (ln n, ln y).
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

namespace lobe::tradeoff {

struct PowerFit {
    double slope = std::numeric_limits<double>::quiet_NaN();     // the exponent (convergence rate for errors)
    double intercept = std::numeric_limits<double>::quiet_NaN(); // ln y at n = 1 (natural log)
    double r2 = std::numeric_limits<double>::quiet_NaN();        // coefficient of determination in log space
    size_t points = 0;                                           // pairs used
    bool ok() const { return points >= 2 && slope == slope; }
};

// Ordinary least squares of ln y on ln n. Pairs where n or y is zero, negative or not finite are skipped
// (the reference's error 0, a failed run). With fewer than two usable pairs, or all usable n equal, the
// fit is not ok() (NaN fields). r2 = 1 - SS_res / SS_tot; when every ln y is equal SS_tot is 0 and r2 is
// 1 (the line fits exactly). Throws std::invalid_argument when the sizes differ.
PowerFit fit_power_law(const std::vector<double>& n, const std::vector<double>& y);

} // namespace lobe::tradeoff
