// A small sweep for the report and plot tests: a reference, a spp sweep, a math sweep.
#pragma once

#include "runtime/tradeoff/report.h"

#include <cmath>
#include <limits>

namespace lobe::tradeoff::test {

inline Table sweep_table() {
    Table t;
    auto row = [&](std::string config, std::map<std::string, std::string> knobs, double time, double rmse,
                   bool ref = false) {
        Row r;
        r.config = std::move(config);
        r.knobs = std::move(knobs);
        r.time_ms = time;
        r.rmse = rmse;
        r.max_abs = rmse * 4;
        r.psnr = rmse > 0 ? -20 * std::log10(rmse) : std::numeric_limits<double>::infinity();
        r.ssim = 1 - rmse;
        r.is_reference = ref;
        t.rows.push_back(r);
    };
    row("reference", {{"spp", "64"}, {"math", "double"}}, 900, 0, true); // 0
    row("spp=1", {{"spp", "1"}, {"math", "exact"}}, 10, 0.08);           // 1
    row("spp=4", {{"spp", "4"}, {"math", "exact"}}, 40, 0.04);           // 2
    row("spp=16", {{"spp", "16"}, {"math", "exact"}}, 160, 0.02);        // 3
    row("math=fast", {{"spp", "4"}, {"math", "fast"}}, 30, 0.06);        // 4
    row("math=double", {{"spp", "4"}, {"math", "double"}}, 120, 0.04);   // 5
    return t;
}

inline std::vector<Series> sweep_series() {
    return {{"spp", {1, 2, 3}}, {"math", {2, 4, 5}}};
}

} // namespace lobe::tradeoff::test
