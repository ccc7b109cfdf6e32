// The reference evaluator: runs an IR module for one shading point, one instruction at a time,
// through ir/eval_op.h. It is the oracle for passes (the same point gives bit-identical results
// before and after optimization) and for the batched interpreter. Not fast, and not meant to be.
#pragma once
#include <array>
#include <span>
#include <string>
#include <vector>

#include "lang/ir/eval_op.h"
#include "lang/ir/ir.h"

namespace lobe {

struct EvalLight {
    Constant L = Constant::zero(Type::Vec3);     // unit vector to the light
    Constant color = Constant::zero(Type::Vec3); // radiance arriving at the point
    Constant distance = Constant::f(0);
};

constexpr int kGlobalCount = 0
#define GLOBAL(id, name, type, surface_only, doc) +1
#include "lang/globals.def"
    ;

struct EvalInputs {
    std::vector<Constant> params;                 // one per module parameter; empty = the defaults
    std::array<Constant, kGlobalCount> globals{}; // indexed by GlobalId; unset ones read as zero
    std::vector<EvalLight> lights;
    std::vector<Constant> args; // arguments of the entry function (brdf: L, V, N)
};

struct EvalResult {
    bool ok = false;
    Constant value;
    std::string error; // a broken module (the verifier should have caught it) or a loop past its bound
};

// Sees every instruction the evaluator executes, in execution order (a loop body once per trip), for
// tools that study one shading point: --debug-nan's origin tracing, --accuracy's per-op error.
// `args` are the operand values; `result` is the value the instruction defined, or for a store the
// value stored (variable `inst.imm`); null for control flow, which is reported after its regions ran.
// `fn` is the function being run.
class EvalObserver {
  public:
    virtual ~EvalObserver() = default;
    virtual void on_inst(const Function& fn, const Inst& inst, std::span<const Constant> args,
                         const Constant* result) = 0;
};

EvalResult evaluate(const Module& m, const EvalInputs& in, MathPolicy p = MathPolicy::Exact,
                    EvalObserver* observer = nullptr);

} // namespace lobe
