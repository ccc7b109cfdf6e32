// The Lowerer's aggregates (lang/lower_impl.h): a matrix is its column vectors, the operations
// MatrixEmitter's (lang/lower_matrix.h); a fixed-size array is one variable per element.
#include "lang/lower_impl.h"

namespace lobe::lowering {

MatrixEmitter Lowerer::mx(Span loc) {
    return MatrixEmitter([this, loc](Op op, Type t, std::vector<ValueId> a,
                                     int imm) { return emit(op, t, std::move(a), imm, loc); },
                         [this, loc](Constant c) { return konst(c, loc); });
}

// The place (var_of's) of a matrix local, argument or global: its first column's.
int Lowerer::matrix_var(const Expr& name) {
    return name.ref == RefKind::Arg ? arg_vars_[name.index] : var_of(name);
}

int Lowerer::column_place(int place, int c) {
    return place >= 0 ? place + c : place - c;
}

MatValue Lowerer::load_matrix(int place, Type t, Span loc) {
    MatValue m{t, {}};
    for (int c = 0; c < mat_dim(t); ++c) m.v.push_back(load_from(column_place(place, c), loc));
    return m;
}

void Lowerer::store_matrix(int place, const MatValue& m, Span loc) {
    for (size_t c = 0; c < m.v.size(); ++c) store_to(column_place(place, static_cast<int>(c)), m.v[c], loc);
}

// A matrix index: constant when written as a literal (sema checked its range), else clamped.
std::pair<ValueId, std::optional<int>> Lowerer::matrix_index(const Expr& idx) {
    if (idx.kind == ExprKind::IntLit) return {0, static_cast<int>(idx.ival)};
    return {expr(idx), std::nullopt};
}

MatValue Lowerer::operand(const Expr& e) {
    return is_matrix(e.type) ? mexpr(e) : MatValue{e.type, {expr(e)}};
}

std::vector<MatValue> Lowerer::operands(const Expr& e) {
    std::vector<MatValue> out;
    for (const auto& a : e.args) out.push_back(operand(*a));
    return out;
}

// A matrix-valued expression: its columns.
MatValue Lowerer::mexpr(const Expr& e) {
    switch (e.kind) {
    case ExprKind::Name:
        if (e.ref == RefKind::Const) // a const matrix: its constant initializer, lowered at each use
            return e.konst->var.init ? mexpr(*e.konst->var.init) : mx(e.span).zero(e.type);
        return load_matrix(matrix_var(e), e.type, e.span);
    case ExprKind::Unary:
        return e.op == Tok::Minus ? mx(e.span).negate(mexpr(*e.args[0])) : mexpr(*e.args[0]);
    case ExprKind::Binary: { // operands lowered left to right (a call's arguments have no order)
        MatValue a = operand(*e.args[0]);
        return mx(e.name_span).binary(binary_op(e.op), a, operand(*e.args[1]));
    }
    case ExprKind::Ternary: {
        ValueId c = expr(*e.args[0]);
        MatValue a = mexpr(*e.args[1]);
        return mx(e.span).select(c, a, mexpr(*e.args[2]));
    }
    case ExprKind::Call: return matrix_call(e);
    default: assert(false && "sema gives no other expression a matrix type"); return {};
    }
}

MatValue Lowerer::matrix_call(const Expr& e) {
    if (e.ref == RefKind::Constructor) return mx(e.span).construct(e.type, operands(e));
    if (e.ref == RefKind::MatrixBuiltin)
        return mx(e.span).call(static_cast<MatBuiltin>(e.index), operands(e));
    std::vector<ValueId> args; // a user function returning a matrix: one call per column
    for (const auto& a : operands(e)) args.insert(args.end(), a.v.begin(), a.v.end());
    MatValue m{e.type, {}};
    for (int c = 0; c < mat_dim(e.type); ++c)
        m.v.push_back(emit(Op::Call, vec_type(mat_dim(e.type)), args, func_index(e.func, c), e.span));
    return m;
}

// A non-matrix value computed from matrices (m * v, v * m, m == n, m[i], determinant), else 0.
ValueId Lowerer::matrix_operation(const Expr& e) {
    if (e.kind == ExprKind::Binary && (is_matrix(e.args[0]->type) || is_matrix(e.args[1]->type)))
        return mexpr_binary_value(e);
    if (e.kind == ExprKind::Index && is_matrix(e.args[0]->type)) {
        MatValue m = mexpr(*e.args[0]);
        auto [i, constant] = matrix_index(*e.args[1]);
        return mx(e.span).column(m, i, constant);
    }
    if (e.kind == ExprKind::Call && e.ref == RefKind::MatrixBuiltin) return matrix_call(e).v[0];
    return 0;
}

ValueId Lowerer::mexpr_binary_value(const Expr& e) {
    MatValue a = operand(*e.args[0]);
    return mx(e.name_span).binary(binary_op(e.op), a, operand(*e.args[1])).v[0];
}

// The matrix variable an assignment target is part of (m, m[i], m[i][j], m[i].xy), or null.
const Expr* Lowerer::matrix_root(const Expr& t) {
    const Expr* e = &t;
    if ((e->kind == ExprKind::Index || e->kind == ExprKind::Member) && e->args[0]->kind == ExprKind::Index &&
        is_matrix(e->args[0]->args[0]->type))
        e = e->args[0].get();
    if (e->kind == ExprKind::Index && is_matrix(e->args[0]->type)) e = e->args[0].get();
    return e->kind == ExprKind::Name && is_matrix(e->type) ? e : nullptr;
}

// target op= value where a matrix is assigned, or combined into a vector (v *= m)
void Lowerer::assign_matrix(const Expr& target, const Expr* root, Tok op, const Expr* value, Span loc) {
    MatValue v;
    if (op == Tok::Eq) {
        v = operand(*value);
    } else if (!is_matrix(target.type) && !(value && is_matrix(value->type))) { // m[i] += x, m[i][j]++
        ValueId cur = expr(target);
        ValueId rhs = value ? expr(*value) : konst(Constant::f(1), loc);
        v = {target.type, {emit(binary_op(op), target.type, {cur, splat_to(rhs, target.type, loc)}, 0, loc)}};
    } else {
        MatValue cur = operand(target);
        v = mx(loc).binary(binary_op(op), cur, operand(*value));
    }
    if (!root) { // v *= m
        const Expr& base = target.kind == ExprKind::Name ? target : *target.args[0];
        write_back(target, var_of(base), v.v[0], loc);
        return;
    }
    const int var = matrix_var(*root);
    if (&target == root) {
        store_matrix(var, v, loc);
        return;
    }
    MatValue m = load_matrix(var, root->type, loc);
    const Expr& col_expr = target.args[0].get() == root ? target : *target.args[0]; // m[i]
    auto [i, constant] = matrix_index(*col_expr.args[1]);
    ValueId col = v.v[0];
    if (&col_expr != &target) { // m[i][j] or m[i].xy: replace a part of the column
        const Type col_t = vec_type(mat_dim(root->type));
        ValueId whole = mx(loc).column(m, i, constant);
        if (target.kind == ExprKind::Member) { // a swizzle: one operand, no index
            col = emit(Op::Insert, col_t, {whole, col}, target.index, loc);
        } else if (const Expr& idx = *target.args[1]; idx.kind == ExprKind::IntLit) {
            int comp = static_cast<int>(idx.ival);
            col = emit(Op::Insert, col_t, {whole, col}, make_swizzle(&comp, 1), loc);
        } else {
            col = emit(Op::InsertDyn, col_t, {whole, expr(idx), col}, 0, loc);
        }
    }
    store_matrix(var, mx(loc).with_column(m, i, constant, col), loc);
}

void Lowerer::array_var(const VarDecl& v) {
    const int base = new_var(v.name + "[0]", v.type);
    for (int k = 1; k < v.array_len; ++k) new_var(v.name + "[" + std::to_string(k) + "]", v.type);
    vars_[&v] = base;
    std::vector<ValueId> init;
    if (v.init) init = array_values(*v.init);
    for (int k = 0; k < v.array_len; ++k)
        store(base + k, v.init ? init[k] : konst(Constant::zero(v.type)), v.name_span);
}

// The elements of an array value: a local array or a constructor (sema allows no other).
std::vector<ValueId> Lowerer::array_values(const Expr& e) {
    std::vector<ValueId> out;
    if (e.kind == ExprKind::Call) {
        for (const auto& a : e.args) out.push_back(expr(*a));
        return out;
    }
    if (e.ref == RefKind::Const) return array_values(*e.konst->var.init); // a const global's constructor
    const int base = array_place(e);
    for (int k = 0; k < e.array_len; ++k) out.push_back(load_from(column_place(base, k), e.span));
    return out;
}

// A local array's first variable, or a global one's first global (-1 - k).
int Lowerer::array_place(const Expr& a) {
    return a.ref == RefKind::GlobalVar ? -1 - global_index(a.konst) : vars_.at(a.local);
}

void Lowerer::store_array(const Expr& target, const std::vector<ValueId>& v, Span loc) {
    const int base = array_place(target);
    for (size_t k = 0; k < v.size(); ++k) store_to(column_place(base, static_cast<int>(k)), v[k], loc);
}

// a[i]: a constant index reads its element; a dynamic one, clamped to [0, n-1], picks the element
// of the largest k <= i through a chain of selects (i < 1 gives a[0], i > n-1 gives a[n-1]).
ValueId Lowerer::load_element(const Expr& e) {
    const Expr& a = *e.args[0];
    const Expr& idx = *e.args[1];
    if (idx.kind == ExprKind::IntLit && a.kind == ExprKind::Name && a.ref != RefKind::Const)
        return load_from(column_place(array_place(a), static_cast<int>(idx.ival)), e.span);
    std::vector<ValueId> elems = array_values(a);
    if (idx.kind == ExprKind::IntLit) return elems[static_cast<size_t>(idx.ival)];
    ValueId i = expr(idx), r = elems[0];
    for (size_t k = 1; k < elems.size(); ++k) {
        ValueId reach =
            emit(Op::Ge, Type::Bool, {i, konst(Constant::i(static_cast<long long>(k)))}, 0, e.span);
        r = emit(Op::Select, e.type, {reach, elems[k], r}, 0, e.span);
    }
    return r;
}

// a[i] = v: a constant index stores its element; a dynamic one (clamped as above) stores every
// element, v where k is the clamped index and the element's own value elsewhere.
void Lowerer::store_element(const Expr& target, ValueId v, Span loc, ValueId dyn_index) {
    const Expr& a = *target.args[0];
    const Expr& idx = *target.args[1];
    const int base = array_place(a);
    if (idx.kind == ExprKind::IntLit) {
        store_to(column_place(base, static_cast<int>(idx.ival)), v, loc);
        return;
    }
    ValueId i = dyn_index ? dyn_index : expr(idx);
    const int n = a.array_len;
    for (int k = 0; k < n; ++k) {
        if (n == 1) {
            store_to(base, v, loc);
            break;
        }
        const Op cmp = k == 0 ? Op::Le : k == n - 1 ? Op::Ge : Op::Eq;
        ValueId here = emit(cmp, Type::Bool, {i, konst(Constant::i(k))}, 0, loc);
        const int place = column_place(base, k);
        store_to(place, emit(Op::Select, a.type, {here, v, load_from(place, loc)}, 0, loc), loc);
    }
}

// a[i].xy = v, a[i][j] = v: the element (a dynamic i: selected, clamped) into a variable of its own,
// v written into that as into any vector, then the element stored back (promote forwards the copy).
void Lowerer::store_into_element(const Expr& target, ValueId v, Span loc, ValueId dyn_index) {
    const Expr& element = *target.args[0];
    const int tmp = new_var("element", element.type);
    store(tmp, load_element(element), loc);
    write_back(target, tmp, v, loc, dyn_index);
    store_element(element, load(tmp, loc), loc, 0);
}

} // namespace lobe::lowering
