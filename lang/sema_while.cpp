// `while` and `do ... while` loops, with the termination guarantee of `for` (docs/language.md,
// "Bounded loops"): a loop is accepted when its trip count follows from one counter:
//   T i = C0;  (or `T i;`, which starts at 0, or `i = C0;`: the counter's last write before the
//              loop, in the same block)
//   while (i OP C1) { ...; i++; ... }         do { ...; i += C2; ... } while (i OP C1);
// with constant C0, C1, C2, OP one of < <= > >= !=, exactly one update of the counter (i++, i--,
// ++i, --i, i += C, i -= C) at the top level of the body, no other assignment to it in the body,
// and no `continue` before the update (it would skip it). The trips are counted like a `for`'s
// (count_trips); lowering makes the same IR loop (lang/lower.cpp).
#include "lang/ir/eval_op.h"
#include "lang/sema_impl.h"

namespace lobe {

namespace {

const Expr& strip(const Expr& x) {
    // (the parser's placeholder for a failed expression is a conversion without an operand)
    return x.kind == ExprKind::Convert && !x.args.empty() ? *x.args[0] : x;
}

bool names_local(const Expr& e, const VarDecl* v) {
    return e.kind == ExprKind::Name && e.ref == RefKind::Local && e.local == v;
}

// `s` assigns to v (anywhere inside it).
bool writes(const Stmt& s, const VarDecl* v) {
    if ((s.kind == StmtKind::Assign || s.kind == StmtKind::IncDec) && s.target) {
        const Expr& t = *s.target;
        const Expr& base = (t.kind == ExprKind::Member || t.kind == ExprKind::Index) ? *t.args[0] : t;
        if (names_local(base, v)) return true;
    }
    for (const auto& d : s.vars)
        if (d->init && writes_through_out_arg(*d->init, v)) return true;
    for (const ExprPtr* x : {&s.value, &s.target})
        if (*x && writes_through_out_arg(**x, v)) return true;
    for (const StmtPtr* c : {&s.then_s, &s.else_s, &s.init, &s.step, &s.loop_body})
        if (*c && writes(**c, v)) return true;
    for (const auto& b : s.body)
        if (writes(*b, v)) return true;
    return false;
}

// A `continue` of this loop inside `s` (not one of a nested loop).
const Stmt* find_continue(const Stmt& s) {
    if (s.kind == StmtKind::Continue) return &s;
    if (s.kind == StmtKind::For || s.kind == StmtKind::ForLights || s.kind == StmtKind::While) return nullptr;
    for (const StmtPtr* c : {&s.then_s, &s.else_s})
        if (*c)
            if (const Stmt* r = find_continue(**c)) return r;
    for (const auto& b : s.body)
        if (const Stmt* r = find_continue(*b)) return r;
    return nullptr;
}

// `i++`, `--i`, `i += C`, `i -= C` with i spelled `name` (before names are resolved).
bool is_update_of(const Stmt& s, std::string_view name) {
    if (!s.target || strip(*s.target).kind != ExprKind::Name || s.target->name != name) return false;
    return s.kind == StmtKind::IncDec ||
           (s.kind == StmtKind::Assign && (s.op == Tok::PlusEq || s.op == Tok::MinusEq));
}

} // namespace

void Sema::check_while(Stmt& s) {
    const char* what = s.is_do_while ? "do-while" : "while";
    const std::vector<StmtPtr>* list = cur_list_;
    const size_t index = cur_index_;
    const bool in_block = list && index < list->size() && (*list)[index].get() == &s;
    const int errors_before = diags_.error_count();
    // the condition sees the scope around the loop (a do-while's body declarations end before it)
    if (check_expr(s.value) != Type::Error && s.value->type != Type::Bool)
        note_vector_condition(diags_.error(s.value->span, "loop condition must be 'bool', found '" +
                                                              std::string(type_name(s.value->type)) + "'"),
                              *s.value);
    auto unbounded = [&](Span at, const std::string& why) {
        Diagnostic& d =
            diags_.error(at, std::string("cannot prove this '") + what + "' loop is bounded: " + why);
        Diagnostics::note(
            d, s.span,
            std::string("lobe accepts 'int i = A; ") +
                (s.is_do_while ? "do { ...; i++; } while (i < B);" : "while (i < B) { ...; i++; }") +
                "' (or <=, >, >=, !=, i--, i += C, i -= C) with constant A, B, C, the update "
                "once at the top level of the body and no 'continue' before it");
    };
    // a value that is not constant only because of an error already reported: no second error
    auto not_constant = [&](const Expr& x, const std::string& why) {
        if (!depends_on_error(x)) unbounded(x.span, why);
    };
    // the counter: the local variable the condition compares with a constant
    const VarDecl* counter = nullptr;
    bool counter_left = false;
    const Expr& cond = *s.value;
    if (diags_.error_count() == errors_before && cond.kind == ExprKind::Binary && cond.args.size() == 2) {
        for (int side = 0; side < 2 && !counter; ++side) {
            const Expr& x = strip(*cond.args[static_cast<size_t>(side)]);
            if (x.kind == ExprKind::Name && x.ref == RefKind::Local && !x.local->is_const &&
                (x.local->type == Type::Int || x.local->type == Type::Float))
                counter = x.local, counter_left = side == 0;
        }
    }
    const Stmt* step = nullptr;
    size_t step_index = 0;
    std::vector<StmtPtr>* body_list = s.loop_body->kind == StmtKind::Block ? &s.loop_body->body : nullptr;
    if (counter) {
        if (body_list) {
            for (size_t k = 0; k < body_list->size() && !step; ++k)
                if (is_update_of(*(*body_list)[k], counter->name))
                    step = (*body_list)[k].get(), step_index = k;
        } else if (is_update_of(*s.loop_body, counter->name)) {
            step = s.loop_body.get();
        }
    }
    // the body, with the counter read-only except in its update
    const Stmt* saved_step = exempt_step_;
    const VarDecl* saved_counter = exempt_counter_;
    exempt_step_ = step;
    exempt_counter_ = counter;
    if (counter) loop_counters_.push_back(counter);
    ++loop_depth_;
    scopes_.emplace_back();
    check_stmt(s.loop_body);
    scopes_.pop_back();
    --loop_depth_;
    if (counter) loop_counters_.pop_back();
    exempt_step_ = saved_step;
    exempt_counter_ = saved_counter;
    if (diags_.error_count() != errors_before) return; // a broken loop says enough

    if (!counter)
        return unbounded(cond.span,
                         "the condition must compare a local int or float counter with a constant");
    auto bound = eval_const(*cond.args[counter_left ? 1 : 0], false);
    if (!bound) return not_constant(*cond.args[counter_left ? 1 : 0], "the bound is not a constant");
    const Op cmp = binary_op(cond.op);
    if (!(cmp == Op::Lt || cmp == Op::Le || cmp == Op::Gt || cmp == Op::Ge || cmp == Op::Ne))
        return unbounded(cond.span, "the condition must compare the counter with <, <=, >, >= or !=");
    if (!step || !names_local(*step->target, counter))
        return unbounded(cond.span, "the body must update '" + counter->name +
                                        "' once at its top level (i++, i--, i += C or i -= C)");
    if (body_list)
        for (size_t k = 0; k < step_index; ++k)
            if (const Stmt* c = find_continue(*(*body_list)[k])) {
                Diagnostic& d =
                    diags_.error(c->span, std::string("cannot prove this '") + what +
                                              "' loop is bounded: this 'continue' skips the update of '" +
                                              counter->name + "'");
                Diagnostics::note(d, step->span, "the update; move it before the 'continue'");
                return;
            }
    Constant inc = counter->type == Type::Int ? Constant::i(1) : Constant::f(1);
    bool negate = step->op == Tok::MinusMinus || step->op == Tok::MinusEq;
    if (step->kind == StmtKind::Assign) {
        auto c = eval_const(*step->value, false);
        if (!c) return not_constant(*step->value, "the step is not a constant");
        inc = *c;
    }
    // the start: the counter's last write before the loop, in the same block
    if (!in_block)
        return unbounded(s.span, "the loop must be in a block that sets '" + counter->name + "' before it");
    std::optional<Constant> start;
    for (size_t k = index; k-- > 0 && !start;) {
        const Stmt& p = *(*list)[k];
        const Expr* init = nullptr;
        if (p.kind == StmtKind::Var)
            for (const auto& v : p.vars)
                if (v.get() == counter) init = v->init.get();
        if (p.kind == StmtKind::Assign && p.op == Tok::Eq && names_local(*p.target, counter))
            init = p.value.get();
        if (!init && writes(p, counter))
            return unbounded(p.span, "'" + counter->name +
                                         "' is changed here, so its value at the loop is not known");
        bool declared_here = false; // without an initializer: locals start at zero
        for (const auto& v : p.vars) declared_here = declared_here || (v.get() == counter && !v->init);
        if (declared_here) {
            start = Constant::zero(counter->type);
            break;
        }
        if (!init) continue;
        start = eval_const(*init, false);
        if (!start) return not_constant(*init, "the counter's value before the loop is not a constant");
    }
    if (!start)
        return unbounded(s.span,
                         "'" + counter->name +
                             "' must be declared or assigned a constant in the same block before the loop");
    CounterLoop c{counter->type, *start, cmp, *bound, counter_left, inc, negate, step->span, cond.span};
    if (!s.is_do_while) {
        count_trips(s, c);
        return;
    }
    // do-while: the body runs once before the first test, which sees the counter after one step
    Constant first = start->type == counter->type
                         ? *start
                         : eval_pure_op(Op::Convert, 0, counter->type, std::span<const Constant>(&*start, 1));
    Constant by = inc.type == counter->type
                      ? inc
                      : eval_pure_op(Op::Convert, 0, counter->type, std::span<const Constant>(&inc, 1));
    Constant ops[2] = {first, by};
    c.start = eval_pure_op(negate ? Op::Sub : Op::Add, 0, counter->type, ops);
    if (count_trips(s, c)) s.trip_count += 1;
}

} // namespace lobe
