// Evaluates one pure op on constant operands through ir/semantics.h. Used by the constant folder
// and by the reference evaluator, so folding can never disagree with execution.
#pragma once
#include <span>

#include "lang/constant.h"
#include "lang/ir/ops.h"

namespace lobe {

enum class Precision : uint8_t { Float, Double };

// Requires op_is_pure(op) and operands of the types the op's rule demands.
Constant eval_pure_op(Op op, int imm, Type result, std::span<const Constant> args,
                      Precision p = Precision::Float);

// Rounds every float component to the working precision.
Constant round_to(Constant c, Precision p);

} // namespace lobe
