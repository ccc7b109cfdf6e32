#include "runtime/tradeoff/colormap.h"

#include <algorithm>
#include <cmath>

namespace lobe::tradeoff {

namespace {

// matplotlib/_cm_listed.py, _viridis_data[round(255 i / 16)] for i = 0..16.
constexpr std::array<std::array<double, 3>, 17> viridis_points = {{
    {0.267004, 0.004874, 0.329415},
    {0.282327, 0.094955, 0.417331},
    {0.278826, 0.175490, 0.483397},
    {0.258965, 0.251537, 0.524736},
    {0.229739, 0.322361, 0.545706},
    {0.199430, 0.387607, 0.554642},
    {0.172719, 0.448791, 0.557885},
    {0.149039, 0.508051, 0.557250},
    {0.127568, 0.566949, 0.550556},
    {0.120081, 0.622161, 0.534946},
    {0.153894, 0.680203, 0.504172},
    {0.239374, 0.735588, 0.455688},
    {0.360741, 0.785964, 0.387814},
    {0.506271, 0.828786, 0.300362},
    {0.668054, 0.861999, 0.196293},
    {0.835270, 0.886029, 0.102646},
    {0.993248, 0.906157, 0.143936},
}};

} // namespace

std::array<double, 3> viridis(double t) {
    if (!(t > 0)) t = 0; // also NaN
    t = std::min(t, 1.0) * double(viridis_points.size() - 1);
    size_t i = std::min(size_t(t), viridis_points.size() - 2);
    double f = t - double(i);
    std::array<double, 3> c;
    for (int k = 0; k < 3; ++k)
        c[k] = viridis_points[i][k] + f * (viridis_points[i + 1][k] - viridis_points[i][k]);
    return c;
}

} // namespace lobe::tradeoff
