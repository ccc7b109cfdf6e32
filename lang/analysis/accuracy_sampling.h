// The shading points `lobe check --accuracy` evaluates a material at (docs/local_error.md): random unit
// vectors in the configurations the renderer produces (N·L >= 0, N·V >= 0), parameters across their
// declared ranges, and approaches to the hard cases of a BRDF (grazing light or view, L = N, V = N,
// L = V, L at the mirror direction of V), at angular distances log-uniform down to float's resolution
// and at the hard case itself. Every input is a float value (as the renderer hands them to a material),
// drawn from a fixed-seed generator of our own, so the sample set is the same on every platform.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "lang/ir/eval.h"

namespace lobe {

// Where a sample comes from. Uniform: random directions; the others approach a hard case.
enum class SampleKind : uint8_t { Uniform, GrazingL, GrazingV, LtoN, VtoN, LtoV, LtoMirror };
std::string_view sample_kind_text(SampleKind k); // "L → N", "grazing L (N·L → 0)", ...

struct AccuracySample {
    EvalInputs inputs;                      // brdf form: args L, V, N; both forms: globals, params, one light
    double L[3] = {}, V[3] = {}, N[3] = {}; // the float directions (also in `inputs`)
    SampleKind kind = SampleKind::Uniform;
    double distance = 0; // approaches: the angle (radians) to the hard case before rounding to float
};

// `count` samples of module `m`'s inputs from `seed`: the first eighth uniform, the rest split evenly
// over the hard-case approaches, each of those at the hard case itself one time in eight.
std::vector<AccuracySample> accuracy_samples(const Module& m, int count, uint64_t seed = 1);

// A short description of a sample: "N·L = 0.5, N·V = 0.99999994, L·V = 0.49, shininess = 64".
std::string describe_sample(const Module& m, const AccuracySample& s);

} // namespace lobe
