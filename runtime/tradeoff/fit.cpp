#include "runtime/tradeoff/fit.h"

#include <cmath>
#include <stdexcept>

namespace lobe::tradeoff {

PowerFit fit_power_law(const std::vector<double>& n, const std::vector<double>& y) {
    if (n.size() != y.size()) throw std::invalid_argument("fit_power_law: n and y differ in size");
    std::vector<double> lx, ly;
    for (size_t i = 0; i < n.size(); ++i)
        if (n[i] > 0 && y[i] > 0 && std::isfinite(n[i]) && std::isfinite(y[i])) {
            lx.push_back(std::log(n[i]));
            ly.push_back(std::log(y[i]));
        }
    PowerFit fit;
    if (lx.size() < 2) return fit;
    double k = double(lx.size()), mx = 0, my = 0;
    for (size_t i = 0; i < lx.size(); ++i) {
        mx += lx[i];
        my += ly[i];
    }
    mx /= k;
    my /= k;
    // Centred sums: no cancellation for large n.
    double sxx = 0, sxy = 0, syy = 0;
    for (size_t i = 0; i < lx.size(); ++i) {
        sxx += (lx[i] - mx) * (lx[i] - mx);
        sxy += (lx[i] - mx) * (ly[i] - my);
        syy += (ly[i] - my) * (ly[i] - my);
    }
    if (sxx == 0) return fit;
    fit.points = lx.size();
    fit.slope = sxy / sxx;
    fit.intercept = my - fit.slope * mx;
    double ss_res = 0;
    for (size_t i = 0; i < lx.size(); ++i) {
        double r = ly[i] - (fit.intercept + fit.slope * lx[i]);
        ss_res += r * r;
    }
    fit.r2 = syy == 0 ? 1.0 : 1.0 - ss_res / syy;
    return fit;
}

} // namespace lobe::tradeoff
