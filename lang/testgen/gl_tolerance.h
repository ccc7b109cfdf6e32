// The tolerance of a GL result against lobe's reference evaluator (docs/glsl.md, "Known differences
// from the CPU renderer", as rules; docs/testing.md): what the differential tester's llvmpipe leg
// allows and what `lobe testgen` derives each expected output's tolerance from, one copy for both.
#pragma once
#include <span>
#include <string>

#include "lang/ir/eval.h"

namespace lobe::testgen {

// docs/glsl.md, "Known differences from the CPU renderer", as rules. Everything not listed is bit-exact
// on llvmpipe; a random program still compares within a tolerance because Mesa may refactor
// a·b + a·c (6 ulps in the hard-case cross-check) and the errors below propagate through what follows.
inline constexpr int kBaseUlps = 8;         // Mesa's refactoring of sums of products (docs/glsl.md: 6 ulps)
inline constexpr double kPropagation = 4.0; // slack for the errors carried through the ops that follow
inline constexpr double kAmplified = 16.0;  // the same for the amplification measured at the point (below)
inline constexpr double kTranscendentalAbs = 1e-5; // atan-based ≈ 2e-6 and log ≈ 3e-8 absolute, summed
inline constexpr float kTrigExemptArg = 65536.0f;  // sin/cos/tan of |x| >= 2^16: exempt (argument reduction)
inline constexpr double kIllConditioned = 1e-5;    // relative: see below
inline constexpr double kExtremeProduct = 0x1p64;  // Watch::extreme_product
inline constexpr const char* kRegroupedWhy = "regrouped without precise";
// Also by rule (docs/glsl.md): a point where any executed op saw a denormal operand or result is exempt
// (llvmpipe flushes them); so is one where an op made a NaN on the way (x * 0.0 -> 0 and x - x -> 0 may
// give llvmpipe a number there, which later ops such as inversesqrt, min or a comparison turn into any
// finite value); zeros of either sign are equal (x + 0.0 -> x, fmin); lobe's NaN result may be a number
// on llvmpipe; a NaN or inf from llvmpipe where lobe is finite is a disagreement. The tolerance grows with
// the program's amplification of rounding errors, measured at the point as the distance between lobe's
// float result and its double-policy result (llvmpipe's errors are amplified alike); a point is exempt
// as ill-conditioned where that distance exceeds kIllConditioned relative (the float result is mostly
// rounding) or one of the two is not finite.
// Denormal intermediates inside a composite op (mod's x/y, dot's products, normalize's squares...) are
// flushed too: a point where a product or quotient of an op's operand components is denormal is exempt,
// and so is one where such an op has an infinite operand (inf - inf inside dot or faceforward: Mesa's
// simplifications may make that NaN a number).

// The ULP distance llvmpipe's result of one op may have from lobe's (0: bit-exact), docs/glsl.md.
int gl_op_allowance(Op op);

// What the executed ops of one point imply for the comparison: an EvalObserver on the float (exact
// policy) evaluation of the library module at the point.
class Watch : public EvalObserver {
  public:
    int ulps = 0;        // the largest allowance of an executed op (0: none approximate)
    bool exempt = false; // the point is not compared (why says which rule)
    std::string why;
    // An executed product or quotient saw a magnitude of 2^64 or more, or a non-zero one of 2^-64 or
    // less: on a target without `precise` (glsl330, essl300) the driver may regroup constants around it
    // into an overflow or underflow lobe's order avoids (docs/glsl.md, "precise"). Where such a point
    // fails there, it is exempt (kRegroupedWhy); glsl450 keeps lobe's order and is compared.
    bool extreme_product = false;
    // An executed + or - absorbed a non-zero operand (1e30 - 1.0 == 1e30): there, Mesa's rewrites that
    // assume exact arithmetic ((p - 1.0 >= p) -> (-1.0 >= 0.0)) change the result on those targets too.
    bool absorbed_sum = false;
    bool regroup_risk() const { return extreme_product || absorbed_sum; }
    // GLSL's pow is exp2(y * log2(x)) with log2's absolute error up to 2^-21 for x in [0.5, 2], so its
    // relative error may reach ln 2 * |y| * 2^-21 there, far above its ulps for a large y
    // (pow(1 - 2^-24, 65536.5): 0.3 % on llvmpipe; docs/glsl.md). The largest such bound executed.
    double pow_rel = 0;
    void on_inst(const Function&, const Inst& inst, std::span<const Constant> args,
                 const Constant* result) override;
};

// The relative and absolute error llvmpipe may add at a point (before amplification), and the ulps
// behind them: ulps = max(kBaseUlps, watch.ulps), rel = (ulps · 2^-23 + watch.pow_rel) · kPropagation,
// abs = kTranscendentalAbs after an approximate op.
struct Allowance {
    double ulps = 0, rel = 0, abs = 0;
};
Allowance allowance_at(const Watch& w);

// True where the program amplifies rounding too much to compare one channel: lobe's float result
// `f` and its double-policy result `d` (rounded to float) differ by more than kIllConditioned
// relative, or one of them is NaN, or only one is infinite.
bool ill_conditioned(double f, double d);

// Known llvmpipe bugs (Mesa 22.3.6), reported; the emitted GLSL is right: the bug's name where the
// library module `m` has the shape of one (gl_tolerance.cpp lists them), else nullptr.
const char* known_llvmpipe_bug(const Module& m);

} // namespace lobe::testgen
