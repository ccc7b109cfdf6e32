// The generator's state and its rules (lang/testgen/generator.h): one class, its members split by job:
// this header (declarations, statements, the expressions of bool, int, float and vecN), and
// generator_glsl.cpp (the GLSL features: matrices, bvecN / ivecN, out / inout parameters, modf / frexp,
// fixed-size arrays; their frequencies are docs/testing.md's table).
#pragma once
#include "lang/testgen/builtin_table.h"
#include "lang/testgen/generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lobe::testgen::detail {

struct Var {
    std::string name;
    Ty type; // an array's element type
    bool mut;
    int len = 0; // an array's length; 0: not an array
};

struct Helper {
    std::string name;
    Ty ret;
    std::vector<Ty> args;
    std::vector<int> dirs = {}; // per parameter: 0 in, 1 out, 2 inout
    bool has_out() const {
        return std::any_of(dirs.begin(), dirs.end(), [](int d) { return d != 0; });
    }
};

inline constexpr const char* kSwz = "xyzw";

class Gen {
  public:
    Gen(uint64_t seed, const GenOptions& o) : r_(seed), o_(o) {}

    Node material() {
        std::vector<Node> members;
        scopes_.push_back({});
        const Ty param_types[] = {Ty::Float, Ty::Vec3, Ty::Int, Ty::Bool, Ty::Vec2};
        const int nparams = r_.below(4);
        for (int k = 0; k < nparams; ++k) {
            const Ty t = param_types[r_.below(5)];
            const std::string name = "p" + std::to_string(k);
            members.push_back(
                stmt("param " + std::string(ty_name(t)) + " " + name + " = $0;", {constant(t)}));
            scopes_.back().push_back({name, t, false});
        }
        const int nhelpers = r_.below(o_.max_helpers + 1);
        for (int k = 0; k < nhelpers; ++k) members.push_back(helper(k));
        in_entry_ = true;
        ret_ = Ty::Vec3;
        Node body = function_body();
        members.push_back(stmt("color surface() $0", {body}, false));
        Node root = stmt("material g $0", {block(members)}, false);
        return root;
    }

  private:
    // A node whose text draws too (an operator, a form): its kids are drawn first, then `text` is
    // called. Written as one call, `expr(t, ops[r_.below(4)] ..., {gen(...), gen(...)})`, the order of
    // the draws would be the compiler's (C++ leaves the order of arguments open): g++ and clang gave a
    // seed different programs. This is the order g++ used, so its programs stayed the same.
    template <class Text> Node expr_then(Ty t, std::vector<Node> kids, Text text) {
        std::string fmt = text();
        return expr(t, std::move(fmt), std::move(kids));
    }
    template <class Text> Node stmt_then(std::vector<Node> kids, Text text) {
        std::string fmt = text();
        return stmt(std::move(fmt), std::move(kids));
    }

    Rng r_;
    GenOptions o_;
    std::vector<std::vector<Var>> scopes_;
    std::vector<Helper> helpers_;
    int next_ = 0, loop_depth_ = 0, nesting_ = 0, max_loop_depth_ = 2;
    bool in_light_ = false, in_entry_ = false, had_light_loop_ = false;
    Ty ret_ = Ty::Vec3;

    std::string fresh(const char* prefix) { return prefix + std::to_string(next_++); }

    Node helper(int k) {
        const bool outs = r_.chance(kOutParamHelpers);
        Helper h{"h" + std::to_string(k), helper_type(outs, true), {}};
        const int nargs = 1 + r_.below(3);
        std::string sig = std::string(ty_name(h.ret)) + " " + h.name + "(";
        scopes_.push_back({});
        for (int a = 0; a < nargs; ++a) {
            const Ty t = helper_type(outs, false);
            // the last parameter of such a helper is out or inout, the one before it sometimes too
            const bool dir = outs && (a == nargs - 1 || r_.chance(0.3));
            const int d = dir ? 1 + r_.below(2) : 0;
            h.args.push_back(t);
            h.dirs.push_back(d);
            const std::string name = "a" + std::to_string(a);
            sig += std::string(a ? ", " : "") +
                   (d == 1   ? "out "
                    : d == 2 ? "inout "
                             : "") +
                   ty_name(t) + " " + name;
            scopes_.back().push_back({name, t, d != 0});
        }
        ret_ = h.ret;
        max_loop_depth_ = 1; // one loop level: a call inside nested and light loops multiplies its trips
        Node body = function_body();
        max_loop_depth_ = 2;
        scopes_.pop_back();
        helpers_.push_back(h);
        return stmt(sig + ") $0", {body}, true);
    }

    Node function_body() {
        scopes_.push_back({});
        std::vector<Node> stmts;
        const int n = 1 + r_.below(o_.max_stmts);
        for (int k = 0; k < n; ++k) stmts.push_back(statement());
        stmts.push_back(stmt("return $0;", {gen(ret_, o_.max_expr_depth)}, false));
        scopes_.pop_back();
        return block(stmts);
    }

    Node sub_block(int max_stmts) {
        scopes_.push_back({});
        ++nesting_;
        std::vector<Node> stmts;
        const int n = r_.below(max_stmts + 1);
        for (int k = 0; k < n; ++k) stmts.push_back(statement());
        --nesting_;
        scopes_.pop_back();
        return block(stmts);
    }

    std::vector<Var> vars(Ty t, bool mut_only) const {
        std::vector<Var> out;
        for (const auto& s : scopes_)
            for (const Var& v : s)
                if (!v.len && (t == Ty::Void || v.type == t) && (!mut_only || v.mut)) out.push_back(v);
        return out;
    }

    Node statement() {
        const bool deep = nesting_ >= o_.max_nesting;
        for (;;) {
            switch (r_.below(14)) {
            case 0:
            case 1:
            case 2: { // a local
                const Ty t = any_value_type();
                const std::string name = fresh("v");
                Node s = r_.chance(0.1) ? stmt(std::string(ty_name(t)) + " " + name + ";")
                                        : stmt(std::string(ty_name(t)) + " " + name + " = $0;",
                                               {gen(t, o_.max_expr_depth)});
                scopes_.back().push_back({name, t, true});
                return s;
            }
            case 3:
            case 4: { // an assignment
                auto vs = vars(Ty::Void, true);
                if (vs.empty()) continue;
                const Var v = r_.pick(vs);
                return assignment(v);
            }
            case 5:
            case 6:
                if (deep) continue;
                return if_statement();
            case 7:
                if (deep || loop_depth_ >= max_loop_depth_) continue;
                return r_.chance(0.3) ? while_loop() : for_loop();
            case 8:
                if (!in_entry_ || in_light_ || loop_depth_ > 0 || had_light_loop_ || deep) continue;
                return light_loop();
            case 9:
                if (loop_depth_ == 0 || in_light_loop_only()) continue;
                return stmt_then({gen(Ty::Bool, 2)}, [&] {
                    return std::string("if ($0) ") + (r_.chance(0.5) ? "break;" : "continue;");
                });
            case 10:
                if (!r_.chance(0.3)) continue;
                return stmt("if ($0) return $1;", {gen(Ty::Bool, 2), gen(ret_, 3)});
            case 12:
            case 13: { // the GLSL features' statements: arrays, calls with out arguments
                Node s;
                if (glsl_statement(&s)) return s;
                continue;
            }
            default: { // increments
                auto vs = vars(Ty::Int, true);
                for (const Var& v : vars(Ty::Float, true)) vs.push_back(v);
                if (vs.empty()) continue;
                const Var v = r_.pick(vs);
                const char* forms[] = {"$.++;", "$.--;", "++$.;", "--$.;"};
                std::string f = forms[r_.below(4)];
                f.replace(f.find("$."), 2, v.name);
                return stmt(f);
            }
            }
        }
    }

    int light_loop_depth_ = -1; // loop_depth_ at the light loop's body
    bool in_light_loop_only() const { return in_light_ && loop_depth_ == light_loop_depth_; }

    Node assignment(const Var& v) {
        if (v.len || ty_mat(v.type) || ty_scalar(v.type) == Ty::Bool || ty_scalar(v.type) == Ty::Int ||
            (ty_width(v.type) >= 2 && r_.chance(0.1)))
            if (Node s; glsl_assignment(v, &s)) return s;
        const int w = ty_width(v.type);
        if (w >= 2 && r_.chance(0.3)) { // a swizzle without repeats, or an index
            if (r_.chance(0.4)) {
                Node idx = r_.chance(0.5) ? expr(Ty::Int, std::to_string(r_.below(w))) : dynamic_index(1);
                return stmt(v.name + "[$0] = $1;", {idx, gen(Ty::Float, 3)});
            }
            std::string comps = std::string(kSwz).substr(0, size_t(w));
            for (int i = w - 1; i > 0; --i) std::swap(comps[size_t(i)], comps[size_t(r_.below(i + 1))]);
            const int n = 1 + r_.below(w);
            return stmt(v.name + "." + comps.substr(0, size_t(n)) + " = $0;", {gen(vec_of(n), 3)});
        }
        if (v.type == Ty::Bool) return stmt(v.name + " = $0;", {gen(Ty::Bool, 3)});
        const char* ops[] = {"=", "+=", "-=", "*=", "/=", "%="};
        const int nops = v.type == Ty::Int ? 6 : 5;
        const std::string op = ops[r_.below(nops)];
        Ty rhs = v.type;
        if (w >= 2 && op != "=" && r_.chance(0.3)) rhs = Ty::Float;
        return stmt(v.name + " " + op + " $0;", {gen(rhs, o_.max_expr_depth)});
    }

    Node if_statement() {
        Node c = gen(Ty::Bool, 3);
        Node then = sub_block(3);
        if (r_.chance(0.5)) return stmt("if ($0) $1", {c, then});
        Node other = sub_block(3);
        return stmt("if ($0) $1 else $2", {c, then, other});
    }

    Node for_loop() {
        ++loop_depth_;
        std::string head;
        Var counter;
        if (r_.chance(0.75)) {
            counter = {fresh("i"), Ty::Int, false};
            const int a = r_.below(3) - 1, trips = r_.below(5);
            switch (r_.below(3)) {
            case 0: head = "for (int $ = A; $ < B; $++)"; break;
            case 1: head = "for (int $ = A; $ <= B; $ += 2)"; break;
            default: head = "for (int $ = B; $ > A; $--)"; break;
            }
            for (size_t at; (at = head.find('A')) != std::string::npos;)
                head.replace(at, 1, std::to_string(a));
            for (size_t at; (at = head.find('B')) != std::string::npos;)
                head.replace(at, 1, std::to_string(a + trips));
        } else {
            counter = {fresh("f"), Ty::Float, false};
            head = r_.chance(0.5) ? "for (float $ = 0.0; $ < 2.0; $ += 0.5)"
                                  : "for (float $ = 1.5; $ >= -0.25; $ -= 0.75)";
        }
        for (size_t at; (at = head.find('$')) != std::string::npos;) head.replace(at, 1, counter.name);
        scopes_.push_back({counter});
        Node body = sub_block(4);
        scopes_.pop_back();
        --loop_depth_;
        return stmt(head + " $0", {body});
    }

    // `{ int w = A; while (w < B) { w++; BODY } }` or the do-while form: the shape sema bounds
    // (lang/sema_while.cpp), the update first so that the body's `continue`s cannot skip it.
    Node while_loop() {
        ++loop_depth_;
        const Var counter{fresh("w"), Ty::Int, false}; // read-only for the body's statements
        const int a = r_.below(3) - 1, trips = r_.below(5);
        const bool do_while = r_.chance(0.5);
        scopes_.push_back({counter});
        Node body = sub_block(3);
        scopes_.pop_back();
        --loop_depth_;
        const std::string& w = counter.name;
        const std::string cond = "(" + w + " < " + std::to_string(a + trips) + ")";
        Node loop_body = block({stmt(w + "++;", {}, false), body});
        Node loop =
            stmt(do_while ? "do $0 while " + cond + ";" : "while " + cond + " $0", {loop_body}, false);
        return block({stmt("int " + w + " = " + std::to_string(a) + ";", {}, false), loop});
    }

    Node light_loop() {
        had_light_loop_ = true;
        in_light_ = true;
        light_loop_depth_ = loop_depth_;
        Node body = sub_block(4);
        in_light_ = false;
        return stmt("for light in lights $0", {body});
    }

    Ty any_value_type() {
        if (r_.chance(kGlslTypes)) return glsl_type(true);
        const Ty ts[] = {Ty::Float, Ty::Float, Ty::Vec3, Ty::Vec3, Ty::Vec2, Ty::Vec4, Ty::Int, Ty::Bool};
        return ts[r_.below(8)];
    }

    // ---- expressions ----
    static std::string float_text(double x) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.9g", x);
        std::string s = buf;
        if (s.find_first_of(".e") == std::string::npos) s += ".0";
        return s;
    }

    Node float_literal() {
        static const std::vector<double> hard = {0.0,     1.0,        0.5,        2.5,   3.0,  1e-30,
                                                 1e30,    1.00000012, 0.99999994, 100.0, 1e-7, 16777216.0,
                                                 65536.5, 3.4e38,     0.1,        2.0,   4.0,  1e-20};
        double x = r_.chance(0.6) ? r_.pick(hard) : std::round((r_.unit() * 8.0 - 4.0) * 1000.0) / 1000.0;
        if (r_.chance(0.2)) x = -x;
        if (std::signbit(x)) return expr(Ty::Float, "(-" + float_text(-x) + ")");
        return expr(Ty::Float, float_text(x));
    }

    Node int_literal() {
        static const std::vector<std::string> ints = {
            "0", "1", "2", "3", "(-1)", "7", "(-5)", "2147483647", "(-2147483647 - 1)", "16", "100"};
        return expr(Ty::Int, r_.pick(ints));
    }

    Node constant(Ty t) { // a literal of any type (param defaults and leaves)
        if (ty_mat(t) || (ty_comps(t) >= 2 && ty_scalar(t) != Ty::Float)) return glsl_constant(t);
        switch (t) {
        case Ty::Bool: return expr(t, r_.chance(0.5) ? "true" : "false");
        case Ty::Int: return int_literal();
        case Ty::Float: return float_literal();
        default: {
            const int w = ty_width(t);
            if (r_.chance(0.3)) return expr(t, std::string(ty_name(t)) + "($0)", {float_literal()});
            std::string f = std::string(ty_name(t)) + "(";
            std::vector<Node> kids;
            for (int i = 0; i < w; ++i) {
                f += std::string(i ? ", $" : "$") + char('0' + i);
                kids.push_back(float_literal());
            }
            return expr(t, f + ")", kids);
        }
        }
    }

    Node leaf(Ty t) {
        std::vector<Node> options;
        for (const Var& v : vars(t, false)) options.push_back(expr(t, v.name));
        const int w = ty_width(t);
        if (w == 3 || w == 1) {
            for (const char* g : {"P", "N", "V"})
                options.push_back(w == 3 ? expr(t, g) : expr(t, std::string(g) + "." + kSwz[r_.below(3)]));
            if (in_light_)
                options.push_back(w == 3 ? expr(t, r_.chance(0.5) ? "light.L" : "light.color")
                                         : expr(t, "light.distance"));
        }
        if (w == 2 || w == 1)
            options.push_back(w == 2 ? expr(t, "uv") : expr(t, r_.chance(0.5) ? "uv.x" : "uv.y"));
        for (const Var& a : arrays(t)) options.push_back(element(a, 0));
        if (options.empty() || r_.chance(0.25)) return constant(t);
        return r_.pick(options);
    }

    Node gen(Ty t, int depth) {
        if (depth <= 0 || r_.chance(0.2)) return leaf(t);
        --depth;
        if (ty_mat(t)) return gen_mat(t, depth);
        if (ty_comps(t) >= 2 && ty_scalar(t) != Ty::Float) return gen_bivec(t, depth);
        switch (t) {
        case Ty::Bool: return gen_bool(depth);
        case Ty::Int: return gen_int(depth);
        default: return gen_float(t, depth);
        }
    }

    Node ternary(Ty t, int depth) {
        return expr(t, "($0 ? $1 : $2)", {gen(Ty::Bool, depth), gen(t, depth), gen(t, depth)});
    }

    Node call_helper(Ty t, int depth) {
        std::vector<const Helper*> hs;
        for (const Helper& h : helpers_)
            if (h.ret == t && !h.has_out()) hs.push_back(&h); // calls with out arguments: statements
        if (hs.empty()) return leaf(t);
        const Helper& h = *hs[size_t(r_.below(int(hs.size())))];
        return call_of(t, h.name, h.args, depth);
    }

    // `name($0, $1, ...)` with a generated argument of each type, in order.
    Node call_of(Ty t, const std::string& name, const std::vector<Ty>& args, int depth) {
        std::string f = name + "(";
        std::vector<Node> kids;
        for (size_t a = 0; a < args.size(); ++a) {
            f += std::string(a ? ", $" : "$") + char('0' + a);
            kids.push_back(gen(args[a], depth));
        }
        return expr(t, f + ")", kids);
    }

    Node gen_bool(int d) {
        switch (r_.below(8)) {
        case 0:
        case 1: {
            const char* ops[] = {"<", "<=", ">", ">="};
            const Ty ot = r_.chance(0.75) ? Ty::Float : Ty::Int;
            return expr_then(Ty::Bool, {gen(ot, d), gen(ot, d)},
                             [&] { return std::string("($0 ") + ops[r_.below(4)] + " $1)"; });
        }
        case 2: {
            const Ty ot = any_value_type();
            return expr_then(Ty::Bool, {gen(ot, d), gen(ot, d)},
                             [&] { return std::string("($0 ") + (r_.chance(0.5) ? "==" : "!=") + " $1)"; });
        }
        case 3: {
            const char* ops[] = {"&&", "||", "^^"};
            return expr_then(Ty::Bool, {gen(Ty::Bool, d), gen(Ty::Bool, d)},
                             [&] { return std::string("($0 ") + ops[r_.below(3)] + " $1)"; });
        }
        case 4: return expr(Ty::Bool, "(!$0)", {gen(Ty::Bool, d)});
        case 5:
            if (r_.chance(0.3)) return builtin_call(Ty::Bool, d); // isnan, isinf
            return expr(Ty::Bool, "bool($0)", {gen(r_.chance(0.5) ? Ty::Float : Ty::Int, d)});
        case 6: return ternary(Ty::Bool, d);
        default: return r_.chance(0.3) ? glsl_scalar(Ty::Bool, d) : leaf(Ty::Bool);
        }
    }

    Node gen_int(int d) {
        switch (r_.below(7)) {
        case 0:
        case 1: {
            const char* ops[] = {"+", "-", "*", "/", "%"};
            return expr_then(Ty::Int, {gen(Ty::Int, d), gen(Ty::Int, d)},
                             [&] { return std::string("($0 ") + ops[r_.below(5)] + " $1)"; });
        }
        case 2: return expr(Ty::Int, "(-$0)", {gen(Ty::Int, d)});
        case 3: return expr(Ty::Int, "int($0)", {gen(Ty::Float, d)});
        case 4: return expr(Ty::Int, "int($0)", {gen(Ty::Bool, d)});
        case 5: return r_.chance(0.5) ? ternary(Ty::Int, d) : call_helper(Ty::Int, d);
        default: return r_.chance(0.3) ? glsl_scalar(Ty::Int, d) : leaf(Ty::Int);
        }
    }

    // A run-time vector index: never a constant expression (sema checks constant ones against the width).
    Node dynamic_index(int d) {
        static const std::vector<std::string> gs = {"P.x", "P.y", "P.z",  "N.x", "N.y",
                                                    "N.z", "V.x", "uv.x", "uv.y"};
        return expr(Ty::Int, "(int($0) + $1)", {expr(Ty::Float, r_.pick(gs)), gen(Ty::Int, d)});
    }

    Node builtin_call(Ty t, int d) {
        std::vector<const Callable*> cs;
        for (const Callable& c : builtin_table())
            if (c.ret == t) cs.push_back(&c);
        const Callable& c = *cs[size_t(r_.below(int(cs.size())))];
        return call_of(t, c.name, c.args, d);
    }

    Node swizzle(Ty t, int d) {
        const int n = ty_width(t);
        const int src = 2 + r_.below(3);
        std::string s;
        for (int i = 0; i < n; ++i) s += kSwz[r_.below(src)];
        return expr(t, "$0." + s, {gen(vec_of(src), d)});
    }

    Node construct(Ty t, int d) {
        const int n = ty_width(t);
        const std::string name = ty_name(t);
        if (n == 1) return expr(t, "float($0)", {gen(r_.chance(0.5) ? Ty::Int : Ty::Bool, d)});
        if (r_.chance(0.25)) return expr(t, name + "($0)", {gen(Ty::Float, d)});
        if (n < 4 && r_.chance(0.2)) return expr(t, name + "($0)", {gen(vec_of(n + 1 + r_.below(4 - n)), d)});
        std::string f = name + "(";
        std::vector<Node> kids;
        for (int left = n; left > 0;) {
            const int part = 1 + r_.below(std::min(left, n - 1));
            f += std::string(kids.empty() ? "$" : ", $") + char('0' + kids.size());
            kids.push_back(gen(vec_of(part), d));
            left -= part;
        }
        return expr(t, f + ")", kids);
    }

    Node gen_float(Ty t, int d) {
        const int w = ty_width(t);
        switch (r_.below(12)) {
        case 0:
        case 1: {
            const char* ops[] = {"+", "-", "*", "/"};
            const Ty rhs = w > 1 && r_.chance(0.3) ? Ty::Float : t;
            return expr_then(t, {gen(t, d), gen(rhs, d)},
                             [&] { return std::string("($0 ") + ops[r_.below(4)] + " $1)"; });
        }
        case 2: return expr(t, "(-$0)", {gen(t, d)});
        case 3:
        case 4:
        case 5: return builtin_call(t, d);
        case 6: return swizzle(t, d);
        case 7: return construct(t, d);
        case 8:
            if (w == 1 && r_.chance(0.5)) {
                const int n = 2 + r_.below(3);
                Node idx = r_.chance(0.5) ? expr(Ty::Int, std::to_string(r_.below(n))) : dynamic_index(d);
                return expr(t, "$0[$1]", {gen(vec_of(n), d), idx});
            }
            return ternary(t, d);
        case 9: return call_helper(t, d);
        case 10: return w == 1 ? glsl_scalar(t, d) : glsl_vec(t, d);
        default: return leaf(t);
        }
    }

    // ---- the GLSL features (generator_glsl.cpp; the frequencies: docs/testing.md) ----
    static constexpr double kOutParamHelpers = 0.35; // helpers with out / inout parameters
    static constexpr double kGlslTypes = 0.3;        // a local's type is a bvecN, ivecN or matN
    Ty glsl_type(bool matrices);                     // a bvecN, ivecN or (if allowed) matN
    Ty helper_type(bool outs, bool ret);             // a helper's return or parameter type
    Node glsl_constant(Ty t);                        // a literal bvecN, ivecN or matN
    bool glsl_statement(Node* out);                  // an array, a call with out arguments, modf / frexp
    bool glsl_assignment(const Var& v, Node* out);   // to an array, matrix, bvecN or ivecN; v *= m
    Node gen_mat(Ty t, int d);                       // a matN expression
    Node gen_bivec(Ty t, int d);                     // a bvecN or ivecN expression
    Node glsl_scalar(Ty t, int d);                   // a float, int or bool out of the new types
    Node glsl_vec(Ty t, int d);                      // a vecN out of the new types
    std::vector<Var> arrays(Ty elem) const;          // the arrays in scope (of elem type, Void: any)
    Node element(const Var& a, int d);               // a[constant or run-time index]
    Node index_of(int n, int d);                     // an index for n elements: constant, or run-time
    bool lvalue(Ty t, Node* out);                    // an out argument's target of exactly type t
    Node array_decl();
    bool out_call(Node* out);
    Node modf_frexp();
    Node parts(Ty scalar, int n, int d, const std::string& head); // head(parts adding up to n comps)
};

} // namespace lobe::testgen::detail
