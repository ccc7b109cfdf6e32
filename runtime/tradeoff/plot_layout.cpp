#include "runtime/tradeoff/plot_layout.h"

#include "runtime/tradeoff/pareto.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace lobe::tradeoff {

namespace {

// Margins: tick labels and the axis titles left and below, the legend to the right.
constexpr double margin_left = 72, margin_right = 170, margin_top = 40, margin_bottom = 56;
constexpr double inset = 0.03; // points on a decade line stay off the frame

// Tableau 10 (Tableau Software, 2016).
constexpr std::array<std::array<int, 3>, 10> tableau10 = {{{31, 119, 180},
                                                           {255, 127, 14},
                                                           {44, 160, 44},
                                                           {214, 39, 40},
                                                           {148, 103, 189},
                                                           {140, 86, 75},
                                                           {227, 119, 194},
                                                           {127, 127, 127},
                                                           {188, 189, 34},
                                                           {23, 190, 207}}};

} // namespace

bool PlotLayout::plottable(const Row& r) {
    return r.time_ms > 0 && std::isfinite(r.time_ms) && r.rmse >= 0 && std::isfinite(r.rmse);
}

double PlotLayout::px(double time_ms) const {
    double f = (std::log10(time_ms) - x_lo) / double(x_hi - x_lo);
    return left + (right - left) * (inset + (1 - 2 * inset) * f);
}

double PlotLayout::py(double error) const {
    double f = (std::log10(error > 0 ? error : error_floor) - y_lo) / double(y_hi - y_lo);
    return bottom - (bottom - top) * (inset + (1 - 2 * inset) * f);
}

std::string PlotLayout::y_label(int e) const {
    return zero_floor && e == y_lo ? "0" : decade_label(e);
}

PlotLayout plot_layout(const Table& table, const std::vector<Series>& series, const PlotOptions& options) {
    PlotLayout l;
    l.width = options.width;
    l.height = options.height;
    l.left = margin_left;
    l.right = std::max(l.left + 10, double(options.width) - margin_right);
    l.top = margin_top;
    l.bottom = std::max(l.top + 10, double(options.height) - margin_bottom);
    double tmin = std::numeric_limits<double>::infinity(), tmax = 0, emin = tmin, emax = 0;
    bool zero = false, any = false;
    for (const Row& r : table.rows) {
        if (!PlotLayout::plottable(r)) continue;
        any = true;
        tmin = std::min(tmin, r.time_ms);
        tmax = std::max(tmax, r.time_ms);
        if (r.rmse > 0) {
            emin = std::min(emin, r.rmse);
            emax = std::max(emax, r.rmse);
        } else
            zero = true;
    }
    if (any) {
        l.x_lo = int(std::floor(std::log10(tmin)));
        l.x_hi = std::max(l.x_lo + 1, int(std::ceil(std::log10(tmax))));
    }
    if (emax > 0) {
        l.y_lo = int(std::floor(std::log10(emin))) - (zero ? 1 : 0);
        l.y_hi = std::max(l.y_lo + 1, int(std::ceil(std::log10(emax))));
    } else {
        l.y_lo = -3;
        l.y_hi = 0;
    }
    l.error_floor = std::pow(10.0, l.y_lo);
    l.zero_floor = zero;
    for (size_t i = 0; i <= series.size(); ++i)
        l.legend_rows.push_back({l.right + 18, l.top + 12 + 20 * double(i)});
    return l;
}

std::array<double, 3> series_colour(size_t i) {
    const auto& c = tableau10[i % tableau10.size()];
    return {c[0] / 255.0, c[1] / 255.0, c[2] / 255.0};
}

std::string series_colour_hex(size_t i) {
    const auto& c = tableau10[i % tableau10.size()];
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
    return buf;
}

std::vector<PlotPoint> series_path(const Table& table, const Series& s, const PlotLayout& layout) {
    std::vector<PlotPoint> path;
    for (size_t i : s.rows)
        if (i < table.rows.size() && PlotLayout::plottable(table.rows[i]))
            path.push_back(layout.at(table.rows[i]));
    return path;
}

std::vector<PlotPoint> front_path(const Table& table, const PlotLayout& layout) {
    std::vector<Cost> costs;
    std::vector<bool> on;
    for (const Row& r : table.rows) {
        costs.push_back({r.time_ms, r.rmse});
        on.push_back(r.on_front && PlotLayout::plottable(r));
    }
    std::vector<PlotPoint> path;
    for (size_t i : front_order(costs, on)) {
        PlotPoint p = layout.at(table.rows[i]);
        if (!path.empty()) path.push_back({p.x, path.back().y});
        path.push_back(p);
    }
    return path;
}

std::string decade_label(int e) {
    if (e >= 0 && e <= 4) return std::to_string(int(std::lround(std::pow(10.0, e))));
    if (e < 0 && e >= -3) return "0." + std::string(size_t(-e - 1), '0') + "1";
    char buf[16];
    std::snprintf(buf, sizeof buf, "1e%+03d", e);
    return buf;
}

} // namespace lobe::tradeoff
