// The one drawing routine of `lobe plot`: a Chart onto a cairo surface, SVG (vector) or an image
// surface encoded as PNG, in memory. Text is cairo's own ("toy") text API with DejaVu Sans, found
// by fontconfig (Debian's fonts-dejavu-core). Built into the plot module only (liblobe_plot.so).
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "runtime/plot/backend.h"

namespace lobe::plot {
namespace {

constexpr const char* kFont = "DejaVu Sans";
constexpr double kTop = 62, kBottom = 56, kLeft = 74, kRight = 26;

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

// Data coordinates -> surface coordinates.
struct Mapping {
    double x0, y0, w, h; // the plot area
    const Chart* c;
    double px(double x) const { return x0 + (x - c->x_min) / (c->x_max - c->x_min) * w; }
    double py(double y) const { return y0 + h - (y - c->y_min) / (c->y_max - c->y_min) * h; }
};

Mapping plot_area(const Chart& c) {
    Mapping m{kLeft, kTop, c.width - kLeft - kRight, c.height - kTop - kBottom, &c};
    if (c.equal_aspect) {
        const double sx = m.w / (c.x_max - c.x_min), sy = m.h / (c.y_max - c.y_min), s = std::min(sx, sy);
        const double w = s * (c.x_max - c.x_min), h = s * (c.y_max - c.y_min);
        m.x0 += (m.w - w) / 2, m.y0 += (m.h - h) / 2, m.w = w, m.h = h;
    }
    return m;
}

void set_colour(cairo_t* cr, const Rgb& c) {
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
}

// Text with its anchor at (x, y): ax, ay in {0, 0.5, 1} (left/centre/right, top/middle/baseline).
// Text at (x, y) anchored at (ax, ay) of its extents; a line wider than max_width (when > 0) is set
// in a smaller size so that it fits (a subtitle listing many parameters).
void text(cairo_t* cr, double x, double y, const std::string& s, double size, double ax, double ay,
          bool bold = false, double max_width = 0) {
    cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    if (max_width > 0 && e.x_advance > max_width) {
        cairo_set_font_size(cr, size * max_width / e.x_advance);
        cairo_text_extents(cr, s.c_str(), &e);
    }
    const double dy = ay == 0 ? -e.y_bearing : ay == 0.5 ? -e.y_bearing / 2 : 0;
    cairo_move_to(cr, x - ax * e.x_advance, y + dy);
    cairo_show_text(cr, s.c_str());
}

void draw_line(cairo_t* cr, const Mapping& m, const ChartLine& l) {
    set_colour(cr, l.colour);
    cairo_set_line_width(cr, l.width);
    const double dash[] = {5, 4};
    cairo_set_dash(cr, dash, l.dashed ? 2 : 0, 0);
    bool open = false;
    for (const auto& p : l.points) {
        if (!std::isfinite(p[0]) || !std::isfinite(p[1])) {
            open = false;
            continue;
        }
        if (open)
            cairo_line_to(cr, m.px(p[0]), m.py(p[1]));
        else
            cairo_move_to(cr, m.px(p[0]), m.py(p[1]));
        open = true;
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
}

void draw_image(cairo_t* cr, const Mapping& m, const ChartImage& img) {
    if (img.width <= 0 || img.height <= 0) return;
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, img.width, img.height);
    const int stride = cairo_image_surface_get_stride(s);
    unsigned char* data = cairo_image_surface_get_data(s);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const uint8_t* p = &img.rgb[(size_t(y) * img.width + x) * 3];
            reinterpret_cast<uint32_t*>(data + size_t(y) * stride)[x] =
                (uint32_t(p[0]) << 16) | (uint32_t(p[1]) << 8) | p[2];
        }
    cairo_surface_mark_dirty(s);
    const double scale = std::min(m.w / img.width, m.h / img.height);
    cairo_save(cr);
    cairo_translate(cr, m.x0 + (m.w - scale * img.width) / 2, m.y0 + (m.h - scale * img.height) / 2);
    cairo_scale(cr, scale, scale);
    cairo_set_source_surface(cr, s, 0, 0);
    cairo_paint(cr);
    cairo_restore(cr);
    cairo_surface_destroy(s);
}

void draw_frame(cairo_t* cr, const Mapping& m, const Chart& c) {
    cairo_set_line_width(cr, 1);
    for (const Tick& t : c.x_ticks) { // grid, then ticks and labels
        set_colour(cr, {0.9, 0.9, 0.9});
        cairo_move_to(cr, m.px(t.at), m.y0);
        cairo_line_to(cr, m.px(t.at), m.y0 + m.h);
        cairo_stroke(cr);
        set_colour(cr, {0.2, 0.2, 0.2});
        cairo_move_to(cr, m.px(t.at), m.y0 + m.h);
        cairo_line_to(cr, m.px(t.at), m.y0 + m.h + 5);
        cairo_stroke(cr);
        text(cr, m.px(t.at), m.y0 + m.h + 8, t.label, 11, 0.5, 0);
    }
    for (const Tick& t : c.y_ticks) {
        set_colour(cr, {0.9, 0.9, 0.9});
        cairo_move_to(cr, m.x0, m.py(t.at));
        cairo_line_to(cr, m.x0 + m.w, m.py(t.at));
        cairo_stroke(cr);
        set_colour(cr, {0.2, 0.2, 0.2});
        cairo_move_to(cr, m.x0 - 5, m.py(t.at));
        cairo_line_to(cr, m.x0, m.py(t.at));
        cairo_stroke(cr);
        text(cr, m.x0 - 8, m.py(t.at), t.label, 11, 1, 0.5);
    }
    set_colour(cr, {0.2, 0.2, 0.2});
    cairo_rectangle(cr, m.x0, m.y0, m.w, m.h);
    cairo_stroke(cr);
}

void draw_labels(cairo_t* cr, const Mapping& m, const Chart& c) {
    set_colour(cr, {0, 0, 0});
    text(cr, c.width / 2.0, 10, c.title, 16, 0.5, 0, true, c.width - 20.0);
    set_colour(cr, {0.3, 0.3, 0.3});
    text(cr, c.width / 2.0, 34, c.subtitle, 11, 0.5, 0, false, c.width - 20.0);
    set_colour(cr, {0, 0, 0});
    text(cr, m.x0 + m.w / 2, c.height - 14, c.x_label, 12, 0.5, 1);
    cairo_save(cr);
    cairo_translate(cr, 18, m.y0 + m.h / 2);
    cairo_rotate(cr, -M_PI / 2);
    text(cr, 0, 0, c.y_label, 12, 0.5, 0.5);
    cairo_restore(cr);
}

void draw_legend(cairo_t* cr, const Mapping& m, const Chart& c) {
    std::vector<const ChartLine*> named;
    for (const auto* list : {&c.curves, &c.guides})
        for (const ChartLine& l : *list)
            if (!l.name.empty()) named.push_back(&l);
    if (named.empty()) return;
    cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 11);
    double wmax = 0;
    for (const ChartLine* l : named) {
        cairo_text_extents_t e;
        cairo_text_extents(cr, l->name.c_str(), &e);
        wmax = std::max(wmax, e.x_advance);
    }
    const double row = 16, bw = wmax + 44, bh = row * named.size() + 8;
    const double x = m.x0 + m.w - bw - 8, y = m.y0 + 8;
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_rectangle(cr, x, y, bw, bh);
    cairo_fill_preserve(cr);
    set_colour(cr, {0.6, 0.6, 0.6});
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
    for (size_t i = 0; i < named.size(); ++i) {
        const double cy = y + 4 + row * (i + 0.5);
        const ChartLine& swatch = *named[i];
        set_colour(cr, swatch.colour);
        cairo_set_line_width(cr, swatch.width);
        const double dash[] = {5, 4};
        cairo_set_dash(cr, dash, swatch.dashed ? 2 : 0, 0);
        cairo_move_to(cr, x + 8, cy);
        cairo_line_to(cr, x + 32, cy);
        cairo_stroke(cr);
        cairo_set_dash(cr, dash, 0, 0);
        set_colour(cr, {0, 0, 0});
        text(cr, x + 38, cy, named[i]->name, 11, 0, 0.5);
    }
}

void draw(cairo_t* cr, const Chart& c) {
    set_colour(cr, {1, 1, 1});
    cairo_paint(cr);
    const Mapping m = plot_area(c);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    draw_image(cr, m, c.image);
    if (c.frame) draw_frame(cr, m, c);
    cairo_save(cr);
    cairo_rectangle(cr, m.x0, m.y0, m.w, m.h);
    cairo_clip(cr);
    for (const ChartLine& l : c.guides) draw_line(cr, m, l);
    for (const ChartLine& l : c.curves) draw_line(cr, m, l);
    cairo_restore(cr);
    for (const ChartNote& n : c.notes) {
        set_colour(cr, n.colour);
        text(cr, m.px(n.x), m.py(n.y), n.text, 10, 0.5, 0.5);
    }
    draw_labels(cr, m, c);
    draw_legend(cr, m, c);
}

bool check(cairo_status_t s, const char* what, std::string& error) {
    if (s == CAIRO_STATUS_SUCCESS) return true;
    error = std::string("cairo: ") + what + ": " + cairo_status_to_string(s);
    return false;
}

bool render(const Chart& c, ChartFormat format, std::string& out, std::string& error) {
    if (c.width < 64 || c.height < 64 || c.width > 8192 || c.height > 8192 || !(c.x_max > c.x_min) ||
        !(c.y_max > c.y_min)) {
        error = "a chart of " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                " with an empty or inverted range cannot be drawn";
        return false;
    }
    out.clear();
    cairo_surface_t* s = format == ChartFormat::Svg
                             ? cairo_svg_surface_create_for_stream(append, &out, c.width, c.height)
                             : cairo_image_surface_create(CAIRO_FORMAT_RGB24, c.width, c.height);
    cairo_t* cr = cairo_create(s);
    draw(cr, c);
    bool ok = check(cairo_status(cr), "drawing", error);
    cairo_destroy(cr);
    if (format == ChartFormat::Png) {
        cairo_surface_flush(s);
        ok = ok && check(cairo_surface_write_to_png_stream(s, append, &out), "PNG encoding", error);
    }
    cairo_surface_finish(s); // the SVG surface writes its document here
    ok = ok && check(cairo_surface_status(s), "the surface", error);
    cairo_surface_destroy(s);
    return ok;
}

const PlotBackend kBackend{PlotBackend::kAbi, sizeof(PlotBackend), render};

} // namespace

const PlotBackend& plot_backend() {
    return kBackend;
}

void check_plot_backend() {}

} // namespace lobe::plot
