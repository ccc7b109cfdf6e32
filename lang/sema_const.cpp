// Constant expressions (const initializers, parameter defaults and ranges, loop bounds), evaluated
// through the same op semantics as the IR folder (ir/eval_op.h), and the bounded-loop check.
#include <algorithm>
#include <cmath>

#include "lang/ir/eval_op.h"
#include "lang/sema_impl.h"

namespace lobe {

namespace {
const double kBuiltinConstValues[] = {
#define BUILTIN_CONST(id, name, value) value,
#include "lang/globals.def"
};
} // namespace

Constant Sema::const_value(ConstDecl& c) {
    if (c.evaluated) return c.value;
    if (c.evaluating) {
        diags_.error(c.var.name_span, "constant '" + c.var.name + "' is defined in terms of itself");
        c.evaluated = true;
        c.value = Constant::zero(c.var.type);
        return c.value;
    }
    c.evaluating = true;
    // consts are checked without a function context: only constants are visible
    auto saved_func = func_;
    auto saved_scopes = std::move(scopes_);
    auto saved_lights = std::move(light_vars_);
    func_ = nullptr;
    scopes_.clear();
    light_vars_.clear();
    c.value = Constant::zero(c.var.type == Type::Struct ? Type::Float : c.var.type);
    if (c.var.array_size) {
        check_global_array(c); // sema_array.cpp
    } else if (is_matrix(c.var.type)) {
        check_matrix_global(c); // sema_matrix.cpp
    } else if (c.var.type == Type::Struct) {
        c.value = Constant::zero(Type::Float); // unused: lowering lowers the initializer itself
        check_struct_global(c);                // sema_struct.cpp
    } else if (c.var.init && check_expr(c.var.init) != Type::Error) {
        if (!coerce(c.var.init, c.var.type)) {
            diags_.error(c.var.init->span,
                         "cannot initialize '" + std::string(c.var.is_const ? "const " : "") +
                             std::string(type_name(c.var.type)) + " " + c.var.name +
                             "' with a value of type '" + std::string(type_name(c.var.init->type)) + "'");
        } else if (auto v = eval_const(*c.var.init)) {
            c.value = *v;
        }
    }
    func_ = saved_func;
    scopes_ = std::move(saved_scopes);
    light_vars_ = std::move(saved_lights);
    c.evaluating = false;
    c.evaluated = true;
    return c.value;
}

// Returns the value of a constant expression, or nullopt (with an error when `report`).
std::optional<Constant> Sema::eval_const(const Expr& e, bool report) {
    auto fail = [&](const Expr& at, const std::string& why) -> std::optional<Constant> {
        if (report) diags_.error(at.span, why);
        return std::nullopt;
    };
    std::vector<Constant> args;
    auto eval_args = [&]() -> bool {
        for (const auto& a : e.args) {
            auto v = eval_const(*a, report);
            if (!v) return false;
            args.push_back(*v);
        }
        return true;
    };
    auto op_on = [&](Op op, int imm = 0) { return eval_pure_op(op, imm, e.type, args); };
    // a placeholder for what failed to parse (or an operand already reported): reported, no value
    if (e.type == Type::Error) return std::nullopt;
    if (e.array_len) return fail(e, "an array is not a constant value; index it");
    if (e.type == Type::Struct || (e.kind == ExprKind::Member && e.args[0]->type == Type::Struct))
        return fail(e, "a struct is not a constant value");
    if (is_matrix(e.type) ||
        std::any_of(e.args.begin(), e.args.end(), [](auto& a) { return is_matrix(a->type); }))
        return fail(e, "a matrix expression is not a constant expression (yet)");
    switch (e.kind) {
    case ExprKind::IntLit: return Constant::i(e.ival);
    case ExprKind::FloatLit: return round_to(Constant::f(e.fval), MathPolicy::Exact);
    case ExprKind::BoolLit: return Constant::b(e.bval);
    case ExprKind::Name:
        switch (e.ref) {
        case RefKind::Const: return const_value(*const_cast<ConstDecl*>(e.konst));
        case RefKind::GlobalVar:
            return fail(e, "'" + e.name + "' is a global variable, not a constant (declare it 'const')");
        case RefKind::BuiltinConst:
            return round_to(Constant::f(kBuiltinConstValues[e.index]), MathPolicy::Exact);
        case RefKind::Local:
            if (e.local->is_const && e.local->init) return eval_const(*e.local->init, report);
            return fail(e, "'" + e.name + "' is not a constant");
        case RefKind::Global:
            return fail(e,
                        "'" + e.name + "' is a shading global, not a constant: it varies over the surface");
        case RefKind::MaterialParam:
            return fail(e, "'" + e.name + "' is a material parameter, not a constant");
        default: return fail(e, "'" + e.name + "' is not a constant");
        }
    case ExprKind::Convert:
        if (!eval_args()) return std::nullopt;
        if (width(e.type) > 1 && width(args[0].type) == 1) return op_on(Op::Splat);
        return op_on(Op::Convert);
    case ExprKind::Unary:
        if (!eval_args()) return std::nullopt;
        if (e.op == Tok::Plus) return args[0];
        return op_on(e.op == Tok::Minus ? Op::Neg : Op::Not);
    case ExprKind::Binary:
        if (!eval_args()) return std::nullopt;
        return op_on(binary_op(e.op));
    case ExprKind::Ternary:
        if (!eval_args()) return std::nullopt;
        return op_on(Op::Select);
    case ExprKind::Member:
        if (e.name == "length()") return Constant::i(e.index); // an array's or vector's, known to sema
        if (e.ref != RefKind::Swizzle) return fail(e, "light fields are not constants");
        if (!eval_args()) return std::nullopt;
        return op_on(Op::Swizzle, e.index);
    case ExprKind::Index: {
        if (e.args[0]->array_len) { // an element of a const array (sema_array.cpp): clamped as at run time
            const Expr* init = array_constant_init(*e.args[0]);
            if (!init)
                return fail(e, "'" + std::string(sm_.text(e.args[0]->span)) + "' is not a constant array");
            auto i = eval_const(*e.args[1], report);
            if (!i) return std::nullopt;
            const long long k = std::clamp(static_cast<long long>(i->v[0]), 0LL, e.args[0]->array_len - 1LL);
            return eval_const(*init->args[static_cast<size_t>(k)], report);
        }
        if (!eval_args()) return std::nullopt;
        return op_on(Op::ExtractDyn);
    }
    case ExprKind::Call:
        if (e.ref == RefKind::Constructor) {
            if (!eval_args()) return std::nullopt;
            if (is_scalar(e.type)) {
                Type saved = args[0].type;
                if (saved == e.type) return args[0];
                return op_on(Op::Convert);
            }
            // vectors: splat, truncate or concatenate (the arguments convert to the component type first)
            for (auto& a : args)
                if (scalar_of(a.type) != scalar_of(e.type))
                    a = eval_pure_op(Op::Convert, 0, vector_of(scalar_of(e.type), width(a.type)),
                                     std::span<const Constant>(&a, 1));
            if (args.size() == 1 && is_scalar(args[0].type)) return op_on(Op::Splat);
            if (args.size() == 1 && width(args[0].type) > width(e.type)) {
                int comps[4] = {0, 1, 2, 3};
                return op_on(Op::Swizzle, make_swizzle(comps, width(e.type)));
            }
            return op_on(Op::Construct);
        }
        if (e.ref == RefKind::Builtin) {
            if (!eval_args()) return std::nullopt;
            const BuiltinOverload& b = builtin(e.index);
            // scalar operands of componentwise ops are splatted, exactly as lowering does
            if (op_info(b.op).flags & CW)
                for (auto& a : args)
                    if (width(a.type) == 1 && is_any_vector(b.ret)) a = Constant::splat(b.ret, a.v[0]);
            order_operands(b, args);
            return eval_pure_op(b.op, 0, b.ret, args);
        }
        return fail(e, "calls to user functions are not constant expressions");
    }
    return fail(e, "not a constant expression");
}

bool Sema::depends_on_error(const Expr& e, int depth) const {
    if (e.type == Type::Error) return true;
    if (depth > 64) return false; // a long chain of constants: at worst one more error is printed
    if (e.kind == ExprKind::Name) {
        const Expr* init = e.ref == RefKind::Local && e.local && e.local->is_const ? e.local->init.get()
                           : e.ref == RefKind::Const && e.konst                    ? e.konst->var.init.get()
                                                                                   : nullptr;
        if (init && depends_on_error(*init, depth + 1)) return true;
    }
    for (const auto& a : e.args)
        if (a && depends_on_error(*a, depth + 1)) return true;
    return false;
}

// A `for` loop is bounded when it has the form
//   for (T i = c0; i OP c1; i++ | i-- | ++i | --i | i += c2 | i -= c2) body
// with constant c0, c1, c2, OP one of < <= > >= !=, and i not assigned in the body (checked by
// check_lvalue). The trip count is found by running the counter with lobe's own arithmetic.
void Sema::check_for_bounds(Stmt& s) {
    auto unbounded = [&](Span at, const std::string& why) {
        Diagnostic& d = diags_.error(at, "cannot prove this loop is bounded: " + why);
        Diagnostics::note(d, s.span,
                          "lobe accepts 'for (int i = A; i < B; i++)' (or <=, >, >=, !=, i--, i += C, i -= "
                          "C) with constant A, B, C");
    };
    // a value that is not constant only because of an error already reported: no second error
    auto not_constant = [&](const Expr& x, const std::string& why) {
        if (!depends_on_error(x)) unbounded(x.span, why);
    };
    if (!s.init || s.init->kind != StmtKind::Var || s.init->vars.size() != 1 || !s.init->vars[0]->init)
        return unbounded(s.span, "the loop must declare and initialize one counter");
    VarDecl& counter = *s.init->vars[0];
    if (counter.type != Type::Int && counter.type != Type::Float)
        return unbounded(counter.name_span, "the counter must be an int or a float");
    counter.is_loop_counter = true;
    auto start = eval_const(*counter.init, false);
    if (!start) return not_constant(*counter.init, "the initial value is not a constant");
    if (!s.value) return unbounded(s.span, "the loop has no condition");
    const Expr& cond = *s.value;
    auto is_counter = [&](const Expr& x) {
        return x.kind == ExprKind::Name && x.ref == RefKind::Local && x.local == &counter;
    };
    auto strip = [](const Expr& x) -> const Expr& {
        return x.kind == ExprKind::Convert && !x.args.empty() ? *x.args[0] : x;
    };
    if (cond.kind != ExprKind::Binary)
        return unbounded(cond.span, "the condition must compare the counter with a constant");
    Op cmp = binary_op(cond.op);
    bool counter_left = is_counter(strip(*cond.args[0]));
    bool counter_right = is_counter(strip(*cond.args[1]));
    if (!(counter_left || counter_right) ||
        !(cmp == Op::Lt || cmp == Op::Le || cmp == Op::Gt || cmp == Op::Ge || cmp == Op::Ne))
        return unbounded(cond.span, "the condition must compare the counter with a constant");
    auto bound = eval_const(*cond.args[counter_left ? 1 : 0], false);
    if (!bound) return not_constant(*cond.args[counter_left ? 1 : 0], "the bound is not a constant");
    if (!s.step) return unbounded(s.span, "the loop has no step");
    const Stmt& st = *s.step;
    Constant step;
    bool negate = false;
    if (st.kind == StmtKind::IncDec && is_counter(*st.target)) {
        step = counter.type == Type::Int ? Constant::i(1) : Constant::f(1);
        negate = st.op == Tok::MinusMinus;
    } else if (st.kind == StmtKind::Assign && is_counter(*st.target) &&
               (st.op == Tok::PlusEq || st.op == Tok::MinusEq)) {
        auto c = eval_const(*st.value, false);
        if (!c) return not_constant(*st.value, "the step is not a constant");
        step = *c;
        negate = st.op == Tok::MinusEq;
    } else {
        return unbounded(st.span, "the step must be i++, i--, i += C or i -= C");
    }
    count_trips(s, {counter.type, *start, cmp, *bound, counter_left, step, negate, st.span, cond.span});
}

// Runs the counter from its start with the loop's own arithmetic (the shared op semantics) until the
// condition fails: the trip count, or an error when it never fails or exceeds kMaxLoopTrips.
bool Sema::count_trips(Stmt& s, const CounterLoop& c) {
    // simulate with the counter's own type and the shared semantics
    const Constant* start = &c.start;
    Constant step = c.step;
    const Op cmp = c.cmp;
    const bool counter_left = c.counter_left;
    Constant i = c.type == Type::Float && start->type == Type::Int
                     ? eval_pure_op(Op::Convert, 0, Type::Float, std::span<const Constant>(start, 1))
                     : *start;
    if (step.type != i.type) step = eval_pure_op(Op::Convert, 0, i.type, std::span<const Constant>(&step, 1));
    Constant b = c.bound;
    if (b.type != i.type) b = eval_pure_op(Op::Convert, 0, i.type, std::span<const Constant>(&b, 1));
    Op advance = c.negate ? Op::Sub : Op::Add;
    long long trips = 0;
    for (;;) {
        Constant pair[2] = {counter_left ? i : b, counter_left ? b : i};
        if (eval_pure_op(cmp, 0, Type::Bool, pair).v[0] == 0) break;
        if (++trips > kMaxLoopTrips) {
            // tell a step in the wrong direction (or one that jumps over a '!=' bound) from a large count
            Constant s0 = start->type == i.type
                              ? *start
                              : eval_pure_op(Op::Convert, 0, i.type, std::span<const Constant>(start, 1));
            Constant first[2] = {s0, step};
            double d0 = std::abs(b.v[0] - s0.v[0]);
            double d1 = std::abs(b.v[0] - eval_pure_op(advance, 0, i.type, first).v[0]);
            if (d1 >= d0 || cmp == Op::Ne) {
                Diagnostic& d =
                    diags_.error(s.span, "this loop never ends: the counter never reaches its bound");
                Diagnostics::note(d, c.step_span,
                                  cmp == Op::Ne && d1 < d0
                                      ? "the step jumps over the value that '!=' waits for"
                                      : "the step moves the counter away from the bound");
            } else {
                Diagnostic& d = diags_.error(s.span, "loop runs more than " + std::to_string(kMaxLoopTrips) +
                                                         " iterations");
                Diagnostics::note(d, c.cond_span,
                                  "a loop may run at most " + std::to_string(kMaxLoopTrips) + " times");
            }
            return false;
        }
        Constant ops[2] = {i, step};
        i = eval_pure_op(advance, 0, i.type, ops);
    }
    s.trip_count = trips;
    return true;
}

} // namespace lobe
