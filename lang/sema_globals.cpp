// Sema for non-const globals: which functions write them (directly or through a call), the warning
// for a call statement whose callee has no effect, and the operands lobe evaluates unconditionally
// (`?:` branches, the right side of `&&` / `||`), where a call that writes a global or an out argument
// would run although GLSL skips it.
#include <functional>

#include "lang/sema_impl.h"

namespace lobe {

namespace {

const Expr* writing_call(const Expr& e) {
    if (e.kind == ExprKind::Call && e.ref == RefKind::UserFunc && e.func && e.func->writes_globals) return &e;
    if (call_copies_out(e)) return &e;
    for (const auto& a : e.args)
        if (const Expr* r = writing_call(*a)) return r;
    return nullptr;
}

void check_operands(const Expr& e, Diagnostics& diags) {
    auto refuse = [&](const Expr& operand, const char* op) {
        if (const Expr* c = writing_call(operand))
            diags.error(c->span, "'" + c->name + "' writes " +
                                     (call_copies_out(*c) ? "an out argument" : "a global variable") +
                                     ", and lobe evaluates this operand of '" + op +
                                     "' even when GLSL would skip it: call it in an 'if' statement instead");
    };
    if (e.kind == ExprKind::Ternary) refuse(*e.args[1], "?:"), refuse(*e.args[2], "?:");
    if (e.kind == ExprKind::Binary && (e.op == Tok::AmpAmp || e.op == Tok::PipePipe))
        refuse(*e.args[1], e.op == Tok::AmpAmp ? "&&" : "||");
    for (const auto& a : e.args) check_operands(*a, diags);
}

void walk_exprs(const Stmt& s, const std::function<void(const Expr&)>& f) {
    for (const auto& b : s.body)
        if (b) walk_exprs(*b, f);
    for (const auto& v : s.vars)
        if (v->init) f(*v->init);
    if (s.target) f(*s.target);
    if (s.value) f(*s.value);
    for (const StmtPtr* c : {&s.then_s, &s.else_s, &s.init, &s.step, &s.loop_body})
        if (*c) walk_exprs(**c, f);
}

} // namespace

void Sema::check_global_writes() {
    std::vector<FuncDecl*> all;
    for (auto& u : prog_.units) {
        for (auto& f : u.funcs) all.push_back(f.get());
        for (auto& m : u.materials)
            for (auto& f : m->funcs) all.push_back(f.get());
    }
    for (bool changed = true; changed;) { // through the call graph (recursion is reported elsewhere)
        changed = false;
        for (FuncDecl* f : all)
            for (const FuncDecl* g : f->callees)
                if (g->writes_globals && !f->writes_globals) f->writes_globals = changed = true;
    }
    for (const Stmt* s : call_stmts_)
        if (!writing_call(*s->value))
            diags_.warning(s->value->span,
                           "expression result unused (lobe expressions have no side effects)");
    for (FuncDecl* f : all)
        if (f->body) walk_exprs(*f->body, [&](const Expr& e) { check_operands(e, diags_); });
}

} // namespace lobe
