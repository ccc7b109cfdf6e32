#include <algorithm>
#include <cctype>
#include <functional>
#include <set>

#include "lang/flow.h"
#include "lang/sema_impl.h"

namespace lobe {

static const char* kGlobalNames[] = {
#define GLOBAL(id, name, type, surface_only, doc) name,
#include "lang/globals.def"
};

static bool is_global_name(std::string_view n) {
    for (const char* g : kGlobalNames)
        if (n == g) return true;
    return false;
}

// A type as the user spelled it ('color' rather than 'vec3'), given the span of its keyword.
static std::string spelled(const SourceManager& sm, Span type_span, Type t) {
    if (type_span.valid()) {
        std::string_view text = sm.text(type_span);
        if (parse_type_name(text) == t || t == Type::Struct) return std::string(text); // a struct: its name
    }
    return std::string(type_name(t));
}

// The signature as written: `color brdf(vec3, vec3)` (a parameter's type keyword precedes its name).
static std::string func_signature(const SourceManager& sm, const FuncDecl& f) {
    std::string out = spelled(sm, f.ret_span, f.ret) + " " + f.name + "(";
    for (size_t k = 0; k < f.args.size(); ++k) {
        const FuncArg& a = f.args[k];
        Span ts{};
        if (a.span.valid()) {
            const std::string& text = sm.file(a.span.file).text;
            uint32_t e = a.span.begin;
            while (e > 0 && std::isspace(static_cast<unsigned char>(text[e - 1]))) --e;
            uint32_t b = e;
            while (b > 0 && (std::isalnum(static_cast<unsigned char>(text[b - 1])) || text[b - 1] == '_'))
                --b;
            ts = {a.span.file, b, e};
        }
        out += (k ? ", " : "") + std::string(copies_out(a.qual) ? param_qual_name(a.qual) : "") +
               (copies_out(a.qual) ? " " : "") + spelled(sm, ts, a.type);
    }
    return out + ")";
}

// True when an error lies inside `s`. Called before a construct is checked, it sees the lexer's and
// parser's errors only: sema then skips checks that recovery would make spurious (missing return
// after a statement the parser dropped, a material whose 'brdf' did not parse).
static bool error_within(const Diagnostics& diags, Span s) {
    for (const auto& d : diags.all())
        if (d.severity == Severity::Error && s.valid() && d.span.file == s.file && d.span.begin >= s.begin &&
            d.span.begin <= s.end)
            return true;
    return false;
}

// The outermost light loop of `root` whose body contains `inner`.
static const Stmt* enclosing_light_loop(const Stmt& root, const Stmt& inner) {
    if (root.kind == StmtKind::ForLights && &root != &inner && root.loop_body &&
        root.loop_body->span.begin <= inner.span.begin && inner.span.begin < root.loop_body->span.end)
        return &root;
    const Stmt* r = nullptr;
    auto st = [&](const StmtPtr& x) {
        if (!r && x) r = enclosing_light_loop(*x, inner);
    };
    for (const auto& b : root.body) st(b);
    st(root.then_s), st(root.else_s), st(root.init), st(root.step), st(root.loop_body);
    return r;
}

static bool same_args(const FuncDecl& a, const FuncDecl& b) {
    if (a.args.size() != b.args.size()) return false;
    for (size_t i = 0; i < a.args.size(); ++i)
        if (a.args[i].type != b.args[i].type) return false;
    return true;
}

// Adds f to a lookup level, reporting a redefinition with the same parameter types.
static void add_func(FuncLevel& level, FuncDecl* f, Diagnostics& diags, const SourceManager& sm) {
    auto& list = level.funcs[f->name];
    for (FuncDecl* g : list)
        if (same_args(*f, *g)) {
            Diagnostic& d = diags.error(f->name_span, "redefinition of '" + func_signature(sm, *f) + "'");
            Diagnostics::note(d, g->name_span, "previous definition is here");
            return;
        }
    list.push_back(f);
}

template <class Map, class T>
static void add_named(Map& map, const std::string& name, T* decl, Span span, Span (*span_of)(T*),
                      Diagnostics& diags, const char* what) {
    auto [it, fresh] = map.emplace(name, decl);
    if (!fresh) {
        Diagnostic& d = diags.error(span, std::string("redefinition of ") + what + " '" + name + "'");
        Diagnostics::note(d, span_of(it->second), "previous definition is here");
    }
}
static Span const_span(ConstDecl* c) {
    return c->var.name_span;
}
static Span material_span(MaterialDecl* m) {
    return m->name_span;
}

// A const or global variable at file or material scope. It may hide a predefined constant (PI) as a
// user function hides a builtin, never a shading global.
void Sema::add_global(std::map<std::string, ConstDecl*, std::less<>>& scope, ConstDecl& c) {
    const char* what = c.var.is_const ? "constant" : "global variable";
    if (is_global_name(c.var.name))
        diags_.error(c.var.name_span, std::string(what) + " '" + c.var.name +
                                          "' would hide the shading global '" + c.var.name + "'");
    add_named(scope, c.var.name, &c, c.var.name_span, const_span, diags_, what);
}

void Sema::collect() {
    for (auto& u : prog_.units) {
        FuncLevel& funcs = u.is_stdlib ? stdlib_funcs_ : user_funcs_;
        auto& consts = u.is_stdlib ? stdlib_consts_ : user_consts_;
        for (auto& f : u.funcs) add_func(funcs, f.get(), diags_, sm_);
        for (auto& c : u.consts) add_global(consts, *c);
        for (auto& m : u.materials) {
            if (u.is_stdlib)
                add_named(stdlib_materials_, m->name, m.get(), m->name_span, material_span, diags_,
                          "material");
            else
                add_named(prog_.materials, m->name, m.get(), m->name_span, material_span, diags_, "material");
        }
    }
    for (auto& [name, m] : stdlib_materials_) prog_.materials.emplace(name, m); // user materials win
}

void Sema::run() {
    collect();
    check_function_count();
    for (auto& u : prog_.units) { // layouts first: a struct is declared before any use
        check_structs(u.structs);
        for (auto& m : u.materials) check_structs(m->structs);
    }
    check_struct_function_names();
    for (auto& u : prog_.units) {
        material_ = nullptr;
        material_funcs_ = {};
        material_consts_.clear();
        for (auto& c : u.consts) const_value(*c);
        for (auto& f : u.funcs) check_function(*f);
        for (auto& m : u.materials) check_material(*m);
    }
    check_call_graph();
    check_global_writes();
    check_matrix_functions();
    if (!diags_.has_errors()) check_inline_budget(); // needs a sound, recursion-free call graph
}

// kMaxFunctions: file-scope and material functions of the user's files, in source order.
void Sema::check_function_count() {
    int n = 0;
    for (auto& u : prog_.units) {
        if (u.is_stdlib) continue;
        std::vector<const FuncDecl*> fs;
        for (auto& f : u.funcs) fs.push_back(f.get());
        for (auto& m : u.materials)
            for (auto& f : m->funcs) fs.push_back(f.get());
        std::sort(fs.begin(), fs.end(), [](const FuncDecl* a, const FuncDecl* b) {
            return a->name_span.begin < b->name_span.begin;
        });
        for (const FuncDecl* f : fs)
            if (++n == kMaxFunctions + 1) {
                diags_.error(f->name_span, "more than " + std::to_string(kMaxFunctions) +
                                               " functions in one compilation, the most lobe takes "
                                               "(docs/limits.md)");
                return;
            }
    }
}

void Sema::check_material(MaterialDecl& m) {
    if (m.params.size() > size_t(kMaxParams))
        diags_.error(m.params[size_t(kMaxParams)]->name_span,
                     "material '" + m.name + "' declares " + std::to_string(m.params.size()) +
                         " parameters, beyond the " + std::to_string(kMaxParams) +
                         " that fit the uniforms a fragment shader may count on (docs/limits.md)");
    const bool parse_errors = error_within(diags_, m.span); // a member may have been dropped
    material_ = &m;
    material_funcs_ = {};
    material_consts_.clear();
    std::map<std::string, ParamDecl*> params;
    for (auto& c : m.consts) add_global(material_consts_, *c);
    for (auto& f : m.funcs) add_func(material_funcs_, f.get(), diags_, sm_);

    for (auto& p : m.params) {
        if (is_matrix(p->type)) { // a parameter is one uniform vector (lang/glsl/interface.cpp)
            Diagnostic& d = diags_.error(p->type_span,
                                         "a parameter cannot be a '" + std::string(type_name(p->type)) + "'");
            Diagnostics::note(d, p->type_span,
                              "declare its columns as vec parameters and build the matrix "
                              "in the function: mat3(c0, c1, c2)");
            continue;
        }
        if (is_global_name(p->name)) {
            Diagnostic& d = diags_.error(
                p->name_span, "parameter '" + p->name + "' would hide the shading global '" + p->name + "'");
            Diagnostics::note(d, {}, "shading globals (P, N, Ng, V, uv, T, B, ambient) cannot be redefined");
        }
        auto [it, fresh] = params.emplace(p->name, p.get());
        if (!fresh) {
            Diagnostic& d = diags_.error(p->name_span, "redefinition of parameter '" + p->name + "'");
            Diagnostics::note(d, it->second->name_span, "previous definition is here");
        }
        if (material_consts_.count(p->name))
            diags_.error(p->name_span, "parameter '" + p->name + "' has the same name as a constant");
        if (is_any_vector(p->type) && !is_float_based(p->type)) { // scenes and uniforms carry no ivec/bvec
            Diagnostic& d = diags_.error(p->type_span, "a parameter cannot have type '" +
                                                           std::string(type_name(p->type)) + "'");
            Diagnostics::note(
                d, p->type_span,
                "parameters are bool, int, float or vecN; build the vector from those in the code");
            continue;
        }
        // default value: a constant expression of the parameter's type
        if (check_expr(p->default_value) != Type::Error) {
            Type got = p->default_value->type;
            if (!coerce(p->default_value, p->type)) {
                const std::string want = spelled(sm_, p->type_span, p->type);
                Diagnostic& d = diags_.error(p->default_value->span,
                                             "default value of parameter '" + p->name + "' has type '" +
                                                 std::string(type_name(got)) + "', expected '" + want + "'");
                if (is_vector(p->type) && is_scalar(got))
                    Diagnostics::note(d, p->default_value->span,
                                      "write " + want + "(" + std::string(sm_.text(p->default_value->span)) +
                                          ") to give every component that value");
            } else if (auto v = eval_const(*p->default_value)) {
                p->def = *v;
            }
        }
        auto bound = [&](ExprPtr& e, std::optional<Constant>& out, const char* which) {
            if (!e || check_expr(e) == Type::Error) return;
            if (p->type == Type::Bool) {
                diags_.error(e->span, "a bool parameter cannot have a range");
                return;
            }
            Type scalar = p->type == Type::Int ? Type::Int : Type::Float;
            if (!coerce(e, scalar)) {
                diags_.error(e->span, std::string("range ") + which + " bound must be a " +
                                          std::string(type_name(scalar)) + ", found '" +
                                          std::string(type_name(e->type)) + "'");
                return;
            }
            out = eval_const(*e);
        };
        bound(p->range_lo, p->lo, "lower");
        bound(p->range_hi, p->hi, "upper");
        if (p->lo && p->hi && p->lo->v[0] > p->hi->v[0])
            diags_.error(Span::join(p->range_lo->span, p->range_hi->span),
                         "empty range: lower bound " + p->lo->to_string() + " is above upper bound " +
                             p->hi->to_string());
        else if (p->lo && p->hi && p->def.type == p->type)
            for (int k = 0; k < width(p->type); ++k)
                if (p->def.v[k] < p->lo->v[0] || p->def.v[k] > p->hi->v[0]) {
                    Diagnostic& d = diags_.error(p->default_value->span,
                                                 "default value " + p->def.to_string() + " of parameter '" +
                                                     p->name + "' is outside its range");
                    Diagnostics::note(d, Span::join(p->range_lo->span, p->range_hi->span),
                                      "the range is declared here");
                    break;
                }
    }
    for (auto& c : m.consts) const_value(*c);
    for (auto& f : m.funcs) check_function(*f);

    FuncDecl *brdf = nullptr, *surface = nullptr;
    for (auto& f : m.funcs) {
        if (f->name == "brdf") {
            bool ok = f->ret == Type::Vec3 && f->args.size() == 3;
            for (auto& a : f->args) ok = ok && a.type == Type::Vec3 && a.qual == ParamQual::In;
            if (!ok) {
                Diagnostic& d = diags_.error(
                    f->name_span, "'brdf' must have the signature 'color brdf(vec3 L, vec3 V, vec3 N)'");
                Diagnostics::note(d, f->name_span, "found '" + func_signature(sm_, *f) + "'");
            } else if (!brdf) {
                brdf = f.get();
            }
        } else if (f->name == "surface") {
            if (f->ret != Type::Vec3 || !f->args.empty()) {
                Diagnostic& d =
                    diags_.error(f->name_span, "'surface' must have the signature 'color surface()'");
                Diagnostics::note(d, f->name_span, "found '" + func_signature(sm_, *f) + "'");
            } else if (!surface) {
                surface = f.get();
            }
        }
    }
    bool has_brdf_name = false, has_surface_name = false;
    for (auto& f : m.funcs) has_brdf_name |= f->name == "brdf", has_surface_name |= f->name == "surface";
    check_sampling(m, has_surface_name && !has_brdf_name);
    if (brdf && surface) {
        Diagnostic& d =
            diags_.error(surface->name_span, "material '" + m.name + "' defines both 'brdf' and 'surface'");
        Diagnostics::note(d, brdf->name_span,
                          "'brdf' is defined here; a material has exactly one of the two forms");
    } else if (!has_brdf_name && !has_surface_name && !parse_errors) {
        Diagnostic& d =
            diags_.error(m.name_span, "material '" + m.name + "' defines neither 'brdf' nor 'surface'");
        Diagnostics::note(
            d, m.name_span,
            "add 'color brdf(vec3 L, vec3 V, vec3 N)' (the renderer sums the lights) or 'color surface()' "
            "(the material loops over the lights)");
    }
    material_ = nullptr;
}

// A brdf-form material may declare how to importance-sample its lobe (the environment integral's
// `lobe` scheme): vec3 sample_brdf(vec2 u, vec3 V, vec3 N) and float pdf_brdf(vec3 L, vec3 V, vec3 N),
// always as a pair, with pdf_brdf the density (per steradian) of the directions sample_brdf returns.
void Sema::check_sampling(MaterialDecl& m, bool surface_form) {
    struct Expected {
        const char* name;
        Type ret;
        Type args[3];
        const char* signature;
    };
    static const Expected kSampling[2] = {{"sample_brdf",
                                           Type::Vec3,
                                           {Type::Vec2, Type::Vec3, Type::Vec3},
                                           "vec3 sample_brdf(vec2 u, vec3 V, vec3 N)"},
                                          {"pdf_brdf",
                                           Type::Float,
                                           {Type::Vec3, Type::Vec3, Type::Vec3},
                                           "float pdf_brdf(vec3 L, vec3 V, vec3 N)"}};
    const FuncDecl* found[2] = {nullptr, nullptr};
    for (int i = 0; i < 2; ++i)
        for (auto& f : m.funcs) {
            if (f->name != kSampling[i].name) continue;
            bool ok = f->ret == kSampling[i].ret && f->args.size() == 3;
            for (size_t a = 0; ok && a < 3; ++a)
                ok = f->args[a].type == kSampling[i].args[a] && f->args[a].qual == ParamQual::In;
            if (!ok) {
                Diagnostic& d = diags_.error(f->name_span, "'" + std::string(kSampling[i].name) +
                                                               "' must have the signature '" +
                                                               kSampling[i].signature + "'");
                Diagnostics::note(d, f->name_span, "found '" + func_signature(sm_, *f) + "'");
            } else if (surface_form) {
                Diagnostic& d = diags_.error(f->name_span, "'" + std::string(kSampling[i].name) +
                                                               "' belongs to the brdf form");
                Diagnostics::note(d, f->name_span,
                                  "a 'surface' material computes its own reflection; only the renderer's "
                                  "environment integral around 'brdf' calls the sampling functions");
            }
            found[i] = f.get();
        }
    for (int i = 0; i < 2; ++i)
        if (found[i] && !found[1 - i]) {
            Diagnostic& d = diags_.error(found[i]->name_span, "'" + std::string(kSampling[i].name) +
                                                                  "' needs its partner '" +
                                                                  kSampling[1 - i].signature + "'");
            Diagnostics::note(d, found[i]->name_span,
                              "the environment integral weighs each sampled direction by its density, "
                              "so the two are declared together");
        }
}

void Sema::check_function(FuncDecl& f) {
    func_ = &f;
    scopes_.clear();
    scopes_.emplace_back();
    light_vars_.clear();
    loop_depth_ = 0;
    loop_counters_.clear();
    std::set<std::string> seen;
    for (auto& a : f.args)
        if (!seen.insert(a.name).second) diags_.error(a.span, "duplicate parameter name '" + a.name + "'");
    const bool parse_errors = error_within(diags_, f.body->span); // recovery may have dropped a return
    check_stmt(f.body);
    if (f.ret != Type::Void && !always_returns(*f.body) && !parse_errors) {
        Span end = {f.body->span.file, f.body->span.end - 1, f.body->span.end};
        Diagnostic& d = diags_.error(end, "missing return at the end of '" + func_signature(sm_, f) + "'");
        const Stmt* last = f.body->body.empty() ? nullptr : f.body->body.back().get();
        if (last && last->kind == StmtKind::If && !last->else_s && always_returns(*last->then_s))
            Diagnostics::note(d, last->span,
                              "this 'if' returns, but it has no 'else': the other path falls off the end");
        else
            Diagnostics::note(d, f.name_span, "every path through a non-void function must return a value");
    }
    func_ = nullptr;
}

bool Sema::always_returns(const Stmt& s) {
    return lobe::always_returns(s);
}

void Sema::check_block_list(std::vector<StmtPtr>& list) {
    bool warned = false;
    for (size_t i = 0; i < list.size(); ++i) {
        cur_list_ = &list, cur_index_ = i; // a while loop reads the statements before it
        check_stmt(list[i]);
        const Stmt& s = *list[i];
        // a break/continue outside a loop is an error already, not an exit
        bool exits = always_returns(s) ||
                     (loop_depth_ > 0 && (s.kind == StmtKind::Break || s.kind == StmtKind::Continue));
        if (exits && i + 1 < list.size() && !warned && list[i + 1]->kind != StmtKind::Empty &&
            !(func_ &&
              error_within(diags_, func_->body->span))) { // after an error the shape may be recovery's
            diags_.warning(list[i + 1]->span, "unreachable code");
            warned = true;
        }
    }
}

void Sema::check_stmt(StmtPtr& sp) {
    Stmt& s = *sp;
    if (&s == exempt_step_) { // a while loop's update of its counter: the one assignment it allows
        exempt_step_ = nullptr;
        auto saved = loop_counters_;
        std::erase(loop_counters_, exempt_counter_);
        check_stmt(sp);
        loop_counters_ = std::move(saved);
        return;
    }
    switch (s.kind) {
    case StmtKind::Empty: break;
    case StmtKind::Block:
        scopes_.emplace_back();
        check_block_list(s.body);
        scopes_.pop_back();
        break;
    case StmtKind::Var:
        for (auto& v : s.vars) {
            // an unknown type (already reported) declares the name without checking the initializer's type
            if (v->array_size) {
                check_array_var(*v); // sema_array.cpp
            } else if (v->init && (v->type == Type::Struct || v->init->strct)) {
                if (check_expr(v->init) != Type::Error && struct_ok(v->type, v->strct) &&
                    !accepts(v->init, v->type, v->strct))
                    diags_.error(v->init->span, "cannot initialize '" + type_text(v->type, v->strct) + " " +
                                                    v->name + "' with a value of type '" +
                                                    type_text(v->init->type, v->init->strct) + "'");
            } else if (v->init && check_expr(v->init) != Type::Error && v->type != Type::Error &&
                       !coerce(v->init, v->type)) {
                const std::string want = spelled(sm_, v->type_span, v->type);
                Diagnostic& d = diags_.error(v->init->span, "cannot initialize '" + want + " " + v->name +
                                                                "' with a value of type '" +
                                                                std::string(type_name(v->init->type)) + "'");
                if (is_vector(v->type) && is_scalar(v->init->type))
                    Diagnostics::note(d, v->init->span,
                                      "write " + want + "(" + std::string(sm_.text(v->init->span)) +
                                          ") to give every component that value");
            }
            // (a const matrix is accepted with any initializer: matrices are no constant expressions yet)
            if (v->is_const && !is_matrix(v->type) && v->type != Type::Struct && !v->array_size && v->init &&
                v->init->type != Type::Error && !eval_const(*v->init, false))
                diags_.error(v->init->span,
                             "the initializer of const '" + v->name + "' is not a constant expression");
            auto& scope = scopes_.back();
            auto [it, fresh] = scope.emplace(v->name, v.get());
            if (!fresh) {
                Diagnostic& d =
                    diags_.error(v->name_span, "redefinition of '" + v->name + "' in the same scope");
                Diagnostics::note(d, it->second->name_span, "previous definition is here");
            }
            // the function's parameters share the scope of its outermost block, as in GLSL
            if (func_ && scopes_.size() == 2)
                for (auto& a : func_->args)
                    if (a.name == v->name) {
                        Diagnostic& d =
                            diags_.error(v->name_span, "redefinition of parameter '" + v->name + "'");
                        Diagnostics::note(d, a.span, "the parameter is declared here");
                        break;
                    }
        }
        break;
    case StmtKind::Assign: check_assign(s); break;
    case StmtKind::IncDec:
        if (check_expr(s.target) != Type::Error && check_lvalue(*s.target, "increment")) {
            if (s.target->type != Type::Int && s.target->type != Type::Float && !is_vector(s.target->type))
                diags_.error(s.span, "'" + std::string(tok_spelling(s.op)) +
                                         "' needs a numeric operand, found '" +
                                         std::string(type_name(s.target->type)) + "'");
        }
        break;
    case StmtKind::Expr:
        if (check_expr(s.value) != Type::Error) {
            if (s.value->kind == ExprKind::Binary && s.value->op == Tok::EqEq)
                diags_.warning(s.value->span, "comparison result unused; did you mean '='?");
            else if (s.value->kind == ExprKind::Call && s.value->ref == RefKind::UserFunc)
                call_stmts_.push_back(&s); // decided once the call graph says whether it writes globals
            else if (call_copies_out(*s.value))
                ; // modf / frexp writing their out argument
            else
                diags_.warning(s.value->span,
                               "expression result unused (lobe expressions have no side effects)");
        }
        break;
    case StmtKind::If: {
        if (check_expr(s.value) != Type::Error && s.value->type != Type::Bool) {
            Diagnostic& d = diags_.error(s.value->span, "condition must be 'bool', found '" +
                                                            std::string(type_name(s.value->type)) + "'");
            note_vector_condition(d, *s.value);
            if (is_numeric(s.value->type) && is_scalar(s.value->type)) {
                std::string text(sm_.text(s.value->span));
                ExprKind k = s.value->kind;
                if (k == ExprKind::Binary || k == ExprKind::Ternary || k == ExprKind::Unary)
                    text = "(" + text + ")";
                Diagnostics::note(d, s.value->span,
                                  "lobe has no implicit truth values; compare explicitly: '" + text +
                                      (s.value->type == Type::Int ? " != 0'" : " != 0.0'"));
            }
        }
        scopes_.emplace_back();
        check_stmt(s.then_s);
        scopes_.pop_back();
        if (s.else_s) {
            scopes_.emplace_back();
            check_stmt(s.else_s);
            scopes_.pop_back();
        }
        break;
    }
    case StmtKind::For: {
        scopes_.emplace_back();
        const int errors_before = diags_.error_count();
        if (s.init) check_stmt(s.init);
        if (s.value && check_expr(s.value) != Type::Error && s.value->type != Type::Bool)
            note_vector_condition(diags_.error(s.value->span, "loop condition must be 'bool', found '" +
                                                                  std::string(type_name(s.value->type)) +
                                                                  "'"),
                                  *s.value);
        if (s.step) check_stmt(s.step);
        if (diags_.error_count() == errors_before) check_for_bounds(s); // a broken header says enough
        const VarDecl* counter = s.init && s.init->kind == StmtKind::Var && s.init->vars.size() == 1
                                     ? s.init->vars[0].get()
                                     : nullptr;
        if (counter) loop_counters_.push_back(counter);
        ++loop_depth_;
        check_stmt(s.loop_body);
        --loop_depth_;
        if (counter) loop_counters_.pop_back();
        scopes_.pop_back();
        break;
    }
    case StmtKind::ForLights: {
        if (!light_vars_.empty()) {
            Diagnostic& d = diags_.error(s.span, "light loops cannot be nested");
            if (const Stmt* outer = enclosing_light_loop(*func_->body, s))
                Diagnostics::note(d, outer->span,
                                  "inside this light loop; each light is visited once per shading point");
        }
        if (!func_->uses_surface_only) func_->uses_surface_only = true, func_->surface_only_span = s.span;
        light_vars_.push_back(s.light_var);
        ++loop_depth_;
        scopes_.emplace_back();
        check_stmt(s.loop_body);
        scopes_.pop_back();
        --loop_depth_;
        light_vars_.pop_back();
        break;
    }
    case StmtKind::While: check_while(s); break;
    case StmtKind::Break:
    case StmtKind::Continue:
        if (loop_depth_ == 0)
            diags_.error(s.span, std::string("'") + (s.kind == StmtKind::Break ? "break" : "continue") +
                                     "' outside of a loop");
        break;
    case StmtKind::Return: {
        Type want = func_->ret;
        if (!s.value) {
            if (want != Type::Void)
                diags_.error(s.span, "'" + func_->name + "' must return a value of type '" +
                                         spelled(sm_, func_->ret_span, want) + "'");
            break;
        }
        if (check_expr(s.value) == Type::Error) break;
        if (want == Type::Void) {
            diags_.error(s.value->span, "void function '" + func_->name + "' cannot return a value");
        } else if (struct_ok(want, func_->ret_strct) && !accepts(s.value, want, func_->ret_strct)) {
            Diagnostic& d = diags_.error(
                s.value->span,
                "returning '" + type_text(s.value->type, s.value->strct) + "' from '" + func_->name +
                    "', which returns '" +
                    (func_->ret_strct ? func_->ret_strct->name : spelled(sm_, func_->ret_span, want)) + "'");
            Diagnostics::note(d, func_->ret_span, "return type declared here");
        }
        break;
    }
    }
}

void Sema::check_assign(Stmt& s) {
    Type lt = check_array_value(s.target);
    if (lt != Type::Error && s.target->array_len) return check_array_assign(s); // sema_array.cpp
    Type rt = check_expr(s.value);
    if (lt == Type::Error || rt == Type::Error) return;
    if (!check_lvalue(*s.target, "assign to")) return;
    if (lt == Type::Struct || rt == Type::Struct) {
        if (s.op != Tok::Eq)
            diags_.error(s.span, "'" + std::string(tok_spelling(s.op)) +
                                     "' does not apply to a struct; assign its fields");
        else if (!accepts(s.value, lt, s.target->strct))
            diags_.error(s.value->span, "cannot assign a value of type '" + type_text(rt, s.value->strct) +
                                            "' to '" + std::string(sm_.text(s.target->span)) + "' of type '" +
                                            type_text(lt, s.target->strct) + "'");
        return;
    }
    if (s.op == Tok::Eq) {
        if (!coerce(s.value, lt))
            diags_.error(s.value->span, "cannot assign a value of type '" + std::string(type_name(rt)) +
                                            "' to '" + std::string(sm_.text(s.target->span)) + "' of type '" +
                                            std::string(type_name(lt)) + "'");
        return;
    }
    // compound: target op= value has the type of target op value, which must be the target's type
    if (s.op == Tok::PercentEq) {
        if (!is_int_based(lt) || !(coerce(s.value, lt) || rt == Type::Int))
            diags_.error(s.span, "'%=' needs int operands; use mod() for floats");
        return;
    }
    if (is_bool_based(lt)) {
        diags_.error(s.span, "'" + std::string(tok_spelling(s.op)) + "' needs a numeric target, found '" +
                                 std::string(type_name(lt)) + "'");
        return;
    }
    if (is_matrix(lt) || is_matrix(rt)) return check_matrix_compound(s, lt, rt);
    bool ok = coerce(s.value, lt) ||
              (is_vector(lt) && (rt == Type::Float || rt == Type::Int) && coerce(s.value, Type::Float)) ||
              (is_int_based(lt) && rt == Type::Int); // ivecN op= int: the int is splatted
    if (!ok)
        diags_.error(s.value->span, "'" + std::string(tok_spelling(s.op)) + "' cannot combine '" +
                                        std::string(type_name(lt)) + "' with '" + std::string(type_name(rt)) +
                                        "'");
}

bool Sema::check_lvalue(Expr& e, const char* what) {
    Expr* base = &e;
    if (e.kind == ExprKind::Member || e.kind == ExprKind::Index) base = e.args[0].get();
    // m[i], m[i][j], m[i].xy: the matrix m is assigned
    if (base->kind == ExprKind::Index && is_matrix(base->args[0]->type)) base = base->args[0].get();
    // a[i].xy, a[i][j]: the array a is assigned
    if (base->kind == ExprKind::Index && base->args[0]->array_len) base = base->args[0].get();
    // s.a, s.a.xy, s.inner.b[1]: the struct s is assigned
    while (base->kind == ExprKind::Member && base->args[0]->type == Type::Struct) base = base->args[0].get();
    if (e.kind == ExprKind::Member && e.ref == RefKind::Swizzle) {
        int code = e.index;
        std::set<int> comps;
        for (int k = 0; k < swizzle_count(code); ++k)
            if (!comps.insert(swizzle_comp(code, k)).second) {
                diags_.error(e.name_span, "cannot " + std::string(what) + " swizzle '" + e.name +
                                              "': it repeats a component");
                return false;
            }
    }
    if (base->kind != ExprKind::Name || (e.kind == ExprKind::Member && e.name == "length()")) {
        diags_.error(e.span, std::string("cannot ") + what + " this expression");
        return false;
    }
    std::string n = base->name;
    switch (base->ref) {
    case RefKind::Local:
        if (base->local->is_const) {
            Diagnostic& d = diags_.error(e.span, "cannot " + std::string(what) + " const '" + n + "'");
            Diagnostics::note(d, base->local->name_span, "declared const here");
            return false;
        }
        for (const VarDecl* c : loop_counters_)
            if (c == base->local) {
                Diagnostic& d = diags_.error(e.span, "cannot " + std::string(what) + " loop counter '" + n +
                                                         "' inside the loop body");
                Diagnostics::note(d, c->name_span,
                                  "the loop's bound is computed from this counter; changing it would make "
                                  "the loop unbounded");
                return false;
            }
        return true;
    case RefKind::Arg: {
        FuncArg& arg = func_->args[base->index];
        if (arg.is_const) {
            Diagnostic& d =
                diags_.error(e.span, "cannot " + std::string(what) + " const parameter '" + n + "'");
            Diagnostics::note(d, arg.const_span, "declared const here");
            return false;
        }
        arg.assigned = true;
        return true;
    }
    case RefKind::GlobalVar:
        if (func_) func_->writes_globals = true;
        return true;
    case RefKind::MaterialParam: {
        Diagnostic& d =
            diags_.error(e.span, "cannot " + std::string(what) + " material parameter '" + n + "'");
        Diagnostics::note(d, base->param->name_span,
                          "parameters are read-only; copy it into a local variable first");
        return false;
    }
    case RefKind::Const:
    case RefKind::BuiltinConst: {
        Diagnostic& d = diags_.error(e.span, "cannot " + std::string(what) + " constant '" + n + "'");
        if (base->ref == RefKind::Const && base->konst)
            Diagnostics::note(d, base->konst->var.name_span, "declared const here");
        return false;
    }
    case RefKind::Global:
        diags_.error(e.span,
                     "cannot " + std::string(what) + " shading global '" + n + "' (globals are read-only)");
        return false;
    case RefKind::LightField:
        diags_.error(e.span, "cannot " + std::string(what) + " a field of the light");
        return false;
    default: diags_.error(e.span, std::string("cannot ") + what + " '" + n + "'"); return false;
    }
}

} // namespace lobe
