// The fast policy's elementary functions: SLEEF's vectorized approximations (Debian libsleef-dev),
// 8-wide AVX2 + FMA where the CPU has it, else the 4-wide SSE2 form every x86-64 CPU runs (chosen
// once per process). The two may differ in the last bits — fast is not bit-reproducible across
// machines, only within its bounds; exact is. Maximum errors (SLEEF's documented bounds, checked by
// tests/lang/fast_math_test.cpp over 10^7 inputs per function): the _u35 functions 3.5 ulp (exp2 log log2 sin
// cos tan asin acos atan atan2), the _u10 ones 1.0 ulp (exp pow, for which SLEEF has no faster variant). A
// scalar call runs the same vector code on lane 0, so the constant folder and the batched interpreter compute
// the same value for every input (folding = execution holds under `fast`). SLEEF's sin, cos and tan pick
// their argument reduction per vector, so a block with a lane outside the fast range (|x| >= 62.5, inf,
// NaN) is computed lane by lane: a lane's value never depends on the other lanes of its batch
// (tests/difftest/regressions/fast_*_depends_on_other_lanes.lobe).
#pragma once
#include "lang/ir/semantics.h"

namespace lobe::sem {

// o[i] = f(a[i], b[i]) for i < n; b may be null for one-argument functions.
void fast_call_n(LibFn f, const float* a, const float* b, float* o, int n);
float fast_call(LibFn f, float a, float b);
// The documented bound of f in ulp (3.5 or 1.0).
double fast_ulp_bound(LibFn f);
// The SLEEF width in use: "avx2" (8 lanes, FMA) where the CPU has it, else "sse2" (4 lanes);
// LOBE_FAST_ISA=sse2 in the environment forces the latter.
const char* fast_math_isa();
// One width explicitly, for tests that hold both to the bounds (Avx2 only where available).
enum class FastIsa { Sse2, Avx2 };
bool fast_isa_available(FastIsa isa);
void fast_call_n_on(FastIsa isa, LibFn f, const float* a, const float* b, float* o, int n);

struct FastLib {
    template <LibFn F, class T> static T call(T a, T b = T(0)) {
        static_assert(sizeof(T) == sizeof(float), "the fast policy is float-only");
        return fast_call(F, a, b);
    }
    template <LibFn F, class T> static void call_n(const T* a, const T* b, T* o, int n) {
        fast_call_n(F, a, b, o, n);
    }
};

} // namespace lobe::sem
