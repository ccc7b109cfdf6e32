// Sema for the arguments that a call writes: those of a user function's `out` and `inout` parameters
// (GLSL's copy-out at return, in parameter order) and of the builtins modf and frexp. Such an argument
// is an l-value of exactly the parameter's type (no conversion: overload resolution asks for it), with
// the rules of an assignment's target (check_lvalue). Lowering: lang/lower.cpp, `copy_out`.
#include <algorithm>

#include "lang/sema_impl.h"

namespace lobe {

bool call_copies_out(const Expr& e) {
    if (e.kind != ExprKind::Call) return false;
    if (e.ref == RefKind::Builtin) return builtin(e.index).has_out;
    if (e.ref != RefKind::UserFunc || !e.func) return false;
    for (const FuncArg& a : e.func->args)
        if (copies_out(a.qual)) return true;
    return false;
}

std::vector<ParamQual> call_quals(const Expr& e) {
    if (e.ref == RefKind::Builtin) return builtin_quals(builtin(e.index));
    std::vector<ParamQual> q;
    if (e.ref == RefKind::UserFunc && e.func)
        for (const FuncArg& a : e.func->args) q.push_back(a.qual);
    return q;
}

bool writes_through_out_arg(const Expr& e, const VarDecl* v) {
    if (call_copies_out(e)) {
        const std::vector<ParamQual> quals = call_quals(e);
        for (size_t i = 0; i < e.args.size() && i < quals.size(); ++i) {
            if (!copies_out(quals[i])) continue;
            const Expr& a = *e.args[i];
            const Expr& base = a.kind == ExprKind::Name ? a : *a.args[0];
            if (base.kind == ExprKind::Name && base.ref == RefKind::Local && base.local == v) return true;
        }
    }
    for (const auto& a : e.args)
        if (writes_through_out_arg(*a, v)) return true;
    return false;
}

void Sema::check_out_args(Expr& call, const std::vector<ParamQual>& quals, const FuncDecl* user) {
    // Lowering lowers a function returning a matrix once per column: its out values would be copied
    // back once per column, an inout one's copy read by the next (a matrix argument has a slot per
    // column, as a struct one per leaf).
    const bool writes = std::any_of(quals.begin(), quals.end(), [](ParamQual q) { return copies_out(q); });
    if (writes && user && is_matrix(user->ret)) {
        diags_.error(call.span, "a function with an 'out' or 'inout' parameter cannot return a matrix (yet): "
                                "lowering calls it once per column; pass the matrix back through an 'out' "
                                "parameter");
        return;
    }
    for (size_t i = 0; i < call.args.size(); ++i) {
        if (!copies_out(quals[i])) continue;
        Expr& a = *call.args[i];
        const std::string q(param_qual_name(quals[i]));
        const bool component =
            (a.kind == ExprKind::Member && a.ref == RefKind::Swizzle) || a.kind == ExprKind::Index;
        if (a.kind == ExprKind::Index && is_matrix(a.args[0]->type)) {
            diags_.error(a.span, "a matrix column cannot be passed to an '" + q +
                                     "' parameter (yet): pass the whole matrix, or a vector variable");
            continue;
        }
        const Expr* root = component ? a.args[0].get() : &a;
        while (root->kind == ExprKind::Member && root->args[0]->type == Type::Struct) // s.a, s.inner.b
            root = root->args[0].get();
        if (root->kind != ExprKind::Name) {
            Diagnostic& d = diags_.error(a.span, "argument " + std::to_string(i + 1) + " of '" + call.name +
                                                     "' is passed to an '" + q +
                                                     "' parameter, which writes it: it must be a variable, "
                                                     "a component or a swizzle of one");
            if (user) Diagnostics::note(d, user->args[i].qual_span, "declared '" + q + "' here");
            continue;
        }
        check_lvalue(a, ("write through '" + q + "' to").c_str());
    }
}

} // namespace lobe
