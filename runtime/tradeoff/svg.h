// The sweep's plot as SVG: RMSE against time, log-log (geometry in plot_layout.h).
#pragma once

#include "runtime/tradeoff/plot_layout.h"
#include "runtime/tradeoff/report.h"

#include <string>
#include <vector>

namespace lobe::tradeoff {

// A standalone SVG 1.1 document: decade grid with labels (minor ticks at 2..9), axis titles "time (ms)" and
// "RMSE", one polyline with circle markers per series (each marker's <title> is the row's config), the
// Pareto front (rows with on_front) as a dashed step line, a legend. Rows with rmse 0 sit on the bottom edge
// with an open marker (see PlotLayout). Text is XML-escaped.
std::string write_svg(const Table& table, const std::vector<Series>& series, const PlotOptions& options = {});

} // namespace lobe::tradeoff
