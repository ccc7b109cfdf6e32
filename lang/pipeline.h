// The material pipeline: the one place that turns a lowered material into the module both back
// ends run (the CPU interpreter and the GLSL emitter), so they can never be prepared differently:
//   brdf form -> reflection equation (lang/passes/reflection.h) -> inline -> [specialize to the scene]
//   -> promote/fold/cse/dce to a fixed point [-> zero -> fixed point], the verifier after each pass.
// The arithmetic policy is recorded in the module, so the folder folds in the arithmetic the
// back end executes.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "lang/ir/ir.h"
#include "lang/passes/reflection.h"
#include "lang/passes/specialize.h"
#include "lang/sema.h" // kMaxLoopIterations

namespace lobe {

struct PipelineOptions {
    ReflectionOptions reflection; // brdf form only: the terms of the reflection equation
    int opt_level = 2;
    std::optional<SceneFacts> scene; // set: specialize to it
    MathPolicy math = MathPolicy::Exact;
    bool clamp_negative = false; // negative_radiance: clamp (lang/passes/clamp_output.h)
};

struct PreparedModule {
    Module module;
    int ops_before = 0, ops_after = 0; // generic (optimized, not specialized) and final op counts
    std::vector<std::string> explain;  // what was simulated and what was removed, for --explain
};

// Throws std::runtime_error("internal error: ...") when the verifier rejects a pass's output.
PreparedModule prepare_material(Module lowered, const PipelineOptions& opts);

// The generic program (no scene) and the library form (-O2 only, no reflection equation).
// Return the verifier's complaint in *error on failure.
Module program_module(const Module& lowered, const ReflectionOptions& reflection, std::string* error);
Module library_module(const Module& lowered, std::string* error);

int count_ops(const Module& m);

// Loop iterations per shading point, as a GL driver counts them: each loop instance runs its trip
// count plus the test that exits it, nested loops multiply, a light loop counts as its GL form
// (16 lights). llvmpipe stops a shader's loops after about 65535 such iterations in all, silently,
// so both back ends refuse a material beyond kMaxLoopIterations (docs/limits.md): what one accepts,
// the other executes identically.
long long loop_iterations(const Module& m);
// IR instructions executed per shading point: each once per time its loops run it (loop_iterations'
// counting); the total static work that kMaxWorkPerPoint bounds.
long long work_per_point(const Module& m);
// Throws std::runtime_error naming `what` (the material) when loop_iterations or work_per_point
// exceeds its limit (kMaxLoopIterations, kMaxWorkPerPoint).
void check_loop_budget(const Module& m, const std::string& what);

} // namespace lobe
