// libFuzzer target: any bytes as a lobe source file -> parse, sema -> for each material it accepts:
// lower in an arithmetic policy (exact, fast or double by the input's size), prepare at -O0 and -O2 (every
// pass, the verifier after each), the loop budget, the interval analysis of `lobe check --numerics`, and the
// reference evaluator at a few shading points. Findings: a crash or sanitizer report anywhere, an internal
// error (the verifier rejecting a pass's output), an evaluator error on a module the verifier took, and -O0
// and -O2 disagreeing on any bit of a result (NaN = NaN), which the folder promises (docs/ir.md).
#include "tests/fuzz/fuzz_checks.h"

using namespace lobe;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::unique_ptr<Compilation> comp = fuzz::compile(data, size);
    if (!comp) return 0;
    // One arithmetic policy per input, and the environment integral (a small one) on every other
    // one, chosen by the input's size, so that an input stays fast (a mutation that changes the
    // size tries the next policy).
    const MathPolicy policy = MathPolicy(size % 3);
    const int env_samples = (size / 3) % 2 ? 4 : 0;
    for (const MaterialDecl* m : comp->user_materials()) fuzz::check_pipeline(*comp, *m, policy, env_samples);
    return 0;
}
