// The geometry shared by the SVG and the PNG plot of a sweep: RMSE against time, both log10, decade ticks.
#pragma once

#include "runtime/tradeoff/report.h"

#include <array>
#include <string>
#include <vector>

namespace lobe::tradeoff {

struct PlotOptions {
    int width = 820, height = 520; // pixels, legend included
    std::string title;             // drawn above the plot when not empty
    std::string font;              // PNG labels: a TrueType file; empty: the first of a few Debian fonts
                                   // found (DejaVu, Liberation, FreeFont); "none": no text
};

struct PlotPoint {
    double x = 0, y = 0; // pixels, y down
};

// Axes span whole decades: [10^x_lo, 10^x_hi] ms and [10^y_lo, 10^y_hi] RMSE, from the plottable rows
// (time > 0, rmse >= 0, both finite; others are not drawn). Rows with rmse 0 (the reference) cannot sit on a
// log axis: they are drawn on the bottom edge, at error_floor = 10^y_lo, one decade below the smallest
// non-zero error, with an open marker; that decade holds nothing else, and its tick is labelled "0"
// (zero_floor). Without any non-zero error the error axis is [1e-3, 1].
struct PlotLayout {
    int width = 0, height = 0;
    double left = 0, right = 0, top = 0, bottom = 0; // the plot area, pixels
    int x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
    double error_floor = 1;
    bool zero_floor = false;            // some plotted row has rmse 0
    std::vector<PlotPoint> legend_rows; // where legend entry i (series..., then the front) is drawn

    static bool plottable(const Row& r);
    double px(double time_ms) const;
    double py(double error) const; // error <= 0 -> error_floor
    PlotPoint at(const Row& r) const { return {px(r.time_ms), py(r.rmse)}; }
    std::string y_label(int exponent) const; // decade_label, or "0" for the floor when zero_floor
};

PlotLayout plot_layout(const Table& table, const std::vector<Series>& series, const PlotOptions& options);

// Colour of series i (sRGB in [0, 1]): the Tableau 10 palette, repeating.
std::array<double, 3> series_colour(size_t i);
// The same as "#rrggbb".
std::string series_colour_hex(size_t i);

// The polyline of a series: its plottable rows in the series' order.
std::vector<PlotPoint> series_path(const Table& table, const Series& s, const PlotLayout& layout);

// The Pareto front (rows with on_front, see mark_front) as a step line: in time order, each step goes right
// at the previous error and then down to the next one, i.e. the best error reachable within a time budget.
std::vector<PlotPoint> front_path(const Table& table, const PlotLayout& layout);

// A decade tick's label: 0.001 ... 10000 written out, else 1e-5, 1e+06.
std::string decade_label(int exponent);

} // namespace lobe::tradeoff
