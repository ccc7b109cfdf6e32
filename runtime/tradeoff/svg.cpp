#include "runtime/tradeoff/svg.h"

#include <cmath>
#include <cstdio>

namespace lobe::tradeoff {

namespace {

std::string esc(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
}

std::string line(double x0, double y0, double x1, double y1, const char* style) {
    return "<line x1=\"" + num(x0) + "\" y1=\"" + num(y0) + "\" x2=\"" + num(x1) + "\" y2=\"" + num(y1) +
           "\" " + style + "/>\n";
}

std::string text(double x, double y, const std::string& s, const char* attrs) {
    return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" " + attrs + ">" + esc(s) + "</text>\n";
}

std::string points(const std::vector<PlotPoint>& p) {
    std::string s;
    for (const PlotPoint& q : p) s += (s.empty() ? "" : " ") + num(q.x) + "," + num(q.y);
    return s;
}

std::string grid(const PlotLayout& l) {
    std::string s;
    const char* major = "stroke=\"#cccccc\" stroke-width=\"1\"";
    const char* minor = "stroke=\"#eeeeee\" stroke-width=\"1\"";
    for (int e = l.x_lo; e <= l.x_hi; ++e) {
        for (int m = 2; m <= 9 && e < l.x_hi; ++m) {
            double x = l.px(m * std::pow(10.0, e));
            s += line(x, l.top, x, l.bottom, minor);
        }
        double x = l.px(std::pow(10.0, e));
        s += line(x, l.top, x, l.bottom, major);
        s += line(x, l.bottom, x, l.bottom + 5, "stroke=\"#333333\"");
        s += text(x, l.bottom + 19, decade_label(e), "text-anchor=\"middle\"");
    }
    for (int e = l.y_lo; e <= l.y_hi; ++e) {
        for (int m = 2; m <= 9 && e < l.y_hi && !(l.zero_floor && e == l.y_lo); ++m) {
            double y = l.py(m * std::pow(10.0, e));
            s += line(l.left, y, l.right, y, minor);
        }
        double y = l.py(std::pow(10.0, e));
        s += line(l.left, y, l.right, y, major);
        s += line(l.left - 5, y, l.left, y, "stroke=\"#333333\"");
        s += text(l.left - 8, y + 4, l.y_label(e), "text-anchor=\"end\"");
    }
    return s;
}

} // namespace

std::string write_svg(const Table& table, const std::vector<Series>& series, const PlotOptions& options) {
    PlotLayout l = plot_layout(table, series, options);
    std::string w = std::to_string(l.width), h = std::to_string(l.height);
    std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                    "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
                    w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h +
                    "\" font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"12\">\n";
    s += "<rect x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h + "\" fill=\"#ffffff\"/>\n";
    if (!options.title.empty()) s += text(l.left, 24, options.title, "font-size=\"15\"");
    s += grid(l);
    s += "<rect x=\"" + num(l.left) + "\" y=\"" + num(l.top) + "\" width=\"" + num(l.right - l.left) +
         "\" height=\"" + num(l.bottom - l.top) + "\" fill=\"none\" stroke=\"#333333\"/>\n";
    s += text((l.left + l.right) / 2, l.bottom + 42, "time (ms)", "text-anchor=\"middle\"");
    s += "<text transform=\"translate(18," + num((l.top + l.bottom) / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">RMSE</text>\n";

    std::vector<PlotPoint> front = front_path(table, l);
    const char* front_style =
        "fill=\"none\" stroke=\"#222222\" stroke-width=\"1.5\" stroke-dasharray=\"6,4\"";
    if (front.size() >= 2) s += "<polyline points=\"" + points(front) + "\" " + front_style + "/>\n";

    for (size_t k = 0; k < series.size(); ++k) {
        std::string colour = series_colour_hex(k);
        s += "<g stroke=\"" + colour + "\">\n";
        std::vector<PlotPoint> path = series_path(table, series[k], l);
        if (path.size() >= 2)
            s += "<polyline points=\"" + points(path) + "\" fill=\"none\" stroke-width=\"1.5\"/>\n";
        for (size_t i : series[k].rows) {
            if (i >= table.rows.size() || !PlotLayout::plottable(table.rows[i])) continue;
            const Row& r = table.rows[i];
            PlotPoint p = l.at(r);
            s += "<circle cx=\"" + num(p.x) + "\" cy=\"" + num(p.y) +
                 "\" r=\"4\" stroke-width=\"1.5\" fill=\"" + (r.rmse > 0 ? colour : std::string("#ffffff")) +
                 "\"><title>" + esc(r.config) + "</title></circle>\n";
        }
        s += "</g>\n";
    }

    for (size_t k = 0; k <= series.size(); ++k) {
        PlotPoint p = l.legend_rows[k];
        if (k < series.size()) {
            std::string c = series_colour_hex(k);
            s += "<line x1=\"" + num(p.x) + "\" y1=\"" + num(p.y) + "\" x2=\"" + num(p.x + 24) + "\" y2=\"" +
                 num(p.y) + "\" stroke=\"" + c + "\" stroke-width=\"1.5\"/>\n";
            s +=
                "<circle cx=\"" + num(p.x + 12) + "\" cy=\"" + num(p.y) + "\" r=\"4\" fill=\"" + c + "\"/>\n";
            s += text(p.x + 32, p.y + 4, series[k].name, "");
        } else {
            s += line(p.x, p.y, p.x + 24, p.y, front_style);
            s += text(p.x + 32, p.y + 4, "Pareto front", "");
        }
    }
    return s + "</svg>\n";
}

} // namespace lobe::tradeoff
