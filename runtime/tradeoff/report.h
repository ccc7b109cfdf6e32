// The table of a quality sweep and its text writers (CSV, GitHub markdown).
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace lobe::tradeoff {

// The knobs, in column order. A row's knob map may name only these.
inline constexpr std::array<std::string_view, 6> knob_names = {"env_samples", "env_scheme",   "spp",
                                                               "shading",     "tessellation", "math"};

struct Row {
    std::string config;                       // the configuration's name, e.g. "spp=4"
    std::map<std::string, std::string> knobs; // knob -> value as given on the command line; a missing knob
                                              // prints as an empty cell
    double time_ms = 0;
    double rmse = 0, max_abs = 0, psnr = 0, ssim = 0; // see metrics.h
    bool is_reference = false;                        // the configuration the errors are measured against
    bool on_front = false;                            // see mark_front
};

struct Table {
    std::vector<Row> rows;
};

// A group of rows drawn as one line in the plots (typically the rows sweeping one knob, in sweep order)
// and read as one sentence by knob_reading (reading.h).
struct Series {
    std::string name; // the legend's text; knob_reading takes it as the knob's name unless `knob` is set
    std::vector<size_t> rows;
    std::string knob =
        {}; // the knob the series varies, when the name says more ("env_samples (env_scheme=random)")
};

// Sets on_front from pareto_front over (time_ms, rmse) (pareto.h: duplicates are all on or all off). The
// reference rows take no part (their error 0 is by construction) and are left off the front.
void mark_front(Table& table);

// %.6g, except +inf -> "inf", -inf -> "-inf", NaN -> "nan" (the spellings CSV readers such as pandas and
// numpy parse).
std::string format_number(double v);

// Header `config,env_samples,env_scheme,spp,shading,tessellation,math,time_ms,rmse,max_abs,psnr,ssim`, then
// one line per row; lines end in "\n". Fields holding a comma, a double quote, CR or LF are quoted
// (RFC 4180: inside quotes, a quote is doubled). Throws std::invalid_argument for a knob not in knob_names.
std::string write_csv(const Table& table);

// A GitHub markdown table: front (✓ for rows on the front), config (" (reference)" appended for the
// reference), the knobs, time_ms, rmse, max_abs, psnr, ssim; '|' in a cell is escaped. Then, when
// `readings` is not empty, a blank line and one "- " bullet per reading (see reading.h).
std::string write_markdown(const Table& table, const std::vector<std::string>& readings = {});

} // namespace lobe::tradeoff
