// The generator's GLSL features (docs/testing.md, "What is generated"): matrices (constructors,
// products, transpose, determinant, inverse of singular matrices too, columns and components), bvecN
// and ivecN (operators, constructors, conversions, swizzles, the builtins of lang/builtins.def that
// take or give them), helpers with out / inout parameters and their calls, modf / frexp, and
// fixed-size arrays with constant and run-time indices (out of range too: lobe clamps them). Every
// rule keeps the program inside what sema accepts (docs/language.md); difftest fails on a rejection.
#include "lang/testgen/generator_impl.h"

namespace lobe::testgen::detail {

Ty Gen::glsl_type(bool matrices) {
    static const Ty all[] = {Ty::BVec2, Ty::BVec3, Ty::BVec4, Ty::IVec2, Ty::IVec3,
                             Ty::IVec4, Ty::Mat2,  Ty::Mat3,  Ty::Mat4};
    return all[r_.below(matrices ? 9 : 6)];
}

// A call with out arguments may not pass or return a matrix (docs/language.md): such helpers get none.
Ty Gen::helper_type(bool outs, bool ret) {
    if (r_.chance(0.25)) {
        const Ty t = glsl_type(!outs);
        return t == Ty::Mat4 ? Ty::Mat2 : t; // a mat4 helper, inlined per column, grows fast
    }
    return ret ? r_.pick(std::vector<Ty>{Ty::Float, Ty::Vec3, Ty::Vec2, Ty::Int})
               : r_.pick(std::vector<Ty>{Ty::Float, Ty::Vec3, Ty::Vec2, Ty::Float, Ty::Int});
}

Node Gen::glsl_constant(Ty t) {
    if (const int n = ty_mat(t)) {
        if (r_.chance(0.4)) return expr(t, std::string(ty_name(t)) + "($0)", {float_literal()});
        std::string f = std::string(ty_name(t)) + "(";
        std::vector<Node> kids;
        for (int c = 0; c < n; ++c) {
            f += std::string(c ? ", $" : "$") + char('0' + c);
            kids.push_back(constant(vec_of(n)));
        }
        return expr(t, f + ")", kids);
    }
    const Ty s = ty_scalar(t);
    const int n = ty_comps(t);
    if (r_.chance(0.3)) return expr(t, std::string(ty_name(t)) + "($0)", {constant(s)});
    std::string f = std::string(ty_name(t)) + "(";
    std::vector<Node> kids;
    for (int i = 0; i < n; ++i) {
        f += std::string(i ? ", $" : "$") + char('0' + i);
        kids.push_back(constant(s));
    }
    return expr(t, f + ")", kids);
}

Node Gen::parts(Ty scalar, int n, int d, const std::string& head) {
    std::string f = head + "(";
    std::vector<Node> kids;
    for (int left = n; left > 0;) {
        const int slots = 10 - int(kids.size()); // $0..$9: a mat4's 16 components in at most ten parts
        const int least = (left + slots - 1) / slots, most = std::min(left, 4);
        const int part = least + r_.below(most - least + 1);
        f += std::string(kids.empty() ? "$" : ", $") + char('0' + kids.size());
        kids.push_back(gen(ty_vector(scalar, part), d));
        left -= part;
    }
    return expr(ty_vector(scalar, n), f + ")", kids);
}

// At depth 0 (a leaf's index) the run-time index is a global plus a literal, so leaves do not recurse.
Node Gen::index_of(int n, int d) {
    if (r_.chance(0.5)) return expr(Ty::Int, std::to_string(r_.below(n)));
    if (d > 0) return dynamic_index(d);
    static const std::vector<std::string> gs = {"P.x", "P.y", "N.z", "uv.x", "V.y"};
    return expr(Ty::Int, "(int($0) + $1)", {expr(Ty::Float, r_.pick(gs)), int_literal()});
}

std::vector<Var> Gen::arrays(Ty elem) const {
    std::vector<Var> out;
    for (const auto& s : scopes_)
        for (const Var& v : s)
            if (v.len && (elem == Ty::Void || v.type == elem)) out.push_back(v);
    return out;
}

Node Gen::element(const Var& a, int d) {
    return expr(a.type, a.name + "[$0]", {index_of(a.len, d)});
}

Node Gen::gen_mat(Ty t, int d) {
    const int n = ty_mat(t);
    const std::string name = ty_name(t);
    switch (r_.below(11)) {
    case 0: { // from columns
        std::string f = name + "(";
        std::vector<Node> kids;
        for (int c = 0; c < n; ++c) {
            f += std::string(c ? ", $" : "$") + char('0' + c);
            kids.push_back(gen(vec_of(n), d));
        }
        return expr(t, f + ")", kids);
    }
    case 1: return expr(t, name + "($0)", {gen(Ty::Float, d)}); // the diagonal
    case 2: { // another size: its corner, or in the identity
        const int m = 2 + (n - 2 + 1 + r_.below(2)) % 3;
        return expr(t, name + "($0)", {gen(mat_of(m), d)});
    }
    case 3: { // n*n components in column-major order, vectors among them
        Node p = parts(Ty::Float, n * n, std::max(0, d - 1), name);
        p.type = t;
        return p;
    }
    case 4: {
        const char* ops[] = {"*", "+", "-", "/"};
        return expr_then(t, {gen(t, d), gen(t, d)},
                         [&] { return std::string("($0 ") + ops[r_.below(4)] + " $1)"; });
    }
    case 5: {
        const char* forms[] = {"($0 * $1)", "($1 * $0)", "($0 + $1)", "($0 / $1)", "($1 - $0)"};
        return expr_then(t, {gen(t, d), gen(Ty::Float, d)}, [&] { return std::string(forms[r_.below(5)]); });
    }
    case 6:
        return expr_then(t, {gen(t, d)},
                         [&] { return std::string(r_.chance(0.5) ? "(-$0)" : "transpose($0)"); });
    case 7: // inverse, of a singular matrix one time in three: rank one, or zero
        if (r_.chance(0.33))
            return r_.chance(0.7)
                       ? expr(t, "inverse(outerProduct($0, $1))", {gen(vec_of(n), d), gen(vec_of(n), d)})
                       : expr(t, "inverse(" + name + "(0.0))");
        return expr(t, "inverse($0)", {gen(t, n == 4 ? std::min(d, 1) : d)});
    case 8:
        if (r_.chance(0.5)) return expr(t, "matrixCompMult($0, $1)", {gen(t, d), gen(t, d)});
        return expr(t, "outerProduct($0, $1)", {gen(vec_of(n), d), gen(vec_of(n), d)});
    case 9: return r_.chance(0.5) ? ternary(t, d) : call_helper(t, d);
    default: return leaf(t);
    }
}

Node Gen::gen_bivec(Ty t, int d) {
    const Ty s = ty_scalar(t);
    const int n = ty_comps(t);
    const std::string name = ty_name(t);
    switch (r_.below(9)) {
    case 0:
    case 1:
        if (s == Ty::Int) {
            const char* ops[] = {"+", "-", "*", "/", "%"};
            const Ty rhs = r_.chance(0.3) ? Ty::Int : t;
            return expr_then(t, {gen(t, d), gen(rhs, d)},
                             [&] { return std::string("($0 ") + ops[r_.below(5)] + " $1)"; });
        }
        return builtin_call(t, d); // lessThan & co., isnan, isinf, not
    case 2:
        if (s == Ty::Int) return expr(t, "(-$0)", {gen(t, d)});
        return expr(t, "not($0)", {gen(t, d)});
    case 3: { // a conversion from another component type of the same width
        const Ty from = ty_vector(r_.pick(std::vector<Ty>{Ty::Float, Ty::Int, Ty::Bool}), n);
        return expr(t, name + "($0)", {gen(from, d)});
    }
    case 4: {
        if (r_.chance(0.3)) return expr(t, name + "($0)", {gen(s, d)}); // a splat
        Node p = parts(s, n, d, name);
        p.type = t;
        return p;
    }
    case 5: return builtin_call(t, d);
    case 6: { // a swizzle
        const int src = 2 + r_.below(3);
        std::string sw;
        for (int i = 0; i < n; ++i) sw += kSwz[r_.below(src)];
        return expr(t, "$0." + sw, {gen(ty_vector(s, src), d)});
    }
    case 7: return r_.chance(0.5) ? ternary(t, d) : call_helper(t, d);
    default: return leaf(t);
    }
}

Node Gen::glsl_scalar(Ty t, int d) {
    const int k = r_.below(4);
    if (t == Ty::Int && k == 0) {
        if (auto as = arrays(Ty::Void); !as.empty()) return expr(t, r_.pick(as).name + ".length()");
    }
    if (t == Ty::Float && k == 1) return expr(t, "determinant($0)", {gen(mat_of(2 + r_.below(3)), d)});
    if (t == Ty::Float && k == 2) { // m[i][j]
        const int n = 2 + r_.below(3);
        return expr(t, "$0[$1][$2]", {gen(mat_of(n), d), index_of(n, d), index_of(n, d)});
    }
    if (t == Ty::Bool && k == 1) return builtin_call(t, d); // any, all, isnan, isinf
    if (t == Ty::Bool && k == 2) {
        const Ty m = mat_of(2 + r_.below(3));
        return expr_then(t, {gen(m, d), gen(m, d)},
                         [&] { return std::string("($0 ") + (r_.chance(0.5) ? "==" : "!=") + " $1)"; });
    }
    // a component of a bvecN, ivecN or a matrix's column
    const int n = 2 + r_.below(3);
    return expr(t, "$0[$1]", {gen(t == Ty::Float ? vec_of(n) : ty_vector(t, n), d), index_of(n, d)});
}

Node Gen::glsl_vec(Ty t, int d) {
    const int n = ty_width(t);
    const Ty m = mat_of(n);
    switch (r_.below(5)) {
    case 0: return expr(t, "($0 * $1)", {gen(m, d), gen(t, d)});
    case 1: return expr(t, "($0 * $1)", {gen(t, d), gen(m, d)});
    case 2: return expr(t, "$0[$1]", {gen(m, d), index_of(n, d)});
    case 3: return expr(t, std::string(ty_name(t)) + "($0)", {gen(ty_vector(Ty::Int, n), d)});
    default: return expr(t, std::string(ty_name(t)) + "($0)", {gen(ty_vector(Ty::Bool, n), d)});
    }
}

// The target of an out argument: a variable of exactly the type, a vector's component or swizzle
// without repeats, or an array element (not a loop counter, a parameter passed in, a global).
bool Gen::lvalue(Ty t, Node* out) {
    std::vector<Node> options;
    for (const Var& v : vars(t, true)) options.push_back(expr(t, v.name));
    const Ty s = ty_scalar(t);
    const int w = ty_comps(t);
    for (const Var& v : vars(Ty::Void, true)) {
        const int vw = ty_comps(v.type);
        if (ty_mat(v.type) || ty_scalar(v.type) != s || vw < 2 || vw < w || v.type == t) continue;
        if (w == 1) {
            options.push_back(expr(t, v.name + "[$0]", {index_of(vw, 1)}));
        } else {
            std::string comps = std::string(kSwz).substr(0, size_t(vw));
            for (int i = vw - 1; i > 0; --i) std::swap(comps[size_t(i)], comps[size_t(r_.below(i + 1))]);
            options.push_back(expr(t, v.name + "." + comps.substr(0, size_t(w))));
        }
    }
    for (const Var& a : arrays(t))
        if (a.mut) options.push_back(element(a, 1));
    if (options.empty()) return false;
    *out = r_.pick(options);
    return true;
}

Node Gen::array_decl() {
    const Ty t =
        r_.pick(std::vector<Ty>{Ty::Float, Ty::Float, Ty::Vec3, Ty::Vec2, Ty::Vec4, Ty::Int, Ty::Int,
                                Ty::Bool}); // not ivecN or bvecN (sema: arrays of float types, int, bool)
    const int n = r_.chance(0.1) ? 8 : 1 + r_.below(5);
    const std::string name = fresh("arr"), ty = ty_name(t), len = std::to_string(n);
    const bool is_const = r_.chance(0.15);
    Node s;
    std::vector<Var> same;
    for (const Var& a : arrays(t))
        if (a.len == n) same.push_back(a);
    if (!is_const && r_.chance(0.1)) {
        s = stmt(ty + " " + name + "[" + len + "];");
    } else if (!is_const && !same.empty() && r_.chance(0.2)) {
        s = stmt(ty + " " + name + "[" + len + "] = " + r_.pick(same).name + ";");
    } else {
        const int form = r_.below(3); // T a[N] = T[N](...), T[N] a = ..., T a[] = T[](...)
        std::string f = (is_const ? "const " : "") +
                        (form == 1 ? ty + "[" + len + "] " + name
                                   : ty + " " + name + (form == 2 ? "[]" : "[" + len + "]")) +
                        " = " + ty + (form == 2 ? "[]" : "[" + len + "]") + "(";
        std::vector<Node> kids;
        for (int i = 0; i < n; ++i) {
            f += std::string(i ? ", $" : "$") + char('0' + i);
            // an int converts to a float element; a const array's elements are constants
            const Ty et = t == Ty::Float && r_.chance(0.15) ? Ty::Int : t;
            kids.push_back(is_const ? constant(et) : gen(et, 2));
        }
        s = stmt(f + ");", kids);
    }
    scopes_.back().push_back({name, t, !is_const, n});
    return s;
}

bool Gen::out_call(Node* out) {
    std::vector<const Helper*> hs;
    for (const Helper& h : helpers_)
        if (h.has_out()) hs.push_back(&h);
    if (hs.empty()) return false;
    const Helper& h = *hs[size_t(r_.below(int(hs.size())))];
    std::string f = h.name + "(";
    std::vector<Node> kids;
    for (size_t a = 0; a < h.args.size(); ++a) {
        f += std::string(a ? ", $" : "$") + char('0' + a);
        Node arg;
        if (h.dirs[a] && !lvalue(h.args[a], &arg)) return false;
        kids.push_back(h.dirs[a] ? arg : gen(h.args[a], 2));
    }
    f += ")";
    auto targets = vars(h.ret, true);
    const int form = r_.below(3);
    if (form == 0) {
        *out = stmt(f + ";", kids);
    } else if (form == 1 && !targets.empty()) {
        *out = stmt(r_.pick(targets).name + " = " + f + ";", kids);
    } else {
        const std::string name = fresh("v");
        *out = stmt(std::string(ty_name(h.ret)) + " " + name + " = " + f + ";", kids);
        scopes_.back().push_back({name, h.ret, true});
    }
    return true;
}

// `x = modf(e, i);` or `x = frexp(e, n);` (a declaration or an assignment); their out arguments any
// l-value of the type (docs/language.md, "Builtin functions").
Node Gen::modf_frexp() {
    const bool frexp = r_.chance(0.5);
    const Ty t = vec_of(1 + r_.below(4));
    const Ty out_t = frexp ? ty_vector(Ty::Int, ty_width(t)) : t;
    Node target;
    if (!lvalue(out_t, &target)) { // first a local to receive it, for this or a later call
        const std::string name = fresh("v");
        scopes_.back().push_back({name, out_t, true});
        return stmt(std::string(ty_name(out_t)) + " " + name + ";");
    }
    const std::string res = fresh("v");
    Node s = stmt(std::string(ty_name(t)) + " " + res + " = " + (frexp ? "frexp" : "modf") + "($0, $1);",
                  {gen(t, 3), target});
    scopes_.back().push_back({res, t, true});
    return s;
}

bool Gen::glsl_statement(Node* out) {
    switch (r_.below(4)) {
    case 0: *out = array_decl(); return true;
    case 1: {
        auto as = arrays(Ty::Void);
        if (as.empty()) return false;
        const Var a = r_.pick(as);
        return a.mut && glsl_assignment(a, out);
    }
    case 2: return out_call(out);
    default: *out = modf_frexp(); return true;
    }
}

bool Gen::glsl_assignment(const Var& v, Node* out) {
    const Ty s = ty_scalar(v.type);
    if (v.len) { // an element (no swizzle of one: docs/language.md), or the whole array
        if (r_.chance(0.1)) {
            for (const Var& b : arrays(v.type))
                if (b.len == v.len && b.name != v.name) {
                    *out = stmt(v.name + " = " + b.name + ";");
                    return true;
                }
        }
        Node idx = index_of(v.len, 1);
        if ((s == Ty::Int || v.type == Ty::Float) && r_.chance(0.2)) {
            *out = stmt_then({idx}, [&] { return v.name + "[$0]" + (r_.chance(0.5) ? "++;" : "--;"); });
            return true;
        }
        const char* ops[] = {"=", "+=", "-=", "*="};
        const std::string op = s == Ty::Bool ? "=" : ops[r_.below(4)];
        *out = stmt(v.name + "[$0] " + op + " $1;", {idx, gen(v.type, 3)});
        return true;
    }
    if (const int n = ty_mat(v.type)) {
        switch (r_.below(6)) {
        case 0: *out = stmt(v.name + " = $0;", {gen(v.type, 3)}); return true;
        case 1: {
            const char* ops[] = {"*=", "+=", "-=", "/="};
            *out = stmt_then({gen(v.type, 2)}, [&] { return v.name + " " + ops[r_.below(4)] + " $0;"; });
            return true;
        }
        case 2:
            *out = stmt_then({gen(Ty::Float, 2)},
                             [&] { return v.name + (r_.chance(0.5) ? " *= $0;" : " /= $0;"); });
            return true;
        case 3: *out = stmt(v.name + "[$0] = $1;", {index_of(n, 1), gen(vec_of(n), 3)}); return true;
        case 4:
            *out = stmt(v.name + "[$0][$1] = $2;", {index_of(n, 1), index_of(n, 1), gen(Ty::Float, 3)});
            return true;
        default: *out = stmt(v.name + "[$0].yx += $1;", {index_of(n, 1), gen(Ty::Vec2, 3)}); return true;
        }
    }
    if (s == Ty::Float) { // v *= m
        *out = stmt(v.name + " *= $0;", {gen(mat_of(ty_width(v.type)), 2)});
        return true;
    }
    if (ty_comps(v.type) < 2) return false; // int, bool: the ordinary rules
    const int n = ty_comps(v.type);
    const int k = r_.below(4);
    if (k == 0) {
        *out = stmt(v.name + "[$0] = $1;", {index_of(n, 1), gen(s, 3)});
    } else if (k == 1) {
        std::string comps = std::string(kSwz).substr(0, size_t(n));
        for (int i = n - 1; i > 0; --i) std::swap(comps[size_t(i)], comps[size_t(r_.below(i + 1))]);
        const int m = 1 + r_.below(n);
        *out = stmt(v.name + "." + comps.substr(0, size_t(m)) + " = $0;", {gen(ty_vector(s, m), 3)});
    } else if (k == 2 && s == Ty::Int) {
        const char* ops[] = {"+=", "-=", "*=", "/=", "%="};
        *out = stmt_then({gen(r_.chance(0.3) ? Ty::Int : v.type, 3)},
                         [&] { return v.name + " " + ops[r_.below(5)] + " $0;"; });
    } else {
        *out = stmt(v.name + " = $0;", {gen(v.type, 3)});
    }
    return true;
}

} // namespace lobe::testgen::detail
