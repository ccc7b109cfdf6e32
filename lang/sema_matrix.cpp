// Type checking of matrices (mat2, mat3, mat4: square, column-major, as in GLSL): constructors,
// operators, compound assignment, the matrix builtins (lang/matrix_builtins.def), and where
// matrices may not go. Lowering turns them into column vectors (lang/lower_matrix.h).
#include <algorithm>

#include "lang/matrix_builtins.h"
#include "lang/sema_impl.h"

namespace lobe {

namespace {
std::string tname(Type t) {
    return std::string(type_name(t));
}
bool is_numeric_scalar(Type t) {
    return t == Type::Float || t == Type::Int;
}

// The type of `a op b` (op one of + - * /) where a or b is a matrix, or Error with the reason.
Type matrix_result(Tok op, Type a, Type b, std::string& why) {
    if (is_matrix(a) && is_matrix(b)) {
        if (a == b) return a;
        why = "matrix operands must have the same size";
        return Type::Error;
    }
    if (is_numeric_scalar(a) || is_numeric_scalar(b)) return is_matrix(a) ? a : b; // spread over the matrix
    Type m = is_matrix(a) ? a : b, v = is_matrix(a) ? b : a;
    if (!is_vector(v)) {
        if (is_any_vector(v)) // matN * ivecN or bvecN (none in GLSL ES): say how to write it
            why = "a matrix multiplies float vectors only: convert the " + tname(v) + " first (" +
                  tname(vec_type(width(v))) + "(v))";
        return Type::Error;
    }
    if (op != Tok::Star && op != Tok::StarEq) {
        why = "a matrix and a vector combine only with '*'";
        return Type::Error;
    }
    if (width(v) != mat_dim(m)) {
        why = "a " + tname(m) + " multiplies a " + tname(vec_type(mat_dim(m))) + " (m * v, v * m)";
        return Type::Error;
    }
    return v;
}
} // namespace

Type Sema::check_matrix_constructor(Expr& e, Type t) {
    const std::string tn(sm_.text(e.name_span));
    if (!is_matrix(t)) {
        for (auto& a : e.args)
            if (is_matrix(a->type)) {
                diags_.error(a->span, "cannot build a '" + tn + "' from a '" + tname(a->type) +
                                          "'; take a column (m[0]) or a component (m[0][1])");
                return Type::Error;
            }
    }
    const int n = mat_dim(t);
    if (e.args.size() == 1 && (is_matrix(e.args[0]->type) || is_numeric_scalar(e.args[0]->type))) {
        coerce(e.args[0], Type::Float); // mat3(1) is mat3(1.0)
        return t;
    }
    int comps = 0;
    for (auto& a : e.args) {
        if (is_matrix(a->type)) {
            diags_.error(a->span, "a matrix argument must be the only argument of constructor '" + tn + "'");
            return Type::Error;
        }
        if (!is_numeric_scalar(a->type) && !is_vector(a->type)) {
            diags_.error(a->span,
                         "constructor '" + tn + "' takes float components, not a '" + tname(a->type) + "'");
            return Type::Error;
        }
        coerce(a, Type::Float);
        comps += width(a->type);
    }
    if (comps != n * n) {
        Diagnostic& d = diags_.error(e.span, "constructor '" + tn + "' needs " + std::to_string(n * n) +
                                                 " components, got " + std::to_string(comps));
        Diagnostics::note(d, e.span,
                          "a " + tn + " is built from " + std::to_string(n) + " columns (vec" +
                              std::to_string(n) + "), " + std::to_string(n * n) +
                              " floats in column-major order, one float (the diagonal) or one matrix");
        return Type::Error;
    }
    return t;
}

Type Sema::check_matrix_binary(ExprPtr& ep, Type a, Type b) {
    Expr& e = *ep;
    std::string why;
    Type r = matrix_result(e.op, a, b, why);
    if (r == Type::Error) {
        Diagnostic& d = diags_.error(e.name_span, "invalid operands to '" + std::string(tok_spelling(e.op)) +
                                                      "': '" + tname(a) + "' and '" + tname(b) + "'");
        if (!why.empty()) Diagnostics::note(d, e.span, why);
        return Type::Error;
    }
    for (auto& x : e.args)
        if (x->type == Type::Int) coerce(x, Type::Float);
    return r;
}

void Sema::check_matrix_compound(Stmt& s, Type lt, Type rt) {
    std::string why;
    Type r = matrix_result(s.op, lt, rt, why);
    if (r != lt) {
        Diagnostic& d =
            diags_.error(s.value->span, "'" + std::string(tok_spelling(s.op)) + "' cannot combine '" +
                                            tname(lt) + "' with '" + tname(rt) + "'");
        if (!why.empty()) Diagnostics::note(d, s.value->span, why);
        return;
    }
    if (rt == Type::Int) coerce(s.value, Type::Float);
}

Type Sema::check_matrix_builtin(Expr& e) {
    const MatBuiltinInfo& b = *find_matrix_builtin(e.name);
    for (auto& a : e.args)
        if (check_expr(a) == Type::Error) return Type::Error;
    if (static_cast<int>(e.args.size()) != b.arity) {
        diags_.error(e.span, "'" + e.name + "' expects " + std::to_string(b.arity) + " argument" +
                                 (b.arity == 1 ? "" : "s") + ", got " + std::to_string(e.args.size()));
        return Type::Error;
    }
    Type t = e.args[0]->type;
    bool ok = b.operands == 'M' ? is_matrix(t) : is_vector(t);
    for (auto& a : e.args) ok = ok && a->type == t;
    if (!ok) {
        std::string call = e.name + "(";
        for (size_t i = 0; i < e.args.size(); ++i) call += (i ? ", " : "") + tname(e.args[i]->type);
        Diagnostic& d = diags_.error(e.span, "no matching overload for '" + call + ")'");
        const char* operand = b.operands == 'M' ? "mat" : "vec";
        std::string sig = std::string(b.result == 'F' ? "float" : "matN") + " " + e.name + "(";
        for (int i = 0; i < b.arity; ++i) sig += std::string(i ? ", " : "") + operand + "N";
        Diagnostics::note(d, e.span, "candidate: " + sig + ") for N = 2, 3, 4 (builtin)");
        return Type::Error;
    }
    e.ref = RefKind::MatrixBuiltin;
    e.index = static_cast<int>(b.id);
    if (b.result == 'F') return Type::Float;
    return b.operands == 'M' ? t : mat_type(width(t));
}

namespace {
// Built from literals, constants and builtin calls only: lowering evaluates it where it is used (a
// const) or at the entry's start (a global variable), and the folder makes it a constant.
bool is_constant_tree(const Expr& e) {
    switch (e.kind) {
    case ExprKind::IntLit:
    case ExprKind::FloatLit:
    case ExprKind::BoolLit: return true;
    case ExprKind::Name: return e.ref == RefKind::Const || e.ref == RefKind::BuiltinConst;
    case ExprKind::Member:
        if (e.ref != RefKind::Swizzle) return false;
        break;
    case ExprKind::Call:
        if (e.ref != RefKind::Constructor && e.ref != RefKind::Builtin && e.ref != RefKind::MatrixBuiltin)
            return false;
        break;
    default: break;
    }
    return std::all_of(e.args.begin(), e.args.end(), [](const ExprPtr& a) { return is_constant_tree(*a); });
}
} // namespace

void Sema::check_matrix_global(ConstDecl& c) {
    if (!c.var.init || check_expr(c.var.init) == Type::Error) return;
    if (c.var.init->type != c.var.type) {
        diags_.error(c.var.init->span, "cannot initialize '" + tname(c.var.type) + " " + c.var.name +
                                           "' with a value of type '" + tname(c.var.init->type) + "'");
        return;
    }
    if (!is_constant_tree(*c.var.init))
        diags_.error(c.var.init->span,
                     "the initializer of '" + c.var.name +
                         "' is not a constant expression (literals, constants and builtins)");
}

// Lowering builds a function that returns a matrix once per column, each run of the body returning
// one column: a body with effects (an assignment to a non-const global) would run them N times.
void Sema::check_matrix_functions() {
    auto check = [&](const FuncDecl& f) {
        if (is_matrix(f.ret) && f.writes_globals)
            diags_.error(f.name_span, "function '" + f.name + "' returns a '" + tname(f.ret) +
                                          "' and assigns a non-const global; lobe does not allow both (yet)");
    };
    for (auto& u : prog_.units) {
        for (auto& f : u.funcs) check(*f);
        for (auto& m : u.materials)
            for (auto& f : m->funcs) check(*f);
    }
}

} // namespace lobe
