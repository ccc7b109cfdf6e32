// From plotted numbers to charts (runtime/plot/chart.h): scales, ticks, guides, legend and titles.
#pragma once
#include <string>

#include "runtime/plot/brdf_data.h"
#include "runtime/plot/chart.h"

namespace lobe::plot {

// "kd = (0.8, 0.8, 0.8), alpha = 0.3": the values plotted, in declaration order.
std::string params_summary(const BrdfSetup& b);

struct PolarStyle {
    bool log_radius = false; // radius log10(f), `decades` decades below the top ring
    int decades = 3;
};

// The lobe in the plane of incidence: N up, the light's side left, the mirror direction right; rings
// at the radius ticks; one curve per channel (one black curve when R = G = B everywhere).
Chart polar_chart(const BrdfSetup& b, const PolarData& d, const PolarStyle& style);

// ρ against θ_v from 0 to 90°, with the white furnace's ρ = 1 as a dashed line.
Chart albedo_chart(const BrdfSetup& b, const AlbedoData& d);

// The lit sphere as an image with the material's title.
Chart sphere_chart(const BrdfSetup& b, ChartImage image, const std::string& lighting);

} // namespace lobe::plot
