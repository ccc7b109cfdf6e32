// One-line readings of a sweep for the markdown report: how error and time scale with a numeric knob,
// or how each value of a categorical knob compares with a baseline.
#pragma once

#include "runtime/tradeoff/report.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace lobe::tradeoff {

// Fits error and time as powers of n (fit.h; zero errors, such as the reference's, are skipped) and reads
// e.g. "env_samples: error ∝ N^-0.51 (r² 0.99), time ∝ N^0.98 (r² 1.00); 3.8× time per halving of error".
// Time per halving: error ∝ N^a and time ∝ N^b give 2^(-b/a) when a < 0; for a >= 0 the reading says the
// error does not fall with N. Exponents print with two decimals, ratios with two significant digits.
std::string numeric_reading(std::string_view knob, const std::vector<double>& n,
                            const std::vector<double>& time_ms, const std::vector<double>& error);

struct Option {
    std::string value; // the knob's value, e.g. "fast"
    double time_ms = 0;
    double error = 0;
    bool is_reference = false;
};

// Compares every option with options[baseline], e.g. "math: fast is 1.3× faster than exact at 2.1× its
// error; double is 2.9× slower than exact, error 0 (reference)". An option with error 0 reads "error 0"; when
// the baseline's error is 0 the others' errors print as numbers instead of ratios.
// Throws std::invalid_argument when baseline is out of range.
std::string categorical_reading(std::string_view knob, const std::vector<Option>& options,
                                size_t baseline = 0);

// The reading of one series of a table (report.h), its name taken as the knob: numeric_reading over the
// rows' time_ms and rmse when every row's value of that knob is a positive number, else categorical_reading
// with the series' first row as the baseline. Throws std::invalid_argument for a row index out of range.
std::string knob_reading(const Table& table, const Series& series);

} // namespace lobe::tradeoff
