// libFuzzer target: any bytes as a lobe source file -> parse, sema -> for each material it accepts:
// lower in an arithmetic policy (exact, fast or double by the input's size), prepare at -O0 and -O2 (every
// pass, the verifier after each), the loop budget, the interval analysis of `lobe check --numerics`, and the
// reference evaluator at a few shading points. Findings: a crash or sanitizer report anywhere, an internal
// error (the verifier rejecting a pass's output), an evaluator error on a module the verifier took, and -O0
// and -O2 disagreeing on any bit of a result (NaN = NaN), which the folder promises (docs/ir.md).
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "lang/analysis/numerics.h"
#include "lang/ir/eval.h"
#include "lang/pipeline.h"
#include "lang/testgen/points.h"
#include "tests/fuzz/fuzz_front_end.h"

namespace {

using namespace lobe;

// Ordinary, grazing, back-facing and degenerate points (docs/hard_cases.md), lit by the lights of the
// differential tester (lang/testgen/points.h).
const testgen::Point kPoints[] = {
    {{0.1f, 0.2f, 0.3f}, {0, 0, 1}, {0.6f, 0, 0.8f}},
    {{1, -1, 2}, {0, 1, 0}, {1, 1e-7f, 0}},
    {{0, 0, 0}, {0, 0, -1}, {0, 0, 1}},
    {{1e30f, 0, -1e30f}, {0, 0, 0}, {0, 0, 0}},
};

bool same_bits(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, 8) == 0;
}

void run_material(const Compilation& comp, const MaterialDecl& mat, MathPolicy policy, int env_samples) {
    Module lowered = comp.lower(mat, policy);
    lowered.math = policy;
    PipelineOptions opts;
    opts.math = policy;
    opts.reflection.env_samples = env_samples;
    PreparedModule m0, m2;
    try {
        opts.opt_level = 0;
        m0 = prepare_material(lowered, opts);
        opts.opt_level = 2;
        m2 = prepare_material(lowered, opts);
    } catch (const std::exception& e) {
        fuzz::finding(std::string("prepare_material: ") + e.what());
    }
    try {
        check_loop_budget(m2.module, mat.name);
    } catch (const std::runtime_error&) {
        return; // refused before it runs, on both back ends (docs/limits.md)
    }
    NumericsAssumptions a;
    (void)analyze_numerics(m2.module, a);
    for (const testgen::Point& p : kPoints) {
        const EvalInputs in = testgen::inputs_at(p, policy);
        EvalResult r0 = evaluate(m0.module, in, policy), r2 = evaluate(m2.module, in, policy);
        if (!r0.ok || !r2.ok) fuzz::finding("evaluator: " + (r0.ok ? r2.error : r0.error));
        for (int c = 0; c < 4; ++c)
            if (!same_bits(r0.value.v[size_t(c)], r2.value.v[size_t(c)]))
                fuzz::finding("-O0 and -O2 disagree in material '" + mat.name + "' (" +
                              std::string(policy_name(policy)) +
                              "): " + std::to_string(r0.value.v[size_t(c)]) + " vs " +
                              std::to_string(r2.value.v[size_t(c)]));
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::unique_ptr<Compilation> comp = fuzz::compile(data, size);
    if (!comp) return 0;
    // One arithmetic policy per input, and the environment integral (a small one) on every other
    // one, chosen by the input's size, so that an input stays fast (a mutation that changes the
    // size tries the next policy).
    const MathPolicy policy = MathPolicy(size % 3);
    const int env_samples = (size / 3) % 2 ? 4 : 0;
    for (const MaterialDecl* m : comp->user_materials()) run_material(*comp, *m, policy, env_samples);
    return 0;
}
