#include "runtime/tradeoff/canvas.h"

#include "runtime/image/srgb.h"

#include <algorithm>
#include <cmath>

namespace lobe::tradeoff {

namespace {

double ramp(double signed_distance) {
    return std::clamp(0.5 - signed_distance, 0.0, 1.0);
}

double segment_distance(double px, double py, double x0, double y0, double x1, double y1) {
    double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? std::clamp(((px - x0) * dx + (py - y0) * dy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(px - (x0 + t * dx), py - (y0 + t * dy));
}

} // namespace

Canvas::Canvas(int width, int height, Colour background)
    : width_(std::max(width, 0)), height_(std::max(height, 0)), srgb_(size_t(width_) * size_t(height_) * 3) {
    for (size_t i = 0; i < srgb_.size(); ++i) srgb_[i] = float(background[i % 3]);
}

void Canvas::blend(int x, int y, double alpha, Colour c) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_ || alpha <= 0) return;
    float* p = &srgb_[(size_t(y) * size_t(width_) + size_t(x)) * 3];
    for (int k = 0; k < 3; ++k) p[k] = float(p[k] + alpha * (c[size_t(k)] - p[k]));
}

// Visits the pixels of the box [x0, x1] x [y0, y1] (grown by a pixel) with cov(centre x, centre y).
template <class Coverage>
void Canvas::shade(double x0, double y0, double x1, double y1, Colour c, Coverage cov) {
    int xa = std::max(0, int(std::floor(x0 - 1))), xb = std::min(width_ - 1, int(std::ceil(x1 + 1)));
    int ya = std::max(0, int(std::floor(y0 - 1))), yb = std::min(height_ - 1, int(std::ceil(y1 + 1)));
    for (int y = ya; y <= yb; ++y)
        for (int x = xa; x <= xb; ++x) blend(x, y, cov(x + 0.5, y + 0.5), c);
}

void Canvas::line(double x0, double y0, double x1, double y1, double thickness, Colour c) {
    double r = thickness / 2;
    shade(std::min(x0, x1) - r, std::min(y0, y1) - r, std::max(x0, x1) + r, std::max(y0, y1) + r, c,
          [&](double px, double py) { return ramp(segment_distance(px, py, x0, y0, x1, y1) - r); });
}

void Canvas::dashed_line(double x0, double y0, double x1, double y1, double thickness, double dash,
                         double gap, Colour c) {
    double len = std::hypot(x1 - x0, y1 - y0);
    if (len == 0 || dash <= 0) return;
    for (double s = 0; s < len; s += dash + gap) {
        double e = std::min(s + dash, len);
        line(x0 + (x1 - x0) * s / len, y0 + (y1 - y0) * s / len, x0 + (x1 - x0) * e / len,
             y0 + (y1 - y0) * e / len, thickness, c);
    }
}

void Canvas::disc(double cx, double cy, double radius, Colour c) {
    shade(cx - radius, cy - radius, cx + radius, cy + radius, c,
          [&](double px, double py) { return ramp(std::hypot(px - cx, py - cy) - radius); });
}

void Canvas::ring(double cx, double cy, double radius, double thickness, Colour c) {
    double r = radius + thickness / 2;
    shade(cx - r, cy - r, cx + r, cy + r, c, [&](double px, double py) {
        return ramp(std::abs(std::hypot(px - cx, py - cy) - radius) - thickness / 2);
    });
}

ImageData Canvas::to_image() const {
    ImageData img{width_, height_, std::vector<float>(srgb_.size())};
    for (size_t i = 0; i < srgb_.size(); ++i)
        img.rgb[i] = float(srgb_decode(std::clamp(double(srgb_[i]), 0.0, 1.0)));
    return img;
}

} // namespace lobe::tradeoff
