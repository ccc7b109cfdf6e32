// The chart drawing behind plot_api.h, as a table of functions that throw nothing (each returns
// false with the message), so that it can live in a run-time module: the lobe executable loads cairo
// only when it draws a plot (docs/architecture.md, "Run-time modules").
//
// Two definitions of plot_backend(): lobe_plot_cairo calls cairo directly (the tests, and the module
// itself); lobe_plot_dl loads liblobe_plot.so on first use (the executable).
#pragma once
#include <string>

#include "runtime/plot/chart.h"

namespace lobe::plot {

struct PlotBackend {
    static constexpr int kAbi = 1; // bump when the table or a type it passes changes
    int abi = kAbi;
    int size = sizeof(PlotBackend);
    // the whole file's bytes (SVG text or PNG) in `out`
    bool (*render)(const Chart& chart, ChartFormat format, std::string& out, std::string& error);
};

// The table; lobe_plot_dl's loads the module the first time and throws std::runtime_error naming the
// module when it cannot be loaded.
const PlotBackend& plot_backend();

// lobe_plot_dl: throws what plot_backend() would for a missing module file (a stat, nothing loaded),
// so that a command refuses before its work. lobe_plot_cairo: nothing to check.
void check_plot_backend();

} // namespace lobe::plot
