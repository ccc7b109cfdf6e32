// Matrices in lowering: a matN is N column vectors (vecN values), so the IR, the folder, the
// interpreter and the GLSL back end never see a matrix. Every matrix operation lobe has is
// defined here once, as IR over vector ops (docs/architecture.md, "Matrices").
#pragma once
#include <functional>
#include <optional>
#include <vector>

#include "lang/ir/ir.h"
#include "lang/matrix_builtins.h"

namespace lobe {

// An operand of a matrix operation: a matrix (its columns), or a scalar / vector (one value).
struct MatValue {
    Type type = Type::Error;
    std::vector<ValueId> v;
};

class MatrixEmitter {
  public:
    using EmitFn = std::function<ValueId(Op, Type, std::vector<ValueId>, int imm)>;
    using ConstFn = std::function<ValueId(Constant)>;
    MatrixEmitter(EmitFn emit, ConstFn konst) : emit_(std::move(emit)), konst_(std::move(konst)) {}

    // Constructors. `parts` are the arguments, already lowered (ints and bools converted to float).
    MatValue construct(Type t, const std::vector<MatValue>& parts);
    MatValue zero(Type t);
    // a op b for + - * / (GLSL's rules: * of two matrices or of a matrix and a vector is the linear
    // algebra product, everything else componentwise with a scalar spread over the matrix), and == !=.
    MatValue binary(Op op, const MatValue& a, const MatValue& b);
    MatValue negate(const MatValue& m);
    MatValue select(ValueId cond, const MatValue& a, const MatValue& b);
    // m[i]: a constant index picks the column; a dynamic one is clamped to [0, N-1] as ExtractDyn is.
    ValueId column(const MatValue& m, ValueId index, std::optional<int> constant_index);
    MatValue with_column(const MatValue& m, ValueId index, std::optional<int> constant_index, ValueId col);
    MatValue call(MatBuiltin b, const std::vector<MatValue>& args);

  private:
    using Elems = std::vector<std::vector<ValueId>>; // [column][row] scalars
    ValueId comp(ValueId v, int k);
    ValueId splat(ValueId s, Type t);
    ValueId f(double x) { return konst_(Constant::f(x)); }
    Elems elements(const MatValue& m);
    MatValue from_elements(const Elems& e);
    ValueId mul_mv(const MatValue& m, ValueId v);
    MatValue transpose(const MatValue& m);
    ValueId det(const Elems& e);
    MatValue inverse(const MatValue& m);
    MatValue columnwise(Op op, const MatValue& a, const MatValue& b);

    EmitFn emit_;
    ConstFn konst_;
};

} // namespace lobe
