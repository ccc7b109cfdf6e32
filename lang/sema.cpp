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

static std::string func_signature(const FuncDecl& f) {
    std::vector<Type> args;
    for (const auto& a : f.args) args.push_back(a.type);
    return signature_text(f.name, f.ret, args);
}

static bool same_args(const FuncDecl& a, const FuncDecl& b) {
    if (a.args.size() != b.args.size()) return false;
    for (size_t i = 0; i < a.args.size(); ++i)
        if (a.args[i].type != b.args[i].type) return false;
    return true;
}

// Adds f to a lookup level, reporting a redefinition with the same parameter types.
static void add_func(FuncLevel& level, FuncDecl* f, Diagnostics& diags) {
    auto& list = level.funcs[f->name];
    for (FuncDecl* g : list)
        if (same_args(*f, *g)) {
            Diagnostic& d = diags.error(f->name_span, "redefinition of '" + func_signature(*f) + "'");
            Diagnostics::note(d, g->name_span, "previous definition is here");
            return;
        }
    list.push_back(f);
}

template <class Map, class T>
static void add_named(Map& map, const std::string& name, T* decl, Span span, Span (*span_of)(T*), Diagnostics& diags,
                      const char* what) {
    auto [it, fresh] = map.emplace(name, decl);
    if (!fresh) {
        Diagnostic& d = diags.error(span, std::string("redefinition of ") + what + " '" + name + "'");
        Diagnostics::note(d, span_of(it->second), "previous definition is here");
    }
}
static Span const_span(ConstDecl* c) { return c->var.name_span; }
static Span material_span(MaterialDecl* m) { return m->name_span; }

void Sema::collect() {
    for (auto& u : prog_.units) {
        FuncLevel& funcs = u.is_stdlib ? stdlib_funcs_ : user_funcs_;
        auto& consts = u.is_stdlib ? stdlib_consts_ : user_consts_;
        for (auto& f : u.funcs) add_func(funcs, f.get(), diags_);
        for (auto& c : u.consts) {
            if (is_global_name(c->var.name))
                diags_.error(c->var.name_span, "constant '" + c->var.name + "' would hide the shading global '" +
                                                   c->var.name + "'");
            add_named(consts, c->var.name, c.get(), c->var.name_span, const_span, diags_, "constant");
        }
        for (auto& m : u.materials) {
            if (u.is_stdlib) add_named(stdlib_materials_, m->name, m.get(), m->name_span, material_span, diags_, "material");
            else add_named(prog_.materials, m->name, m.get(), m->name_span, material_span, diags_, "material");
        }
    }
    for (auto& [name, m] : stdlib_materials_) prog_.materials.emplace(name, m);  // user materials win
}

void Sema::run() {
    collect();
    for (auto& u : prog_.units) {
        material_ = nullptr;
        material_funcs_ = {};
        material_consts_.clear();
        for (auto& c : u.consts) const_value(*c);
        for (auto& f : u.funcs) check_function(*f);
        for (auto& m : u.materials) check_material(*m);
    }
    check_call_graph();
}

void Sema::check_material(MaterialDecl& m) {
    material_ = &m;
    material_funcs_ = {};
    material_consts_.clear();
    std::map<std::string, ParamDecl*> params;
    for (auto& c : m.consts) {
        if (is_global_name(c->var.name))
            diags_.error(c->var.name_span, "constant '" + c->var.name + "' would hide the shading global '" + c->var.name + "'");
        add_named(material_consts_, c->var.name, c.get(), c->var.name_span, const_span, diags_, "constant");
    }
    for (auto& f : m.funcs) add_func(material_funcs_, f.get(), diags_);

    for (auto& p : m.params) {
        if (is_global_name(p->name)) {
            Diagnostic& d = diags_.error(p->name_span, "parameter '" + p->name + "' would hide the shading global '" +
                                                           p->name + "'");
            Diagnostics::note(d, {}, "shading globals (P, N, Ng, V, uv, T, B, ambient) cannot be redefined");
        }
        auto [it, fresh] = params.emplace(p->name, p.get());
        if (!fresh) {
            Diagnostic& d = diags_.error(p->name_span, "redefinition of parameter '" + p->name + "'");
            Diagnostics::note(d, it->second->name_span, "previous definition is here");
        }
        if (material_consts_.count(p->name)) diags_.error(p->name_span, "parameter '" + p->name + "' has the same name as a constant");
        // default value: a constant expression of the parameter's type
        if (check_expr(p->default_value) != Type::Error) {
            Type got = p->default_value->type;
            if (!coerce(p->default_value, p->type)) {
                Diagnostic& d = diags_.error(p->default_value->span, "default value of parameter '" + p->name + "' has type '" +
                                                                         std::string(type_name(got)) + "', expected '" +
                                                                         std::string(type_name(p->type)) + "'");
                if (is_vector(p->type) && is_scalar(got))
                    Diagnostics::note(d, p->default_value->span,
                                      "write " + std::string(type_name(p->type)) + "(" +
                                          std::string(sm_.text(p->default_value->span)) + ") to give every component that value");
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
                diags_.error(e->span, std::string("range ") + which + " bound must be a " + std::string(type_name(scalar)) +
                                          ", found '" + std::string(type_name(e->type)) + "'");
                return;
            }
            out = eval_const(*e);
        };
        bound(p->range_lo, p->lo, "lower");
        bound(p->range_hi, p->hi, "upper");
        if (p->lo && p->hi && p->lo->v[0] > p->hi->v[0])
            diags_.error(Span::join(p->range_lo->span, p->range_hi->span), "empty range: lower bound " +
                                                                                p->lo->to_string() + " is above upper bound " +
                                                                                p->hi->to_string());
        else if (p->lo && p->hi && p->def.type == p->type)
            for (int k = 0; k < width(p->type); ++k)
                if (p->def.v[k] < p->lo->v[0] || p->def.v[k] > p->hi->v[0]) {
                    Diagnostic& d = diags_.error(p->default_value->span, "default value " + p->def.to_string() +
                                                                             " of parameter '" + p->name + "' is outside its range");
                    Diagnostics::note(d, Span::join(p->range_lo->span, p->range_hi->span), "the range is declared here");
                    break;
                }
    }
    for (auto& c : m.consts) const_value(*c);
    for (auto& f : m.funcs) check_function(*f);

    FuncDecl *brdf = nullptr, *surface = nullptr;
    for (auto& f : m.funcs) {
        if (f->name == "brdf") {
            bool ok = f->ret == Type::Vec3 && f->args.size() == 3;
            for (auto& a : f->args) ok = ok && a.type == Type::Vec3;
            if (!ok) {
                Diagnostic& d = diags_.error(f->name_span, "'brdf' must have the signature 'color brdf(vec3 L, vec3 V, vec3 N)'");
                Diagnostics::note(d, f->name_span, "found '" + func_signature(*f) + "'");
            } else if (!brdf) {
                brdf = f.get();
            }
        } else if (f->name == "surface") {
            if (f->ret != Type::Vec3 || !f->args.empty()) {
                Diagnostic& d = diags_.error(f->name_span, "'surface' must have the signature 'color surface()'");
                Diagnostics::note(d, f->name_span, "found '" + func_signature(*f) + "'");
            } else if (!surface) {
                surface = f.get();
            }
        }
    }
    bool has_brdf_name = false, has_surface_name = false;
    for (auto& f : m.funcs) has_brdf_name |= f->name == "brdf", has_surface_name |= f->name == "surface";
    if (brdf && surface) {
        Diagnostic& d = diags_.error(surface->name_span, "material '" + m.name + "' defines both 'brdf' and 'surface'");
        Diagnostics::note(d, brdf->name_span, "'brdf' is defined here; a material has exactly one of the two forms");
    } else if (!has_brdf_name && !has_surface_name) {
        Diagnostic& d = diags_.error(m.name_span, "material '" + m.name + "' defines neither 'brdf' nor 'surface'");
        Diagnostics::note(d, m.name_span,
                          "add 'color brdf(vec3 L, vec3 V, vec3 N)' (the renderer sums the lights) or 'color surface()' "
                          "(the material loops over the lights)");
    }
    material_ = nullptr;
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
    check_stmt(f.body);
    if (f.ret != Type::Void && !always_returns(*f.body)) {
        Span end = {f.body->span.file, f.body->span.end - 1, f.body->span.end};
        Diagnostic& d = diags_.error(end, "missing return at the end of '" + func_signature(f) + "'");
        Diagnostics::note(d, f.name_span, "every path through a non-void function must return a value");
    }
    func_ = nullptr;
}

bool Sema::always_returns(const Stmt& s) { return lobe::always_returns(s); }

void Sema::check_block_list(std::vector<StmtPtr>& list) {
    bool warned = false;
    for (size_t i = 0; i < list.size(); ++i) {
        check_stmt(list[i]);
        const Stmt& s = *list[i];
        bool exits = always_returns(s) || s.kind == StmtKind::Break || s.kind == StmtKind::Continue;
        if (exits && i + 1 < list.size() && !warned && list[i + 1]->kind != StmtKind::Empty) {
            diags_.warning(list[i + 1]->span, "unreachable code");
            warned = true;
        }
    }
}

void Sema::check_stmt(StmtPtr& sp) {
    Stmt& s = *sp;
    switch (s.kind) {
    case StmtKind::Empty: break;
    case StmtKind::Block:
        scopes_.emplace_back();
        check_block_list(s.body);
        scopes_.pop_back();
        break;
    case StmtKind::Var:
        for (auto& v : s.vars) {
            if (v->init && check_expr(v->init) != Type::Error && !coerce(v->init, v->type)) {
                Diagnostic& d = diags_.error(v->init->span, "cannot initialize '" + std::string(type_name(v->type)) + " " + v->name +
                                                                "' with a value of type '" +
                                                                std::string(type_name(v->init->type)) + "'");
                if (is_vector(v->type) && is_scalar(v->init->type))
                    Diagnostics::note(d, v->init->span, "write " + std::string(type_name(v->type)) + "(...) to build a vector");
            }
            if (v->is_const && v->init && v->init->type != Type::Error && !eval_const(*v->init, false))
                diags_.error(v->init->span, "the initializer of const '" + v->name + "' is not a constant expression");
            auto& scope = scopes_.back();
            auto [it, fresh] = scope.emplace(v->name, v.get());
            if (!fresh) {
                Diagnostic& d = diags_.error(v->name_span, "redefinition of '" + v->name + "' in the same scope");
                Diagnostics::note(d, it->second->name_span, "previous definition is here");
            }
            // the function's parameters share the scope of its outermost block, as in GLSL
            if (func_ && scopes_.size() == 2)
                for (auto& a : func_->args)
                    if (a.name == v->name) {
                        Diagnostic& d = diags_.error(v->name_span, "redefinition of parameter '" + v->name + "'");
                        Diagnostics::note(d, a.span, "the parameter is declared here");
                        break;
                    }
        }
        break;
    case StmtKind::Assign: check_assign(s); break;
    case StmtKind::IncDec:
        if (check_expr(s.target) != Type::Error && check_lvalue(*s.target, "increment")) {
            if (s.target->type != Type::Int && s.target->type != Type::Float && !is_vector(s.target->type))
                diags_.error(s.span, "'" + std::string(tok_spelling(s.op)) + "' needs a numeric operand, found '" +
                                         std::string(type_name(s.target->type)) + "'");
        }
        break;
    case StmtKind::Expr:
        if (check_expr(s.value) != Type::Error) {
            if (s.value->kind == ExprKind::Binary && s.value->op == Tok::EqEq)
                diags_.warning(s.value->span, "comparison result unused; did you mean '='?");
            else
                diags_.warning(s.value->span, "expression result unused (lobe expressions have no side effects)");
        }
        break;
    case StmtKind::If: {
        if (check_expr(s.value) != Type::Error && s.value->type != Type::Bool) {
            Diagnostic& d = diags_.error(s.value->span, "condition must be 'bool', found '" + std::string(type_name(s.value->type)) + "'");
            if (is_numeric(s.value->type) && is_scalar(s.value->type))
                Diagnostics::note(d, s.value->span, "compare explicitly, e.g. '(" + std::string(sm_.text(s.value->span)) + ") > 0.0'");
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
        if (s.init) check_stmt(s.init);
        if (s.value && check_expr(s.value) != Type::Error && s.value->type != Type::Bool)
            diags_.error(s.value->span, "loop condition must be 'bool', found '" + std::string(type_name(s.value->type)) + "'");
        if (s.step) check_stmt(s.step);
        check_for_bounds(s);
        const VarDecl* counter = s.init && s.init->kind == StmtKind::Var && s.init->vars.size() == 1 ? s.init->vars[0].get() : nullptr;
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
            Diagnostics::note(d, {}, "each light is visited once per shading point; loop over one light at a time");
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
    case StmtKind::While: {
        Diagnostic& d = diags_.error(s.span, std::string("unbounded loop: lobe has no '") + (s.is_do_while ? "do-while" : "while") +
                                                 "' loops");
        Diagnostics::note(d, s.span, "shaders must terminate: write 'for (int i = 0; i < N; i++)' with a constant N");
        if (s.value) check_expr(s.value);
        ++loop_depth_;
        scopes_.emplace_back();
        check_stmt(s.loop_body);
        scopes_.pop_back();
        --loop_depth_;
        break;
    }
    case StmtKind::Break: case StmtKind::Continue:
        if (loop_depth_ == 0)
            diags_.error(s.span, std::string("'") + (s.kind == StmtKind::Break ? "break" : "continue") + "' outside of a loop");
        break;
    case StmtKind::Return: {
        Type want = func_->ret;
        if (!s.value) {
            if (want != Type::Void)
                diags_.error(s.span, "'" + func_->name + "' must return a value of type '" + std::string(type_name(want)) + "'");
            break;
        }
        if (check_expr(s.value) == Type::Error) break;
        if (want == Type::Void) {
            diags_.error(s.value->span, "void function '" + func_->name + "' cannot return a value");
        } else if (!coerce(s.value, want)) {
            Diagnostic& d = diags_.error(s.value->span, "returning '" + std::string(type_name(s.value->type)) + "' from '" +
                                                            func_->name + "', which returns '" + std::string(type_name(want)) + "'");
            Diagnostics::note(d, func_->ret_span, "return type declared here");
        }
        break;
    }
    }
}

void Sema::check_assign(Stmt& s) {
    Type lt = check_expr(s.target);
    Type rt = check_expr(s.value);
    if (lt == Type::Error || rt == Type::Error) return;
    if (!check_lvalue(*s.target, "assign to")) return;
    if (s.op == Tok::Eq) {
        if (!coerce(s.value, lt))
            diags_.error(s.value->span, "cannot assign a value of type '" + std::string(type_name(rt)) + "' to '" +
                                            std::string(sm_.text(s.target->span)) + "' of type '" + std::string(type_name(lt)) + "'");
        return;
    }
    // compound: target op= value has the type of target op value, which must be the target's type
    if (s.op == Tok::PercentEq) {
        if (lt != Type::Int || !coerce(s.value, Type::Int))
            diags_.error(s.span, "'%=' needs int operands; use mod() for floats");
        return;
    }
    if (lt == Type::Bool) {
        diags_.error(s.span, "'" + std::string(tok_spelling(s.op)) + "' needs a numeric target, found 'bool'");
        return;
    }
    bool ok = coerce(s.value, lt) || (is_vector(lt) && (rt == Type::Float || rt == Type::Int) && coerce(s.value, Type::Float));
    if (!ok)
        diags_.error(s.value->span, "'" + std::string(tok_spelling(s.op)) + "' cannot combine '" + std::string(type_name(lt)) +
                                        "' with '" + std::string(type_name(rt)) + "'");
}

bool Sema::check_lvalue(Expr& e, const char* what) {
    Expr* base = &e;
    if (e.kind == ExprKind::Member || e.kind == ExprKind::Index) base = e.args[0].get();
    if (e.kind == ExprKind::Member && e.ref == RefKind::Swizzle) {
        int code = e.index;
        std::set<int> comps;
        for (int k = 0; k < swizzle_count(code); ++k)
            if (!comps.insert(swizzle_comp(code, k)).second) {
                diags_.error(e.name_span, "cannot " + std::string(what) + " swizzle '" + e.name + "': it repeats a component");
                return false;
            }
    }
    if (base->kind != ExprKind::Name) {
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
                Diagnostic& d = diags_.error(e.span, "cannot " + std::string(what) + " loop counter '" + n + "' inside the loop body");
                Diagnostics::note(d, c->name_span, "the loop's bound is computed from this counter; changing it would make the loop unbounded");
                return false;
            }
        return true;
    case RefKind::Arg:
        func_->args[base->index].assigned = true;
        return true;
    case RefKind::MaterialParam: {
        Diagnostic& d = diags_.error(e.span, "cannot " + std::string(what) + " material parameter '" + n + "'");
        Diagnostics::note(d, base->param->name_span, "parameters are read-only; copy it into a local variable first");
        return false;
    }
    case RefKind::Const: case RefKind::BuiltinConst:
        diags_.error(e.span, "cannot " + std::string(what) + " constant '" + n + "'");
        return false;
    case RefKind::Global:
        diags_.error(e.span, "cannot " + std::string(what) + " shading global '" + n + "' (globals are read-only)");
        return false;
    case RefKind::LightField:
        diags_.error(e.span, "cannot " + std::string(what) + " a field of the light");
        return false;
    default:
        diags_.error(e.span, std::string("cannot ") + what + " '" + n + "'");
        return false;
    }
}

// Recursion is forbidden (as in GLSL); brdf must not reach light loops or `ambient`.
void Sema::check_call_graph() {
    std::vector<FuncDecl*> all;
    for (auto& u : prog_.units) {
        for (auto& f : u.funcs) all.push_back(f.get());
        for (auto& m : u.materials)
            for (auto& f : m->funcs) all.push_back(f.get());
    }
    std::map<const FuncDecl*, int> state;  // 0 new, 1 on stack, 2 done
    std::function<void(const FuncDecl*)> dfs = [&](const FuncDecl* f) {
        state[f] = 1;
        for (const FuncDecl* g : f->callees) {
            if (state[g] == 1) {
                Diagnostic& d = diags_.error(g->name_span, "recursive call cycle through '" + g->name + "'");
                Diagnostics::note(d, f->name_span, "'" + f->name + "' calls '" + g->name + "'; shaders cannot recurse");
            } else if (state[g] == 0) {
                dfs(g);
            }
        }
        state[f] = 2;
    };
    for (FuncDecl* f : all)
        if (state[f] == 0) dfs(f);

    for (auto& [name, m] : prog_.materials)
        for (auto& f : m->funcs) {
            if (f->name != "brdf") continue;
            std::set<const FuncDecl*> seen;
            std::vector<const FuncDecl*> stack = {f.get()};
            while (!stack.empty()) {
                const FuncDecl* g = stack.back();
                stack.pop_back();
                if (!seen.insert(g).second) continue;
                if (g->uses_surface_only) {
                    Diagnostic& d = diags_.error(g->surface_only_span, "light loops and 'ambient' are only available in the surface form");
                    Diagnostics::note(d, f->name_span, "reached from 'brdf' of material '" + m->name +
                                                           "'; in the brdf form the renderer sums the lights");
                    break;
                }
                for (const FuncDecl* h : g->callees) stack.push_back(h);
            }
        }
}

void analyze(Program& prog, const SourceManager& sm, Diagnostics& diags) {
    Sema s(prog, sm, diags);
    s.run();
}

}  // namespace lobe
