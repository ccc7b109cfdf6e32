// Per-op local error, in the manner of Herbie's (Panchekha et al. 2015), for `lobe check --accuracy`
// (docs/local_error.md). The material runs in double at many shading points (lang/analysis/
// accuracy_sampling.h); every float op it executes is then run once more in float on its operands
// rounded to float (exactly rounded inputs) through the same semantics table, and compared with its
// double result rounded to float. What the op adds to its inputs' rounding, amplified by its
// condition, is what it loses: `1.0 - c*c` at c → 1 loses nearly everything, a multiply nothing.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lang/analysis/accuracy_sampling.h"
#include "lang/ir/eval.h"

namespace lobe {

// float's significand: 24 bits lost means no bit of the float result is right.
constexpr double kFloatBits = 24;

// Bits of float's 24 that `computed` loses against `exact`: log2(1 + ulps) with
//   ulps = max_k |computed_k - round(exact_k)| / ulp(max_k |round(exact_k)|),
// round() to the nearest float, ulp(x) the spacing of floats at x; at most 24, and 24 when the error
// is as large as a normal value itself (a zero for a non-zero, a wrong sign: no bit is right). A vector is
// judged as a whole, in ulps of its largest component (so an accurate direction with a component near zero is
// not flagged; a sum that cancels as a whole, L + V at L -> -V, is). A finite exact value that overflows
// float or meets a non-finite float, and NaN against a number, lose all 24.
double bits_lost(std::span<const double> exact, std::span<const float> computed);
double bits_lost(double exact, float computed);

// True for the ops whose local error is measured: pure ops with a float-based result that compute
// (arithmetic, the builtins, geometric ops, conversions to float); not shuffles or selects, which
// only move components, and not comparisons or int arithmetic.
bool measures_local_error(Op op, Type result);

// The local error of one execution of `inst` whose operands had the double values `args` and whose
// double result was `result`: the op in float (MathPolicy::Exact) on the operands rounded to float,
// against `result` rounded to float (bits_lost). `computed` receives the float result when non-null.
double op_bits_lost(const Inst& inst, std::span<const Constant> args, const Constant& result,
                    Constant* computed = nullptr);

// One source operation (the ops of the entry function with the same location and op, e.g. one stdlib
// line inlined twice, are merged), over every evaluation at every sample.
struct OpLocalError {
    Op op = Op::Const;
    Type type = Type::Void;
    Span loc;                      // may point into a stdlib file (inlined)
    bool in_material_file = false; // loc lies in the file that declares the material
    long long count = 0;           // evaluations
    double max_bits = 0, mean_bits = 0;
    int worst_sample = -1;                // index into LocalErrorReport::samples
    std::vector<Constant> worst_operands; // at the worst evaluation: the double operands,
    Constant worst_double, worst_float;   // the double result and the float result
};

struct LocalErrorOptions {
    int samples = 4096;
    uint64_t seed = 1;
};

struct LocalErrorReport {
    std::vector<AccuracySample> samples;
    int failed = 0;                // samples whose evaluation failed (a loop past its bound)
    std::vector<OpLocalError> ops; // ranked: the worst first (ranks_before)
};

// The ranking: by max bits lost, then mean bits lost, then source order. The max says how bad the op
// can get, the mean (over samples that lean toward the hard cases) how much of the input space is bad.
bool ranks_before(const OpLocalError& a, const OpLocalError& b);

// Measures `m`, a module lowered with double literals (the reference) and inlined (analysis_module).
LocalErrorReport measure_local_error(const Module& m, const LocalErrorOptions& opts = {});
// The same at chosen shading points (e.g. a subset of accuracy_samples).
LocalErrorReport measure_local_error(const Module& m, std::vector<AccuracySample> samples);

// The module --accuracy measures: `lowered` (lowered with MathPolicy::Double literals) in the double
// policy, inlined and folded to a fixed point (-O2), without the renderer's reflection equation: the
// material's brdf or surface function as its author wrote it. Returns the verifier's complaint in
// *error on failure (a compiler bug).
Module local_error_module(Module lowered, std::string* error = nullptr);

} // namespace lobe
