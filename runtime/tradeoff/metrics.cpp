#include "runtime/tradeoff/metrics.h"

#include "runtime/tradeoff/image_check.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lobe::tradeoff {

double psnr_from_rmse(double rmse) {
    if (!(rmse >= 0)) return std::numeric_limits<double>::quiet_NaN();
    if (rmse == 0) return std::numeric_limits<double>::infinity();
    return -20.0 * std::log10(rmse); // 20 log10(peak / rmse), peak = 1
}

ErrorMetrics measure_error(const ImageData& image, const ImageData& reference) {
    detail::check_same_size(image, reference, "measure_error");
    ErrorMetrics m;
    double sum_sq = 0, sum_abs = 0, max_abs = 0;
    bool nan = false;
    for (size_t i = 0; i < image.rgb.size(); ++i) {
        double d = std::abs(double(image.rgb[i]) - double(reference.rgb[i]));
        nan |= std::isnan(d);
        sum_sq += d * d;
        sum_abs += d;
        max_abs = std::max(max_abs, d);
    }
    // std::max drops NaN; a NaN pixel makes every error NaN instead of hiding it.
    size_t n = image.rgb.size();
    m.rmse = n ? std::sqrt(sum_sq / double(n)) : 0;
    m.mean_abs = n ? sum_abs / double(n) : 0;
    m.max_abs = nan ? std::numeric_limits<double>::quiet_NaN() : max_abs;
    m.psnr = psnr_from_rmse(m.rmse);
    m.ssim = ssim(image, reference);
    return m;
}

} // namespace lobe::tradeoff
