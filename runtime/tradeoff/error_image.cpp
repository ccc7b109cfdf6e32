#include "runtime/image/srgb.h"
#include "runtime/tradeoff/colormap.h"
#include "runtime/tradeoff/image_check.h"
#include "runtime/tradeoff/metrics.h"

#include <algorithm>
#include <cmath>

namespace lobe::tradeoff {

ImageData error_image(const ImageData& a, const ImageData& b, ErrorScale scale) {
    detail::check_same_size(a, b, "error_image");
    ImageData out{a.width, a.height, std::vector<float>(a.rgb.size())};
    for (size_t p = 0; p * 3 < a.rgb.size(); ++p) {
        double e = 0;
        bool bad = false;
        for (size_t c = 0; c < 3; ++c) {
            double d = std::abs(double(a.rgb[3 * p + c]) - double(b.rgb[3 * p + c]));
            bad |= !std::isfinite(d);
            e = std::max(e, d);
        }
        double t = bad ? 1.0 : scale.max > 0 ? std::min(e / scale.max, 1.0) : (e > 0 ? 1.0 : 0.0);
        std::array<double, 3> rgb = viridis(t);
        for (size_t c = 0; c < 3; ++c) out.rgb[3 * p + c] = float(srgb_decode(rgb[c]));
    }
    return out;
}

} // namespace lobe::tradeoff
