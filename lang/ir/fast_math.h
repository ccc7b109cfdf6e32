// The fast policy's elementary functions: SLEEF's vectorized approximations (Debian libsleef-dev),
// in their 4-wide SSE2 form, which every x86-64 CPU runs, so the results do not depend on the
// machine. Maximum errors (SLEEF's documented bounds, checked by tests/lang/fast_math_test.cpp over
// 10^7 inputs per function): the _u35 functions 3.5 ulp (exp2 log log2 sin cos tan asin acos atan
// atan2), the _u10 ones 1.0 ulp (exp pow, for which SLEEF has no faster variant).
// A scalar call runs the same vector code on lane 0, so the constant folder and the batched
// interpreter compute the same value for every input (folding = execution holds under `fast`).
#pragma once
#include "lang/ir/semantics.h"

namespace lobe::sem {

// o[i] = f(a[i], b[i]) for i < n; b may be null for one-argument functions.
void fast_call_n(LibFn f, const float* a, const float* b, float* o, int n);
float fast_call(LibFn f, float a, float b);
// The documented bound of f in ulp (3.5 or 1.0).
double fast_ulp_bound(LibFn f);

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
