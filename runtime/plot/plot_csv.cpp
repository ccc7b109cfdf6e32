#include "runtime/plot/plot_csv.h"

#include <cstdio>

namespace lobe::plot {
namespace {

void row(std::string& out, double a, const glm::dvec3& v) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.9g", a, v.x, v.y, v.z);
    out += buf;
}

} // namespace

std::string polar_csv(const PolarData& d) {
    std::string out = "theta_o_deg,r,g,b\n";
    for (size_t k = 0; k < d.f.size(); ++k) {
        row(out, d.theta_o[k], d.f[k]);
        out += "\n";
    }
    return out;
}

std::string albedo_csv(const AlbedoData& d) {
    std::string out = "theta_v_deg,r,g,b,error\n";
    for (size_t k = 0; k < d.rho.size(); ++k) {
        row(out, d.theta_v[k], d.rho[k]);
        char buf[40];
        std::snprintf(buf, sizeof buf, ",%.3g\n", d.error[k]);
        out += buf;
    }
    return out;
}

} // namespace lobe::plot
