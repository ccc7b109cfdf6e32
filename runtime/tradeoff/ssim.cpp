// SSIM as documented in metrics.h: "valid" separable Gaussian filtering, no padding.
#include "runtime/tradeoff/metrics.h"

#include "runtime/tradeoff/image_check.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace lobe::tradeoff {

namespace {

constexpr int radius = 5; // int(truncate 3.5 * sigma 1.5 + 0.5), as scipy.ndimage and skimage
constexpr int window = 2 * radius + 1;
constexpr double sigma = 1.5;

std::array<double, window> gaussian_weights() {
    std::array<double, window> w;
    double sum = 0;
    for (int i = 0; i < window; ++i)
        sum += w[size_t(i)] = std::exp(-0.5 * double((i - radius) * (i - radius)) / (sigma * sigma));
    for (double& v : w) v /= sum;
    return w;
}

std::vector<double> luminance(const ImageData& img) {
    std::vector<double> y(size_t(img.width) * size_t(img.height));
    auto c = [](float v) { return std::clamp(double(v), 0.0, 1.0); }; // NaN stays NaN
    for (size_t i = 0; i < y.size(); ++i)
        y[i] = 0.2126 * c(img.rgb[3 * i]) + 0.7152 * c(img.rgb[3 * i + 1]) + 0.0722 * c(img.rgb[3 * i + 2]);
    return y;
}

// The Gaussian-weighted mean of `f` over each window wholly inside the w x h image: (w-10) x (h-10) values.
std::vector<double> filter_valid(const std::vector<double>& f, int w, int h) {
    static const std::array<double, window> g = gaussian_weights();
    int ow = w - 2 * radius, oh = h - 2 * radius;
    std::vector<double> rows(size_t(ow) * size_t(h)), out(size_t(ow) * size_t(oh));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < ow; ++x) {
            double s = 0;
            for (int k = 0; k < window; ++k) s += g[size_t(k)] * f[size_t(y) * size_t(w) + size_t(x + k)];
            rows[size_t(y) * size_t(ow) + size_t(x)] = s;
        }
    for (int y = 0; y < oh; ++y)
        for (int x = 0; x < ow; ++x) {
            double s = 0;
            for (int k = 0; k < window; ++k) s += g[size_t(k)] * rows[size_t(y + k) * size_t(ow) + size_t(x)];
            out[size_t(y) * size_t(ow) + size_t(x)] = s;
        }
    return out;
}

} // namespace

double ssim(const ImageData& a, const ImageData& b) {
    detail::check_same_size(a, b, "ssim");
    if (a.width < window || a.height < window) return std::numeric_limits<double>::quiet_NaN();
    const int w = a.width, h = a.height;
    std::vector<double> x = luminance(a), y = luminance(b);
    std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
    for (size_t i = 0; i < x.size(); ++i) {
        xx[i] = x[i] * x[i];
        yy[i] = y[i] * y[i];
        xy[i] = x[i] * y[i];
    }
    std::vector<double> ux = filter_valid(x, w, h), uy = filter_valid(y, w, h), uxx = filter_valid(xx, w, h),
                        uyy = filter_valid(yy, w, h), uxy = filter_valid(xy, w, h);
    const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03; // (K1 L)^2, (K2 L)^2 with L = 1
    double sum = 0;
    for (size_t i = 0; i < ux.size(); ++i) {
        double vx = uxx[i] - ux[i] * ux[i], vy = uyy[i] - uy[i] * uy[i], vxy = uxy[i] - ux[i] * uy[i];
        sum += ((2 * ux[i] * uy[i] + c1) * (2 * vxy + c2)) /
               ((ux[i] * ux[i] + uy[i] * uy[i] + c1) * (vx + vy + c2));
    }
    return sum / double(ux.size());
}

} // namespace lobe::tradeoff
