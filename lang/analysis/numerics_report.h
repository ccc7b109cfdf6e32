// `lobe check --numerics` for one material (docs/numerics.md): runs the analysis of
// lang/analysis/numerics.h under the renderer's guarantees and says either "output proven finite and
// non-negative" or, for each way the output may fail, the op where it starts, with its source location,
// and the parameter values that lead to it.
#pragma once
#include <string>
#include <vector>

#include "lang/analysis/numerics.h"
#include "lang/diagnostics.h"

namespace lobe {

struct NumericsOptions {
    double light_max = 1e4; // without a scene: every light colour, ambient and environment component
    // The module was prepared for a scene (lang/pipeline.h: reflection equation, specialization): it is
    // analysed as it is, with the scene's lights and parameters already in it.
    bool prepared = false;
    std::string scene_name; // for the summary line
    // With a scene: where its surfaces are (the box of every mesh, slightly widened); P lies inside.
    std::optional<std::array<range::Itv, 3>> position;
};

struct NumericsCheck {
    std::string material;
    bool analysed = true;    // false: the module could not be analysed (calls left: an internal error)
    bool proven = false;     // finite and non-negative under `assumptions`
    std::string assumptions; // "L, V, N unit; N·L ≥ 0; params in their ranges"
    range::AbsVal output;    // the output's range (brdf form: the brdf under N·L ≥ 0)
    std::vector<Diagnostic> warnings; // one per hazard: at its origin op, notes with the inputs
    std::string summary() const;      // the one line printed per material
};

// `m` is a lowered material (the driver's output) or, with opts.prepared, the pipeline's module.
NumericsCheck check_numerics(const Module& m, const NumericsOptions& opts);

} // namespace lobe
