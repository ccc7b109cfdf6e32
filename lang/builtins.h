// Builtin functions, expanded from builtins.def into concrete overloads.
#pragma once
#include <string>
#include <utility>
#include <string_view>
#include <vector>

#include "lang/ir/ops.h"
#include "lang/param_qual.h"
#include "lang/types.h"

namespace lobe {

struct BuiltinOverload {
    std::string_view name;
    Op op;
    Type ret;
    std::vector<Type> args;
    std::string_view doc;
    // modf, frexp: the last argument is an `out` parameter, given out_op of the others
    bool has_out = false;
    Op out_op = Op::Const;
};

// All overloads named `name` (empty if it is not a builtin).
const std::vector<const BuiltinOverload*>& builtin_overloads(std::string_view name);
// The op's operands in the order of the builtin's arguments, put in the op's order: GLSL's
// mix(x, y, a) with a bool selector is select(a, y, x). Lowering and sema's constant evaluation both
// call this, so the two agree.
template <class V> void order_operands(const BuiltinOverload& b, std::vector<V>& args) {
    if (b.op == Op::Select && args.size() == 3) std::swap(args[0], args[2]);
}
const BuiltinOverload& builtin(int index);
int builtin_index(const BuiltinOverload* b);
const std::vector<std::string>& builtin_names();
// `float f(float, out int)`: quals (empty: all `in`) spells the out and inout parameters
std::string signature_text(std::string_view name, Type ret, const std::vector<Type>& args,
                           const std::vector<ParamQual>& quals = {});
// The qualifiers of an overload's parameters: its last one is `out` when it has one.
std::vector<ParamQual> builtin_quals(const BuiltinOverload& b);

} // namespace lobe
