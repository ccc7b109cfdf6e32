// The Lowerer's structs (docs/architecture.md, "Structs are lowered"): a struct value is its leaves
// (StructDecl::leaves: scalars and vectors, nested structs expanded), a struct variable, argument or
// global one IR variable, argument or global per leaf, in order. A function returning a struct
// returns nothing in the IR: it stores its leaves into return slots (module globals, as out
// parameters do) just before its `ret`, and the caller loads them just after the call. So the IR,
// the passes and both back ends never see a struct.
#include "lang/lower_impl.h"

namespace lobe::lowering {

int Lowerer::struct_var(const std::string& name, const StructDecl& s) {
    for (size_t i = 0; i < s.leaves.size(); ++i)
        fn_->vars.push_back({name + "." + s.leaf_names[i], s.leaves[i]});
    return static_cast<int>(fn_->vars.size() - s.leaves.size());
}

std::vector<ValueId> Lowerer::zero_leaves(const StructDecl& s, Span loc) {
    std::vector<ValueId> v;
    for (Type t : s.leaves) v.push_back(konst(Constant::zero(t), loc));
    return v;
}

void Lowerer::store_struct(int place, const std::vector<ValueId>& v, Span loc) {
    for (size_t i = 0; i < v.size(); ++i) store_to(column_place(place, static_cast<int>(i)), v[i], loc);
}

std::optional<int> Lowerer::place_of(const Expr& e) {
    if (e.kind == ExprKind::Member && e.args[0]->type == Type::Struct) {
        auto base = place_of(*e.args[0]);
        if (!base) return std::nullopt;
        return column_place(*base, e.args[0]->strct->offsets[static_cast<size_t>(e.index)]);
    }
    if (e.kind != ExprKind::Name) return std::nullopt;
    if (e.ref == RefKind::Local || e.ref == RefKind::GlobalVar) return var_of(e);
    if (e.ref == RefKind::Arg && arg_vars_[static_cast<size_t>(e.index)] >= 0) return var_of(e);
    return std::nullopt;
}

std::vector<ValueId> Lowerer::svalues(const Expr& e) {
    const StructDecl& s = *e.strct;
    const int n = static_cast<int>(s.leaves.size());
    std::vector<ValueId> v;
    if (auto place = place_of(e)) {
        for (int i = 0; i < n; ++i) v.push_back(load_from(column_place(*place, i), e.span));
        return v;
    }
    switch (e.kind) {
    case ExprKind::Name:
        if (e.ref == RefKind::Const) return svalues(*e.konst->var.init); // a constant initializer
        assert(e.ref == RefKind::Arg);                                   // unassigned: its values
        for (int i = 0; i < n; ++i)
            v.push_back(arg_value_[static_cast<size_t>(e.index)] + static_cast<ValueId>(i));
        return v;
    case ExprKind::Call:
        if (e.ref == RefKind::Constructor) {
            for (const auto& a : e.args) push_arg(v, *a);
            return v;
        }
        call(e); // the result comes back through the return slots
        for (int i = 0; i < n; ++i)
            v.push_back(emit(Op::LoadGlobalVar, s.leaves[static_cast<size_t>(i)], {},
                             out_slot(e.func, kReturnSlot) + i, e.span));
        return v;
    case ExprKind::Member: { // a struct field of a struct value
        const std::vector<ValueId> all = svalues(*e.args[0]);
        const int off = e.args[0]->strct->offsets[static_cast<size_t>(e.index)];
        return std::vector<ValueId>(all.begin() + off, all.begin() + off + n);
    }
    default: assert(false && "sema admits no other struct-valued expression"); return v;
    }
}

ValueId Lowerer::struct_field(const Expr& e) {
    if (auto place = place_of(e)) return load_from(*place, e.span);
    return svalues(*e.args[0])[static_cast<size_t>(e.args[0]->strct->offsets[static_cast<size_t>(e.index)])];
}

// a == b: every leaf equal (a vector leaf: all of its components); a != b: not that
ValueId Lowerer::struct_equal(const Expr& e) {
    const std::vector<ValueId> a = svalues(*e.args[0]), b = svalues(*e.args[1]);
    ValueId all = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        ValueId eq = emit(Op::Eq, Type::Bool, {a[i], b[i]}, 0, e.name_span);
        all = all ? emit(Op::And, Type::Bool, {all, eq}, 0, e.name_span) : eq;
    }
    return e.op == Tok::EqEq ? all : emit(Op::Not, Type::Bool, {all}, 0, e.name_span);
}

void Lowerer::push_arg(std::vector<ValueId>& args, const Expr& a) {
    if (is_matrix(a.type)) {
        for (ValueId col : mexpr(a).v) args.push_back(col); // a matrix argument is its columns
    } else if (a.type == Type::Struct) {
        for (ValueId leaf : svalues(a)) args.push_back(leaf); // a struct argument is its leaves
    } else {
        args.push_back(expr(a));
    }
}

} // namespace lobe::lowering
