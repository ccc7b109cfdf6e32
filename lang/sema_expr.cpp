// Type checking of expressions: names, operators, calls (overloads), constructors, swizzles.
#include <algorithm>

#include "lang/matrix_builtins.h"
#include "lang/sema_impl.h"

namespace lobe {

namespace {
struct GlobalInfo {
    const char* name;
    Type type;
    bool surface_only;
};
const GlobalInfo kGlobals[] = {
#define GLOBAL(id, name, type, surface_only, doc) {name, Type::type, surface_only},
#include "lang/globals.def"
};
struct LightFieldInfo {
    const char* name;
    Type type;
};
const LightFieldInfo kLightFields[] = {
#define LIGHT_FIELD(id, name, type, doc) {name, Type::type},
#include "lang/globals.def"
};
struct BuiltinConstInfo {
    const char* name;
    double value;
};
const BuiltinConstInfo kBuiltinConsts[] = {
#define BUILTIN_CONST(id, name, value) {name, value},
#include "lang/globals.def"
};

std::string tname(Type t) {
    return std::string(type_name(t));
}

// True when `message` was already reported inside `f`'s body: an unknown name is reported at its
// first use in a function, not at every use.
bool reported_in(const Diagnostics& diags, const FuncDecl* f, const std::string& message) {
    if (!f || !f->body) return false;
    Span b = f->body->span;
    for (const auto& d : diags.all())
        if (d.severity == Severity::Error && d.message == message && d.span.file == b.file &&
            d.span.begin >= b.begin && d.span.begin <= b.end)
            return true;
    return false;
}

ExprPtr wrap_convert(ExprPtr e, Type to) {
    auto c = std::make_unique<Expr>();
    c->kind = ExprKind::Convert;
    c->span = e->span;
    c->type = to;
    c->args.push_back(std::move(e));
    return c;
}
} // namespace

Op binary_op(Tok t) {
    switch (t) {
    case Tok::Plus: return Op::Add;
    case Tok::Minus: return Op::Sub;
    case Tok::Star: return Op::Mul;
    case Tok::Slash: return Op::Div;
    case Tok::Percent: return Op::Rem;
    case Tok::Less: return Op::Lt;
    case Tok::LessEq: return Op::Le;
    case Tok::Greater: return Op::Gt;
    case Tok::GreaterEq: return Op::Ge;
    case Tok::EqEq: return Op::Eq;
    case Tok::BangEq: return Op::Ne;
    case Tok::AmpAmp: return Op::And;
    case Tok::PipePipe: return Op::Or;
    case Tok::CaretCaret: return Op::Xor;
    case Tok::PlusEq: return Op::Add;
    case Tok::MinusEq: return Op::Sub;
    case Tok::StarEq: return Op::Mul;
    case Tok::SlashEq: return Op::Div;
    case Tok::PercentEq: return Op::Rem;
    default: return Op::Const;
    }
}

bool Sema::coerce(ExprPtr& e, Type to, bool allow_splat) {
    Type from = e->type;
    if (from == to) return true;
    if (implicitly_converts(from, to)) { // int -> float, ivecN -> vecN
        e = wrap_convert(std::move(e), to);
        return true;
    }
    // a scalar operand of a vector operation: int or float for vecN, int for ivecN
    const bool splat_ok = is_vector(to) ? (from == Type::Float || from == Type::Int)
                                        : is_any_vector(to) && from == scalar_of(to);
    if (allow_splat && splat_ok) {
        if (from != scalar_of(to)) e = wrap_convert(std::move(e), scalar_of(to));
        e = wrap_convert(std::move(e), to);
        return true;
    }
    return false;
}

Type Sema::check_expr(ExprPtr& ep) {
    Expr& e = *ep;
    Type t = Type::Error;
    const bool allow_array = allow_array_;
    allow_array_ = false;
    switch (e.kind) {
    case ExprKind::IntLit: t = Type::Int; break;
    case ExprKind::FloatLit: t = Type::Float; break;
    case ExprKind::BoolLit: t = Type::Bool; break;
    case ExprKind::Name: t = check_name(e); break;
    case ExprKind::Unary: t = check_unary(ep); break;
    case ExprKind::Binary: t = check_binary(ep); break;
    case ExprKind::Ternary: t = check_ternary(ep); break;
    case ExprKind::Call: t = check_call(ep); break;
    case ExprKind::Member: t = check_member(e); break;
    case ExprKind::Index: t = check_index(e); break;
    case ExprKind::Convert: t = e.type; break;
    }
    ep->type = t;
    if (e.kind == ExprKind::Name && e.ref == RefKind::Local) ep->array_len = e.local->array_len;
    if (e.kind == ExprKind::Name && (e.ref == RefKind::Const || e.ref == RefKind::GlobalVar))
        ep->array_len = e.konst->var.array_len;        // a file- or material-scope array
    if (t == Type::Struct && e.kind == ExprKind::Name) // which struct (sema_struct.cpp)
        ep->strct = e.ref == RefKind::Local ? e.local->strct
                    : e.ref == RefKind::Arg ? e.func->args[static_cast<size_t>(e.index)].strct
                                            : e.konst->var.strct;
    if (!allow_array && refuse_array_value(*ep)) return ep->type = Type::Error; // sema_array.cpp
    return t;
}

const std::vector<FuncDecl*>* Sema::find_user_funcs(std::string_view name) const {
    for (const FuncLevel* level : {&material_funcs_, &user_funcs_, &stdlib_funcs_}) {
        if (level == &material_funcs_ && !material_) continue;
        auto it = level->funcs.find(name);
        if (it != level->funcs.end()) return &it->second;
    }
    return nullptr;
}

std::vector<std::string> Sema::visible_names() const {
    std::vector<std::string> names;
    for (const auto& s : scopes_)
        for (const auto& [n, v] : s) names.push_back(n);
    if (func_)
        for (const auto& a : func_->args) names.push_back(a.name);
    if (material_)
        for (const auto& p : material_->params) names.push_back(p->name);
    for (const auto* m : {&material_consts_, &user_consts_, &stdlib_consts_})
        for (const auto& [n, c] : *m) names.push_back(n);
    for (const auto& g : kGlobals) names.push_back(g.name);
    for (const auto& c : kBuiltinConsts) names.push_back(c.name);
    return names;
}

std::vector<std::string> Sema::visible_function_names() const {
    std::vector<std::string> names = builtin_names();
    for (const FuncLevel* level : {&material_funcs_, &user_funcs_, &stdlib_funcs_})
        for (const auto& [n, f] : level->funcs) names.push_back(n);
    for (const char* t : {"float", "int", "bool", "vec2", "vec3", "vec4", "color"}) names.push_back(t);
    for (const auto& b : kMatBuiltins) names.emplace_back(b.name);
    return names;
}

Type Sema::check_name(Expr& e) {
    const std::string& n = e.name;
    if (!light_vars_.empty() && n == light_vars_.back()) {
        e.ref = RefKind::LightField;
        e.index = -1; // the light itself: only valid as the base of `.L`, `.color`, `.distance`
        return Type::Void;
    }
    for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
        auto f = it->find(n);
        if (f != it->end()) {
            e.ref = RefKind::Local;
            e.local = f->second;
            return f->second->type;
        }
    }
    if (func_)
        for (size_t i = 0; i < func_->args.size(); ++i)
            if (func_->args[i].name == n) {
                e.ref = RefKind::Arg;
                e.func = func_;
                e.index = static_cast<int>(i);
                return func_->args[i].type;
            }
    if (material_) {
        for (const auto& p : material_->params)
            if (p->name == n) {
                e.ref = RefKind::MaterialParam;
                e.param = p.get();
                return p->type;
            }
    }
    for (auto* m : {&material_consts_, &user_consts_, &stdlib_consts_}) {
        if (m == &material_consts_ && !material_) continue;
        auto it = m->find(n);
        if (it != m->end()) {
            e.ref = it->second->var.is_const ? RefKind::Const : RefKind::GlobalVar;
            e.konst = it->second;
            const_value(*it->second); // evaluate now (any declaration order) so lowering has the value
            return it->second->var.type;
        }
    }
    for (size_t i = 0; i < std::size(kGlobals); ++i)
        if (n == kGlobals[i].name) {
            e.ref = RefKind::Global;
            e.index = static_cast<int>(i);
            if (kGlobals[i].surface_only && func_ && !func_->uses_surface_only)
                func_->uses_surface_only = true, func_->surface_only_span = e.span;
            return kGlobals[i].type;
        }
    for (size_t i = 0; i < std::size(kBuiltinConsts); ++i)
        if (n == kBuiltinConsts[i].name) {
            e.ref = RefKind::BuiltinConst;
            e.index = static_cast<int>(i);
            return Type::Float;
        }
    if (find_user_funcs(n) || !builtin_overloads(n).empty()) {
        diags_.error(e.span, "'" + n + "' is a function; call it with '" + n + "(...)'");
        return Type::Error;
    }
    const std::string message = "unknown name '" + n + "'";
    if (reported_in(diags_, func_, message)) return Type::Error;
    Diagnostic& d = diags_.error(e.span, message);
    std::string best = closest_match(n, visible_names());
    if (!best.empty())
        Diagnostics::note(d, e.span, "did you mean '" + best + "'?");
    else if (n == "L" || n == "light")
        Diagnostics::note(
            d, e.span,
            "light directions exist inside 'for light in lights { ... light.L ... }' or as brdf's arguments");
    return Type::Error;
}

Type Sema::check_unary(ExprPtr& ep) {
    Expr& e = *ep;
    Type t = check_expr(e.args[0]);
    if (t == Type::Error) return t;
    if (e.op == Tok::Bang) {
        if (t != Type::Bool) {
            Diagnostic& d = diags_.error(e.span, "'!' needs a 'bool' operand, found '" + tname(t) + "'");
            if (is_bool_based(t)) Diagnostics::note(d, e.span, "use not(...) for a per-component negation");
            return Type::Error;
        }
        return Type::Bool;
    }
    if (!is_numeric(t) && !is_matrix(t)) {
        diags_.error(e.span, "unary '" + std::string(tok_spelling(e.op)) +
                                 "' needs a numeric operand, found '" + tname(t) + "'");
        return Type::Error;
    }
    return t;
}

Type Sema::check_binary(ExprPtr& ep) {
    Expr& e = *ep;
    Type a = check_expr(e.args[0]);
    Type b = check_expr(e.args[1]);
    if (a == Type::Error || b == Type::Error) return Type::Error;
    const std::string op(tok_spelling(e.op));
    auto mismatch = [&](const std::string& why) {
        Diagnostic& d =
            diags_.error(e.name_span, "invalid operands to '" + op + "': '" + type_text(a, e.args[0]->strct) +
                                          "' and '" + type_text(b, e.args[1]->strct) + "'");
        if (!why.empty()) Diagnostics::note(d, e.span, why);
        return Type::Error;
    };
    // int and ivecN operands (+ - * / %): one ivecN and an int splatted to it, or one type
    auto int_result = [&]() {
        if (width(a) > 1 && width(b) > 1 && a != b)
            return mismatch("vector operands must have the same size");
        const Type result = width(a) > 1 ? a : b;
        coerce(e.args[0], result, true);
        coerce(e.args[1], result, true);
        return result;
    };
    switch (e.op) {
    case Tok::AmpAmp:
    case Tok::PipePipe:
    case Tok::CaretCaret:
        if (a != Type::Bool || b != Type::Bool) return mismatch("logical operators need 'bool' operands");
        return Type::Bool;
    case Tok::Percent:
        if (!is_int_based(a) || !is_int_based(b))
            return mismatch(
                is_float_based(a) || is_float_based(b) ? "use mod(x, y) for floating-point remainders" : "");
        return int_result();
    case Tok::Less:
    case Tok::LessEq:
    case Tok::Greater:
    case Tok::GreaterEq:
        if (!is_scalar(a) || !is_scalar(b) || a == Type::Bool || b == Type::Bool)
            return mismatch(is_vector(a) || is_vector(b)
                                ? "relational operators compare scalars; compare components (v.x < w.x)"
                                : "");
        if (a != b) coerce(e.args[0], Type::Float), coerce(e.args[1], Type::Float);
        return Type::Bool;
    case Tok::EqEq:
    case Tok::BangEq:
        if (a == Type::Struct || b == Type::Struct) // a struct compares with its own type, field by field
            return a == b && e.args[0]->strct == e.args[1]->strct ? Type::Bool : mismatch("");
        if (a != b) {
            if (!(coerce(e.args[0], b) || coerce(e.args[1], a))) return mismatch("");
        }
        return Type::Bool;
    default: break;
    }
    // + - * /
    if (is_matrix(a) || is_matrix(b)) return check_matrix_binary(ep, a, b);
    if (!is_numeric(a) || !is_numeric(b)) return mismatch("");
    if (is_int_based(a) && is_int_based(b)) return int_result();
    // an ivecN operand of float arithmetic converts to vecN, as GLSL's implicit conversions
    for (auto* side : {&e.args[0], &e.args[1]})
        if (is_int_based((*side)->type) && width((*side)->type) > 1)
            coerce(*side, vector_of(Type::Float, width((*side)->type)));
    a = e.args[0]->type;
    b = e.args[1]->type;
    if (is_vector(a) && is_vector(b) && a != b) return mismatch("vector operands must have the same size");
    Type result = is_vector(a) ? a : is_vector(b) ? b : Type::Float;
    coerce(e.args[0], result, true);
    coerce(e.args[1], result, true);
    return result;
}

Type Sema::check_ternary(ExprPtr& ep) {
    Expr& e = *ep;
    Type c = check_expr(e.args[0]);
    Type a = check_expr(e.args[1]);
    Type b = check_expr(e.args[2]);
    if (c == Type::Error || a == Type::Error || b == Type::Error) return Type::Error;
    if (refuse_struct_value(*e.args[1], "a branch of '?:'")) return Type::Error; // sema_struct.cpp
    if (c != Type::Bool) {
        Diagnostic& d =
            diags_.error(e.args[0]->span, "condition of '?:' must be 'bool', found '" + tname(c) + "'");
        note_vector_condition(d, *e.args[0]);
        return Type::Error;
    }
    if (a == b) return a;
    if (coerce(e.args[1], b) || coerce(e.args[2], a)) return e.args[1]->type;
    Diagnostic& d = diags_.error(e.span, "the branches of '?:' have different types: '" + tname(a) +
                                             "' and '" + tname(b) + "'");
    Diagnostics::note(d, e.args[2]->span, "convert one branch explicitly");
    return Type::Error;
}

Type Sema::check_constructor(Expr& e, Type t) {
    e.ref = RefKind::Constructor;
    const std::string tn(sm_.text(e.name_span));
    if (t == Type::Void) {
        diags_.error(e.name_span, "cannot construct a value of type 'void'");
        return Type::Error;
    }
    for (auto& a : e.args)
        if (check_expr(a) == Type::Error) return Type::Error;
    if (e.args.empty()) {
        diags_.error(e.span, "constructor '" + tn + "' needs at least one argument");
        return Type::Error;
    }
    if (is_matrix(t) || std::any_of(e.args.begin(), e.args.end(), [](auto& a) { return is_matrix(a->type); }))
        return check_matrix_constructor(e, t);
    if (is_scalar(t)) {
        if (e.args.size() != 1 || (!is_scalar(e.args[0]->type) && !is_any_vector(e.args[0]->type))) {
            diags_.error(e.span, "constructor '" + tn + "' takes exactly one scalar argument");
            return Type::Error;
        }
        if (is_any_vector(e.args[0]->type)) {
            diags_.error(e.args[0]->span, "cannot convert '" + tname(e.args[0]->type) + "' to '" + tn +
                                              "'; take a component (v.x)");
            return Type::Error;
        }
        return t;
    }
    // vectors: one scalar (splat), one vector of at least the width (truncation), or exactly width components
    if (e.args.size() == 1 && is_scalar(e.args[0]->type)) return t;
    // (components of another scalar type convert: ivec3(v) truncates, bvec3(v) is v != 0, vec3(b) 0 or 1)
    if (e.args.size() == 1 && is_any_vector(e.args[0]->type) && width(e.args[0]->type) >= width(t)) return t;
    int comps = 0;
    for (auto& a : e.args) {
        if (a->type == Type::Void) {
            diags_.error(a->span, "a void value cannot be a constructor argument");
            return Type::Error;
        }
        comps += width(a->type);
    }
    if (comps != width(t)) {
        diags_.error(e.span, "constructor '" + tn + "' needs " + std::to_string(width(t)) +
                                 " components, got " + std::to_string(comps));
        return Type::Error;
    }
    return t;
}

Type Sema::check_call(ExprPtr& ep) {
    Expr& e = *ep;
    if (e.array_ctor) return check_array_ctor(e); // sema_array.cpp
    if (e.strct && e.ref != RefKind::UserFunc) return check_struct_ctor(e); // S(...): sema_struct.cpp
    if (auto t = parse_type_name(e.name)) return check_constructor(e, *t);
    if (!find_user_funcs(e.name) && find_matrix_builtin(e.name)) return check_matrix_builtin(e);
    for (auto& a : e.args)
        if (check_expr(a) == Type::Error) return Type::Error;
    std::vector<Type> got;
    for (auto& a : e.args) got.push_back(a->type);

    struct Cand {
        std::vector<Type> args;
        Type ret;
        FuncDecl* user;
        const BuiltinOverload* builtin;
        Span decl;
        std::vector<ParamQual> quals;
        std::vector<const StructDecl*> structs; // a struct argument's (a struct matches itself only)
    };
    std::vector<Cand> cands;
    if (const auto* user = find_user_funcs(e.name)) {
        for (FuncDecl* f : *user) {
            Cand c{{}, f->ret, f, nullptr, f->name_span, {}, {}};
            for (const auto& a : f->args)
                c.args.push_back(a.type), c.quals.push_back(a.qual), c.structs.push_back(a.strct);
            cands.push_back(std::move(c));
        }
    } else {
        for (const BuiltinOverload* b : builtin_overloads(e.name))
            cands.push_back({b->args, b->ret, nullptr, b, {}, builtin_quals(*b), {}});
    }
    if (cands.empty()) {
        const std::string message = "unknown function '" + e.name + "'";
        if (reported_in(diags_, func_, message)) return Type::Error;
        Diagnostic& d = diags_.error(e.name_span, message);
        std::string best = closest_match(e.name, visible_function_names());
        if (!best.empty()) Diagnostics::note(d, e.name_span, "did you mean '" + best + "'?");
        return Type::Error;
    }
    // cost: 0 per exact argument, 1 per int -> float conversion (none for an out / inout argument)
    int best_cost = 1 << 30, best_count = 0;
    const Cand* best = nullptr;
    for (const auto& c : cands) {
        if (c.args.size() != got.size()) continue;
        int cost = 0;
        for (size_t i = 0; i < got.size() && cost < (1 << 30); ++i)
            cost += got[i] == c.args[i] && e.args[i]->strct == (c.user ? c.structs[i] : nullptr) ? 0
                    : got[i] == Type::Struct || c.args[i] == Type::Struct                        ? (1 << 30)
                    : !copies_out(c.quals[i]) && implicitly_converts(got[i], c.args[i])          ? 1
                                                                                                 : (1 << 30);
        if (cost < best_cost)
            best_cost = cost, best = &c, best_count = 1;
        else if (cost == best_cost)
            ++best_count;
    }
    std::string call = e.name + "(";
    for (size_t i = 0; i < got.size(); ++i) call += (i ? ", " : "") + tname(got[i]);
    call += ")";
    if (!best || best_cost >= (1 << 30)) {
        bool arity_known = std::all_of(cands.begin(), cands.end(),
                                       [&](const Cand& c) { return c.args.size() == cands[0].args.size(); });
        Diagnostic* d;
        if (arity_known && cands[0].args.size() != got.size())
            d = &diags_.error(e.span, "'" + e.name + "' expects " + std::to_string(cands[0].args.size()) +
                                          " argument" + (cands[0].args.size() == 1 ? "" : "s") + ", got " +
                                          std::to_string(got.size()));
        else
            d = &diags_.error(e.span, "no matching overload for '" + call + "'");
        // for a builtin with the wrong argument count the message says it all; user candidates point
        // at their definitions
        bool arity_only = arity_known && cands[0].args.size() != got.size();
        int shown = 0;
        for (const auto& c : cands) {
            if (arity_only && !c.user) continue;
            if (shown++ == 6) break;
            Diagnostics::note(*d, c.decl,
                              "candidate: " + signature_text(e.name, c.ret, c.args, c.quals) +
                                  (c.user ? "" : " (builtin)"));
        }
        std::vector<std::pair<Type, std::vector<Type>>> sigs;
        for (const auto& c : cands) sigs.push_back({c.ret, c.args});
        note_vector_overload(*d, e.span, e.name, got, sigs);
        return Type::Error;
    }
    if (best_count > 1) {
        Diagnostic& d = diags_.error(e.span, "call to '" + call + "' is ambiguous");
        for (const auto& c : cands)
            if (c.args.size() == got.size())
                Diagnostics::note(d, c.decl,
                                  "candidate: " + signature_text(e.name, c.ret, c.args, c.quals) +
                                      (c.user ? "" : " (builtin)"));
        return Type::Error;
    }
    for (size_t i = 0; i < e.args.size(); ++i)
        if (!copies_out(best->quals[i])) coerce(e.args[i], best->args[i]);
    check_out_args(e, best->quals, best->user); // sema_out_params.cpp
    if (best->user) {
        e.ref = RefKind::UserFunc;
        e.func = best->user;
        e.strct = best->user->ret_strct;
        if (func_ &&
            std::find(func_->callees.begin(), func_->callees.end(), best->user) == func_->callees.end())
            func_->callees.push_back(best->user);
    } else {
        e.ref = RefKind::Builtin;
        e.index = builtin_index(best->builtin);
    }
    return best->ret;
}

Type Sema::check_member(Expr& e) {
    Expr& base = *e.args[0];
    if (base.kind == ExprKind::Name && !light_vars_.empty() && base.name == light_vars_.back()) {
        base.ref = RefKind::LightField;
        base.type = Type::Void;
        for (size_t i = 0; i < std::size(kLightFields); ++i)
            if (e.name == kLightFields[i].name) {
                e.ref = RefKind::LightField;
                e.index = static_cast<int>(i);
                return kLightFields[i].type;
            }
        std::vector<std::string> names;
        for (const auto& f : kLightFields) names.push_back(f.name);
        Diagnostic& d = diags_.error(e.name_span, "a light has no field '" + e.name + "'");
        std::string best = closest_match(e.name, names);
        Diagnostics::note(d, e.name_span,
                          best.empty() ? "the fields are L, color and distance"
                                       : "did you mean '" + best + "'?");
        return Type::Error;
    }
    if (base.kind == ExprKind::Name && light_vars_.empty() && base.name == "light") {
        Diagnostic& d = diags_.error(e.span, "'light." + e.name +
                                                 "' is only available inside 'for light in lights { ... }'");
        bool brdf_form = false;
        if (material_)
            for (const auto& f : material_->funcs) brdf_form |= f->name == "brdf";
        if (brdf_form)
            Diagnostics::note(d, e.span,
                              "in the brdf form the renderer owns the lights: the light direction is brdf's "
                              "first argument");
        else
            Diagnostics::note(d, e.span,
                              "loop over the lights with 'for light in lights { ... light.L ... }'");
        return Type::Error;
    }
    Type t = check_array_value(e.args[0]);
    if (t == Type::Struct) return check_struct_member(e); // sema_struct.cpp
    if (t != Type::Error && e.name == "length()") { // `a.length()`, `v.length()`: a constant int
        if (!e.args[0]->array_len && !is_vector(t)) {
            diags_.error(e.name_span, "'.length()' applies to arrays and vectors, not '" + tname(t) + "'");
            return Type::Error;
        }
        e.index = e.args[0]->array_len ? e.args[0]->array_len : width(t);
        return Type::Int;
    }
    if (t != Type::Error && refuse_array_value(*e.args[0])) return Type::Error;
    if (t == Type::Error) return t;
    if (!is_any_vector(t)) {
        diags_.error(e.name_span, "'" + tname(t) + "' has no components; swizzles apply to vectors");
        return Type::Error;
    }
    static const char* sets[] = {"xyzw", "rgba", "stpq"};
    if (e.name.size() > 4) {
        diags_.error(e.name_span, "swizzle '" + e.name + "' has more than 4 components");
        return Type::Error;
    }
    int comps[4];
    int set = -1;
    for (size_t k = 0; k < e.name.size(); ++k) {
        int found = -1, fs = -1;
        for (int s = 0; s < 3 && found < 0; ++s)
            for (int c = 0; c < 4; ++c)
                if (sets[s][c] == e.name[k]) found = c, fs = s;
        if (found < 0) {
            diags_.error(e.name_span, "invalid swizzle '" + e.name + "': '" + std::string(1, e.name[k]) +
                                          "' is not a component name (xyzw, rgba or stpq)");
            return Type::Error;
        }
        if (set >= 0 && fs != set) {
            diags_.error(e.name_span, "invalid swizzle '" + e.name + "': it mixes component sets");
            return Type::Error;
        }
        set = fs;
        if (found >= width(t)) {
            std::string have;
            for (int c = 0; c < width(t); ++c)
                have += std::string(c ? (c + 1 == width(t) ? " and " : ", ") : "") + "'" + sets[fs][c] + "'";
            diags_.error(e.name_span, "swizzle '" + e.name + "' reads component '" +
                                          std::string(1, e.name[k]) + "', but a '" + tname(t) +
                                          "' has only " + have);
            return Type::Error;
        }
        comps[k] = found;
    }
    e.ref = RefKind::Swizzle;
    e.index = make_swizzle(comps, static_cast<int>(e.name.size()));
    return vector_of(scalar_of(t), static_cast<int>(e.name.size()));
}

Type Sema::check_index(Expr& e) {
    Type t = check_array_value(e.args[0]);
    Type it = check_expr(e.args[1]);
    if (t == Type::Error || it == Type::Error) return Type::Error;
    if (e.args[0]->array_len) return check_array_index(e);
    if (!is_any_vector(t) && !is_matrix(t)) {
        diags_.error(e.args[0]->span, "cannot index a value of type '" + tname(t) + "'");
        return Type::Error;
    }
    if (it != Type::Int) {
        diags_.error(e.args[1]->span, "index must be an 'int', found '" + tname(it) + "'");
        return Type::Error;
    }
    if (auto c = eval_const(*e.args[1], false)) {
        long long i = static_cast<long long>(c->v[0]);
        const int n = is_matrix(t) ? mat_dim(t) : width(t);
        if (i < 0 || i >= n) {
            diags_.error(e.args[1]->span, "index " + std::to_string(i) + " is out of range for '" + tname(t) +
                                              "' (0.." + std::to_string(n - 1) + ")");
            return Type::Error;
        }
    }
    return is_matrix(t) ? vec_type(mat_dim(t)) : scalar_of(t); // a matrix's column, a vector's component
}

} // namespace lobe
