// Sema for fixed-size arrays (docs/language.md, "Arrays"): `T name[N]` / `T[N] name` locals (const
// ones too), the constructor `T[N](...)` / `T[](...)`, `a[i]` (a constant index out of range is an
// error; a dynamic one is clamped to [0, N-1] by lowering), `a.length()` and whole-array assignment
// and initialisation. An array-valued expression (array_len > 0, `type` its element type) is
// accepted only where check_expr is told to (allow_array_): as the base of an index or of
// `.length()`, as an assignment's target or value, as an array variable's initialiser. N is a
// constant int expression in [1, kMaxArrayLength] (docs/limits.md). Lowering: one IR variable per
// element (lang/lower.cpp).
#include "lang/sema_impl.h"

namespace lobe {

namespace {
std::string tname(Type t) {
    return std::string(type_name(t));
}
std::string array_text(Type t, int n) {
    return std::string(type_name(t)) + "[" + std::to_string(n) + "]";
}
} // namespace

int Sema::array_length(ExprPtr& size) {
    if (check_expr(size) == Type::Error) return 0;
    const auto c = size->type == Type::Int ? eval_const(*size, false) : std::nullopt;
    if (!c) {
        diags_.error(size->span, "an array size must be a constant 'int' expression");
        return 0;
    }
    const long long n = static_cast<long long>(c->v[0]);
    if (n < 1 || n > kMaxArrayLength) {
        diags_.error(size->span, "array size " + std::to_string(n) +
                                     " is out of range: lobe arrays have 1 to " +
                                     std::to_string(kMaxArrayLength) + " elements (docs/limits.md)");
        return 0;
    }
    return static_cast<int>(n);
}

Type Sema::check_array_value(ExprPtr& e) {
    allow_array_ = true;
    return check_expr(e);
}

void Sema::check_array_var(VarDecl& v) {
    const bool from_init = v.array_size->kind == ExprKind::IntLit && v.array_size->ival == kSizeFromInit;
    if (from_init && !v.init) {
        diags_.error(v.array_size->span, "an array declared '[]' takes its size from an initializer");
        v.type = Type::Error;
        return;
    }
    const bool init_ok = v.init && check_array_value(v.init) != Type::Error;
    v.array_len = from_init ? (init_ok ? v.init->array_len : 0) : array_length(v.array_size);
    if (!v.array_len) {
        if (from_init && init_ok)
            diags_.error(v.init->span, "'" + v.name + "[]' needs an array initializer, found '" +
                                           tname(v.init->type) + "'");
        v.type = Type::Error; // reported: the name stays declared, its uses quiet
        return;
    }
    if (!is_scalar(v.type) && !is_vector(v.type)) {
        diags_.error(v.type_span, "arrays hold scalars or vectors, not '" + tname(v.type) + "'");
        v.type = Type::Error;
        return;
    }
    if (!v.init) {
        if (v.is_const) diags_.error(v.name_span, "constant array '" + v.name + "' needs an initializer");
        return;
    }
    if (!init_ok) return;
    if (v.init->array_len != v.array_len || v.init->type != v.type) {
        const std::string got =
            v.init->array_len ? array_text(v.init->type, v.init->array_len) : tname(v.init->type);
        diags_.error(v.init->span, "cannot initialize '" + array_text(v.type, v.array_len) + " " + v.name +
                                       "' with a value of type '" + got + "'");
        return;
    }
    if (v.is_const && v.init->kind == ExprKind::Call)
        for (const auto& a : v.init->args)
            if (!eval_const(*a, false)) {
                diags_.error(a->span,
                             "the initializer of const '" + v.name + "' is not a constant expression");
                return;
            }
}

Type Sema::check_array_ctor(Expr& e) {
    e.ref = RefKind::Constructor;
    const auto t = parse_type_name(e.name);
    int n = static_cast<int>(e.args.size());
    if (e.array_size) {
        n = array_length(e.array_size);
        if (!n) return Type::Error;
    }
    if (!t || (!is_scalar(*t) && !is_vector(*t))) {
        diags_.error(e.name_span, "arrays hold scalars or vectors, not '" + e.name + "'");
        return Type::Error;
    }
    if (static_cast<int>(e.args.size()) != n || n == 0 || n > kMaxArrayLength) {
        diags_.error(e.span, "the constructor of '" + array_text(*t, n) + "' needs " + std::to_string(n) +
                                 " argument" + (n == 1 ? "" : "s") + ", got " +
                                 std::to_string(e.args.size()));
        return Type::Error;
    }
    for (auto& a : e.args) {
        if (check_expr(a) == Type::Error) return Type::Error;
        if (!coerce(a, *t)) {
            diags_.error(a->span, "cannot convert '" + tname(a->type) + "' to the element type '" +
                                      std::string(type_name(*t)) + "' of '" + array_text(*t, n) + "'");
            return Type::Error;
        }
    }
    e.array_len = n;
    return *t;
}

Type Sema::check_array_index(Expr& e) {
    const Expr& base = *e.args[0];
    if (e.args[1]->type != Type::Int) {
        diags_.error(e.args[1]->span, "index must be an 'int', found '" + tname(e.args[1]->type) + "'");
        return Type::Error;
    }
    if (auto c = eval_const(*e.args[1], false)) {
        const long long i = static_cast<long long>(c->v[0]);
        if (i < 0 || i >= base.array_len) {
            diags_.error(e.args[1]->span, "index " + std::to_string(i) + " is out of range for '" +
                                              array_text(base.type, base.array_len) + "' (0.." +
                                              std::to_string(base.array_len - 1) + ")");
            return Type::Error;
        }
    }
    return base.type;
}

void Sema::check_array_assign(Stmt& s) {
    const Expr& t = *s.target;
    if (s.op != Tok::Eq) {
        diags_.error(s.span, "'" + std::string(tok_spelling(s.op)) +
                                 "' does not apply to a whole array; assign its elements");
        return;
    }
    if (check_array_value(s.value) == Type::Error || !check_lvalue(*s.target, "assign to")) return;
    if (s.value->array_len != t.array_len || s.value->type != t.type)
        diags_.error(s.value->span, "cannot assign a value of type '" +
                                        (s.value->array_len ? array_text(s.value->type, s.value->array_len)
                                                            : tname(s.value->type)) +
                                        "' to '" + std::string(sm_.text(t.span)) + "' of type '" +
                                        array_text(t.type, t.array_len) + "'");
}

// A global array: its initializer a constructor of constants (none: zeros), as any global's.
void Sema::check_global_array(ConstDecl& c) {
    VarDecl& v = c.var;
    if (v.init && v.init->kind != ExprKind::Call) {
        diags_.error(v.init->span, "the initializer of the global array '" + v.name +
                                       "' is an array constructor ('" + std::string(type_name(v.type)) +
                                       "[](...)') of constants");
        v.type = Type::Error;
        return;
    }
    check_array_var(v);
    if (v.is_const || !v.init || v.type == Type::Error || v.init->type == Type::Error) return;
    for (const auto& a : v.init->args) // a non-const global's initializer is constant too
        if (!eval_const(*a, false)) {
            diags_.error(a->span,
                         "the initializer of global array '" + v.name + "' is not a constant expression");
            return;
        }
}

const Expr* Sema::array_constant_init(const Expr& a) {
    if (a.kind == ExprKind::Name && a.ref == RefKind::Const && a.konst->var.init &&
        a.konst->var.init->kind == ExprKind::Call)
        return a.konst->var.init.get(); // a const global array's constructor
    if (a.kind != ExprKind::Name || a.ref != RefKind::Local || !a.local->is_const || !a.local->init)
        return nullptr;
    const Expr& init = *a.local->init;
    if (init.kind == ExprKind::Call) return &init;
    return array_constant_init(init); // `const float b[2] = a;` with a const too
}

bool Sema::refuse_array_value(Expr& e) {
    if (e.array_len == 0 || e.type == Type::Error) return false;
    diags_.error(e.span, "'" + std::string(sm_.text(e.span)) + "' is an array ('" +
                             array_text(e.type, e.array_len) +
                             "'): lobe uses arrays only indexed, with .length(), assigned whole or as an "
                             "initializer");
    return true;
}

} // namespace lobe
