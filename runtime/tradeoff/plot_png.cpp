#include "runtime/tradeoff/plot_png.h"

#include "runtime/tradeoff/canvas.h"

#include "runtime/image/text.h"

#include <cmath>
#include <system_error>

namespace lobe::tradeoff {

namespace {

const Colour white = {1, 1, 1}, ink = {0.2, 0.2, 0.2}, major = {0.8, 0.8, 0.8}, minor = {0.93, 0.93, 0.93};

std::string find_font(const std::string& wanted) {
    if (wanted == "none") return "";
    if (!wanted.empty()) return wanted;
    for (const char* f : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                          "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
                          "/usr/share/fonts/truetype/liberation2/LiberationSans-Regular.ttf",
                          "/usr/share/fonts/truetype/freefont/FreeSans.ttf"}) {
        std::error_code ec;
        if (std::filesystem::is_regular_file(f, ec)) return f;
    }
    return "";
}

struct Label {
    double x, y;
    std::string text;
    TextAlign align;
    int size;
};

void draw_grid(Canvas& c, const PlotLayout& l, std::vector<Label>& labels) {
    using AX = TextAlign;
    for (int e = l.x_lo; e <= l.x_hi; ++e) {
        for (int m = 2; m <= 9 && e < l.x_hi; ++m) {
            double x = l.px(m * std::pow(10.0, e));
            c.line(x, l.top, x, l.bottom, 1, minor);
        }
        double x = l.px(std::pow(10.0, e));
        c.line(x, l.top, x, l.bottom, 1, major);
        c.line(x, l.bottom, x, l.bottom + 5, 1, ink);
        labels.push_back({x, l.bottom + 19, decade_label(e), AX::Center, 12});
    }
    for (int e = l.y_lo; e <= l.y_hi; ++e) {
        for (int m = 2; m <= 9 && e < l.y_hi && !(l.zero_floor && e == l.y_lo); ++m) {
            double y = l.py(m * std::pow(10.0, e));
            c.line(l.left, y, l.right, y, 1, minor);
        }
        double y = l.py(std::pow(10.0, e));
        c.line(l.left, y, l.right, y, 1, major);
        c.line(l.left - 5, y, l.left, y, 1, ink);
        labels.push_back({l.left - 8, y + 4, l.y_label(e), AX::Right, 12});
    }
    for (auto [x0, y0, x1, y1] : {std::array{l.left, l.top, l.right, l.top},
                                  {l.right, l.top, l.right, l.bottom},
                                  {l.right, l.bottom, l.left, l.bottom},
                                  {l.left, l.bottom, l.left, l.top}})
        c.line(x0, y0, x1, y1, 1, ink);
    labels.push_back({(l.left + l.right) / 2, l.bottom + 42, "time (ms)", AX::Center, 12});
    labels.push_back({l.left, l.top - 8, "RMSE", AX::Right, 12});
}

void polyline(Canvas& c, const std::vector<PlotPoint>& p, double thickness, Colour col, bool dashed) {
    for (size_t i = 1; i < p.size(); ++i) {
        if (dashed)
            c.dashed_line(p[i - 1].x, p[i - 1].y, p[i].x, p[i].y, thickness, 6, 4, col);
        else
            c.line(p[i - 1].x, p[i - 1].y, p[i].x, p[i].y, thickness, col);
    }
}

bool draw_labels(Canvas& c, const std::vector<Label>& labels, const std::string& font) {
    if (font.empty() || labels.empty()) return false;
    std::vector<TextLabel> text;
    for (const Label& t : labels)
        text.push_back({int(std::lround(t.x)), int(std::lround(t.y)), t.text, t.align, t.size});
    const float colour[3] = {float(ink[0]), float(ink[1]), float(ink[2])};
    return draw_text(c.width(), c.height(), c.srgb().data(), text, font, colour);
}

} // namespace

PlotImage render_plot(const Table& table, const std::vector<Series>& series, const PlotOptions& options) {
    using AX = TextAlign;
    PlotLayout l = plot_layout(table, series, options);
    Canvas c(l.width, l.height, white);
    std::vector<Label> labels;
    if (!options.title.empty()) labels.push_back({l.left, 24, options.title, AX::Left, 15});
    draw_grid(c, l, labels);
    polyline(c, front_path(table, l), 1.5, {0.13, 0.13, 0.13}, true);
    for (size_t k = 0; k < series.size(); ++k) {
        Colour col = series_colour(k);
        polyline(c, series_path(table, series[k], l), 1.5, col, false);
        for (size_t i : series[k].rows) {
            if (i >= table.rows.size() || !PlotLayout::plottable(table.rows[i])) continue;
            PlotPoint p = l.at(table.rows[i]);
            if (table.rows[i].rmse > 0)
                c.disc(p.x, p.y, 4.5, col);
            else {
                c.disc(p.x, p.y, 4.5, white);
                c.ring(p.x, p.y, 4, 1.5, col);
            }
        }
    }
    for (size_t k = 0; k <= series.size(); ++k) {
        PlotPoint p = l.legend_rows[k];
        if (k < series.size()) {
            c.line(p.x, p.y, p.x + 24, p.y, 1.5, series_colour(k));
            c.disc(p.x + 12, p.y, 4.5, series_colour(k));
            labels.push_back({p.x + 32, p.y + 4, series[k].name, AX::Left, 12});
        } else {
            c.dashed_line(p.x, p.y, p.x + 24, p.y, 1.5, 6, 4, {0.13, 0.13, 0.13});
            labels.push_back({p.x + 32, p.y + 4, "Pareto front", AX::Left, 12});
        }
    }
    bool drawn = draw_labels(c, labels, find_font(options.font));
    return {c.to_image(), drawn};
}

bool write_plot_png(const Table& table, const std::vector<Series>& series, const std::filesystem::path& path,
                    const PlotOptions& options) {
    PlotImage plot = render_plot(table, series, options);
    write_image(path, plot.image);
    return plot.labels;
}

} // namespace lobe::tradeoff
