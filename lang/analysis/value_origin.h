// Where a bad value comes from: runs a module at one shading point with the reference evaluator
// and follows every value that is non-finite (NaN, Inf) or negative back to the instruction that
// made it so from operands that were not: the op that overflowed, divided 0 by 0 or subtracted
// too much. `lobe render --debug-nan` reports it with its source location (docs/debugging.md).
//
// The rule, per value: an instruction whose result is bad takes the origin of its first operand
// that is bad in the same way; with no such operand, the instruction is the origin. Loads and
// stores carry origins through variables, calls through their return value. Inputs (parameters,
// globals, light fields, constants folded from the scene) are origins when they are bad themselves.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "lang/ir/eval.h"

namespace lobe {

struct ValueOrigin {
    const Inst* inst = nullptr;   // the instruction that first produced the bad value
    const Function* fn = nullptr; // the function it belongs to
    std::vector<Constant> args;   // its operand values at that moment
    Constant result;              // the bad value it produced
};

struct OriginTrace {
    bool ok = false;
    std::string error;                    // the evaluator's, when !ok
    Constant value;                       // what the module returned at this point
    std::optional<ValueOrigin> nonfinite; // set when `value` has a NaN or Inf component
    std::optional<ValueOrigin> negative;  // set when `value` has a negative component
};

OriginTrace trace_value_origin(const Module& m, const EvalInputs& in, MathPolicy p);

bool has_nonfinite(const Constant& c); // a float component is NaN or Inf
bool has_negative(const Constant& c);  // a float component is < 0 (NaN is not)

} // namespace lobe
