// The plotted numbers as CSV (`lobe plot --csv`), one row per sample, %.9g, non-finite values as
// `nan` / `inf`: what the tests and scripts read.
#pragma once
#include <string>

#include "runtime/plot/brdf_data.h"

namespace lobe::plot {

// theta_o_deg,r,g,b (f, or f · cos θ_o with --cos)
std::string polar_csv(const PolarData& d);
// theta_v_deg,r,g,b,error
std::string albedo_csv(const AlbedoData& d);

} // namespace lobe::plot
