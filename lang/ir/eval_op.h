// Evaluates one pure op on constant operands through the op table (ir/op_table.h) in an arithmetic
// policy (ir/policy.h). Used by sema's constant expressions, the constant folder and the reference
// evaluator, so folding can never disagree with execution.
#pragma once
#include <span>

#include "lang/constant.h"
#include "lang/ir/ops.h"
#include "lang/ir/policy.h"

namespace lobe {

// Requires op_is_pure(op) and operands of the types the op's rule demands.
Constant eval_pure_op(Op op, int imm, Type result, std::span<const Constant> args,
                      MathPolicy p = MathPolicy::Exact);

// Rounds every float component to the policy's working precision (float for exact and fast).
Constant round_to(Constant c, MathPolicy p);

} // namespace lobe
