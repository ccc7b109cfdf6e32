// `lobe render --debug-nan`: for a material's first bad sample (runtime/render/shade_lanes.h's
// BadSample), the op that first made the colour non-finite or negative, found by running the
// sample again in the reference evaluator (lang/analysis/value_origin.h), with its source location,
// its operand values and the sample's inputs. docs/debugging.md shows the output.
#pragma once
#include <string>

#include "runtime/render/material_setup.h"
#include "runtime/render/shade_lanes.h"

namespace lobe {

// The report, several lines, each ending in a newline. `mat` must have been compiled with
// MaterialOptions::keep_sources for the source lines to be shown.
std::string debug_nan_report(const CompiledMaterial& mat, const BadSample& s, const FrameConsts& fc);

} // namespace lobe
