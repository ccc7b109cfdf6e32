// Internal to lowering: the Lowerer (AST -> IR for one material), shared by lang/lower.cpp (functions,
// statements, expressions, calls and out arguments, all in the class) and lang/lower_aggregate.cpp
// (matrices as their columns, fixed-size arrays as one variable per element). lang/lower.h is the
// interface.
#pragma once
#include <cassert>
#include <deque>
#include <map>
#include <optional>

#include "lang/builtins.h"
#include "lang/flow.h"
#include "lang/ir/eval_op.h"
#include "lang/lower_matrix.h"
#include "lang/sema.h"

namespace lobe::lowering {

inline constexpr double kBuiltinConstValues[] = {
#define BUILTIN_CONST(id, name, value) value,
#include "lang/globals.def"
};

// True when every return is a direct child of the body block (no early exits to eliminate).
inline bool returns_only_at_top(const Stmt& body) {
    for (const auto& s : body.body)
        if (s->kind != StmtKind::Return && contains_return(*s)) return false;
    return true;
}

class Lowerer {
  public:
    Lowerer(const MaterialDecl& m, MathPolicy literals) : mat_(m), literals_(literals) {}

    Module run() {
        mod_.material = mat_.name;
        mod_.loc = mat_.name_span;
        for (const auto& p : mat_.params) {
            mod_.params.push_back(
                {p->name, p->type, p->def, p->lo, p->hi, p->doc, p->name_span, p->is_color});
            if (p->lo && p->type != Type::Int) mod_.params.back().lo = round_to(*p->lo, MathPolicy::Exact);
            if (p->hi && p->type != Type::Int) mod_.params.back().hi = round_to(*p->hi, MathPolicy::Exact);
        }
        const FuncDecl* entry = nullptr;
        for (const auto& f : mat_.funcs)
            if ((f->name == "brdf" && f->args.size() == 3) || (f->name == "surface" && f->args.empty()))
                entry = f.get();
        assert(entry);
        mod_.form = entry->name == "brdf" ? MaterialForm::Brdf : MaterialForm::Surface;
        mod_.entry = func_index(entry);
        drain();
        // after everything the entry reaches, so that those functions keep their indices
        if (mod_.form == MaterialForm::Brdf) { // sema checked the signatures and that both are there
            const FuncDecl *sample = nullptr, *pdf = nullptr;
            for (const auto& f : mat_.funcs) {
                if (f->name == "sample_brdf" && f->args.size() == 3) sample = f.get();
                if (f->name == "pdf_brdf" && f->args.size() == 3) pdf = f.get();
            }
            if (sample && pdf) {
                mod_.sample_fn = func_index(sample);
                mod_.pdf_fn = func_index(pdf);
            }
        }
        drain();
        for (int e : {mod_.entry, mod_.sample_fn, mod_.pdf_fn})
            if (e >= 0) init_global_vars(e);
        for (auto& f : funcs_) mod_.functions.push_back(std::move(f));
        return std::move(mod_);
    }

  private:
    void drain() {
        while (!pending_.empty()) {
            auto [f, col] = pending_.back();
            pending_.pop_back();
            lower_function(*f, index_[{f, col}], col);
        }
    }

    // A non-const global the module uses: its index in Module::global_vars.
    int global_index(const ConstDecl* g) {
        auto [it, fresh] = global_index_.emplace(g, static_cast<int>(mod_.global_vars.size()));
        if (fresh) {
            global_decls_.push_back(g);
            const int cols = is_matrix(g->var.type) ? mat_dim(g->var.type) : 1; // a matrix: its columns
            if (g->var.array_len)                                               // an array: its elements
                for (int k = 0; k < g->var.array_len; ++k)
                    mod_.global_vars.push_back({g->var.name + "[" + std::to_string(k) + "]", g->var.type});
            else if (const StructDecl* s = g->var.strct) // a struct: its leaves
                for (size_t i = 0; i < s->leaves.size(); ++i)
                    mod_.global_vars.push_back({g->var.name + "." + s->leaf_names[i], s->leaves[i]});
            else
                for (int c = 0; c < cols; ++c)
                    mod_.global_vars.push_back({g->var.name, cols == 1 ? g->var.type : vec_type(cols)});
        }
        return it->second;
    }
    // An entry function starts by storing every global's initial value (prepended to its body).
    void init_global_vars(int idx) {
        if (global_decls_.empty()) return;
        fn_ = &funcs_[idx];
        Region init;
        cur_ = &init;
        for (const ConstDecl* decl : global_decls_) {
            if (!decl) continue; // an out parameter's slot: stored before it is read
            const ConstDecl& g = *decl;
            const int k = global_index_.at(decl);
            if (g.var.array_len) { // its constructor of constants, or zeros
                std::vector<ValueId> init = g.var.init ? array_values(*g.var.init) : std::vector<ValueId>{};
                for (int e = 0; !g.var.init && e < g.var.array_len; ++e)
                    init.push_back(konst(Constant::zero(g.var.type), g.var.name_span));
                store_struct(-1 - k, init, g.var.name_span);
                continue;
            }
            if (g.var.strct) {
                store_struct(-1 - k,
                             g.var.init ? svalues(*g.var.init) : zero_leaves(*g.var.strct, g.var.name_span),
                             g.var.name_span);
                continue;
            }
            if (is_matrix(g.var.type)) { // its constant initializer, lowered here
                store_matrix(-1 - k, g.var.init ? mexpr(*g.var.init) : mx(g.var.name_span).zero(g.var.type),
                             g.var.name_span);
                continue;
            }
            emit(Op::StoreGlobalVar, Type::Void, {konst(g.value, g.var.name_span)}, k, g.var.name_span);
        }
        auto& body = fn_->body.insts;
        body.insert(body.begin(), std::make_move_iterator(init.insts.begin()),
                    std::make_move_iterator(init.insts.end()));
        fn_ = nullptr;
        cur_ = nullptr;
    }

    // The slot through which out / inout parameter k of f passes its final value back: a global
    // variable no entry initialises, stored by the callee just before its `ret` and loaded by the
    // caller just after the call (no recursion: one slot per parameter suffices). The inline pass
    // makes it a local like any global, and promote forwards the store to the load.
    // A struct parameter has a slot per leaf, a matrix one per column; k = kReturnSlot: a struct
    // result's slots.
    static constexpr size_t kReturnSlot = ~size_t{0};
    int out_slot(const FuncDecl* f, size_t k) {
        auto [it, fresh] = out_slots_.emplace(std::pair{f, k}, static_cast<int>(mod_.global_vars.size()));
        if (fresh) {
            const bool ret = k == kReturnSlot;
            const std::string name = funcs_[func_index(f)].name + "." + (ret ? "return" : f->args[k].name);
            const StructDecl* s = ret ? f->ret_strct : f->args[k].strct;
            const int cols = ret ? 0 : mat_dim(f->args[k].type);
            for (size_t i = 0; i < (s ? s->leaves.size() : cols ? size_t(cols) : 1); ++i) {
                global_decls_.push_back(nullptr);
                mod_.global_vars.push_back(s      ? Var{name + "." + s->leaf_names[i], s->leaves[i]}
                                           : cols ? Var{name + "." + std::to_string(i), vec_type(cols)}
                                                  : Var{name, f->args[k].type});
            }
        }
        return it->second;
    }
    void store_out_params(Span loc) {
        for (size_t k = 0; k < func_->args.size(); ++k)
            if (copies_out(func_->args[k].qual))
                for (int i = 0; i < leaf_count(func_->args[k]); ++i)
                    emit(Op::StoreGlobalVar, Type::Void, {load(arg_vars_[k] + i, loc)},
                         out_slot(func_, k) + i, loc);
    }
    // the IR values of a parameter: a struct's leaves, a matrix's columns, or one
    static int leaf_count(const FuncArg& a) {
        return a.strct ? static_cast<int>(a.strct->leaves.size()) : std::max(1, mat_dim(a.type));
    }

    // A function returning a matrix is lowered once per column `col`, each copy returning that column.
    int func_index(const FuncDecl* f, int col = 0) {
        auto it = index_.find({f, col});
        if (it != index_.end()) return it->second;
        int idx = static_cast<int>(funcs_.size());
        std::string name = is_matrix(f->ret) ? f->name + ".col" + std::to_string(col) : f->name;
        for (const auto& g : funcs_)
            if (g.name == name) name = f->name + "#" + std::to_string(idx);
        funcs_.emplace_back(); // a deque: fn_ stays valid while calls add functions
        funcs_[idx].name = name;
        index_[{f, col}] = idx;
        pending_.push_back({f, col});
        return idx;
    }

    // ---- emission helpers ----
    ValueId emit(Op op, Type t, std::vector<ValueId> args, int imm = 0, Span loc = {}) {
        Inst i;
        i.op = op;
        i.type = t;
        i.args = std::move(args);
        i.imm = imm;
        i.loc = loc;
        if (t != Type::Void) i.result = fn_->new_value(t);
        cur_->insts.push_back(std::move(i));
        return cur_->insts.back().result;
    }
    ValueId konst(Constant c, Span loc = {}) {
        c = round_to(c, literals_);
        Inst i;
        i.op = Op::Const;
        i.type = c.type;
        i.konst = c;
        i.loc = loc;
        i.result = fn_->new_value(c.type);
        cur_->insts.push_back(std::move(i));
        return cur_->insts.back().result;
    }
    int new_var(const std::string& name, Type t) {
        if (is_matrix(t)) { // its columns, in consecutive variables
            for (int c = 0; c < mat_dim(t); ++c) fn_->vars.push_back({name, vec_type(mat_dim(t))});
            return static_cast<int>(fn_->vars.size()) - mat_dim(t);
        }
        fn_->vars.push_back({name, t});
        return static_cast<int>(fn_->vars.size() - 1);
    }
    void store(int var, ValueId v, Span loc = {}) { emit(Op::Store, Type::Void, {v}, var, loc); }
    ValueId load(int var, Span loc = {}) { return emit(Op::Load, fn_->vars[var].type, {}, var, loc); }
    ValueId splat_to(ValueId v, Type t, Span loc) {
        if (fn_->type_of(v) == t || !is_any_vector(t) || width(fn_->type_of(v)) != 1) return v;
        return emit(Op::Splat, t, {v}, 0, loc);
    }
    // Builds `body` into region `r` of `inst` (a local Inst, so the parent region is untouched).
    template <class F> void in_region(Inst& inst, int r, F&& body) {
        Region* saved = cur_;
        cur_ = &inst.regions[r];
        body();
        cur_ = saved;
    }
    void push(Inst inst) { cur_->insts.push_back(std::move(inst)); }
    Inst make_control(Op op, int nregions, Span loc) {
        Inst i;
        i.op = op;
        i.loc = loc;
        i.regions.resize(nregions);
        return i;
    }

    // ---- functions ----
    void lower_function(const FuncDecl& f, int idx, int col) {
        Function& fn = funcs_[idx];
        fn_ = &fn;
        func_ = &f;
        fn.ret = f.ret_strct        ? Type::Void
                 : is_matrix(f.ret) ? vec_type(mat_dim(f.ret))
                                    : f.ret; // a struct: slots
        ret_col_ = is_matrix(f.ret) ? col : -1;
        fn.loc = f.name_span;
        fn.values.assign(1, Type::Void);
        arg_vars_.assign(f.args.size(), -1);
        arg_value_.clear();
        for (const auto& a : f.args) { // a matrix argument is its columns, a struct's its leaves
            const int cols = is_matrix(a.type) ? mat_dim(a.type) : leaf_count(a);
            for (int c = 0; c < cols; ++c) {
                fn.arg_names.push_back(a.strct     ? a.name + "." + a.strct->leaf_names[c]
                                       : cols == 1 ? a.name
                                                   : a.name + "." + std::to_string(c));
                ValueId v = fn.new_value(a.strct ? a.strct->leaves[c] : cols == 1 ? a.type : vec_type(cols));
                if (c == 0) arg_value_.push_back(v);
            }
        }
        vars_.clear();
        cur_ = &fn.body;
        for (size_t k = 0; k < f.args.size(); ++k)
            if (f.args[k].assigned || is_matrix(f.args[k].type) || copies_out(f.args[k].qual)) {
                arg_vars_[k] = f.args[k].strct ? struct_var(f.args[k].name, *f.args[k].strct)
                                               : new_var(f.args[k].name, f.args[k].type);
                const int cols = is_matrix(f.args[k].type) ? mat_dim(f.args[k].type) : leaf_count(f.args[k]);
                for (int c = 0; c < cols; ++c) store(arg_vars_[k] + c, arg_value_[k] + c);
            }
        simple_ = returns_only_at_top(*f.body);
        ret_var_ = flag_var_ = -1;
        if (!simple_) {
            flag_var_ = new_var("returned", Type::Bool);
            store(flag_var_, konst(Constant::b(false)));
            if (fn.ret != Type::Void) {
                ret_var_ = new_var("result", fn.ret);
                store(ret_var_, konst(Constant::zero(fn.ret)));
            }
        }
        loop_depth_ = 0;
        bool ended = stmt_list(f.body->body, 0);
        if (!ended || !simple_) {
            store_out_params(f.body->span);
            if (ret_var_ >= 0)
                emit(Op::Ret, Type::Void, {load(ret_var_)}, 0, f.body->span);
            else
                emit(Op::Ret, Type::Void, {}, 0, f.body->span);
        }
        fn_ = nullptr;
    }

    // Lowers list[from..]; returns true when the list ended the function (a `ret` was emitted).
    bool stmt_list(const std::vector<StmtPtr>& list, size_t from) {
        for (size_t i = from; i < list.size(); ++i) {
            const Stmt& s = *list[i];
            if (s.kind == StmtKind::Return) {
                ret_stmt(s);
                return simple_ && loop_depth_ == 0 && cur_ == &fn_->body;
            }
            if (s.kind == StmtKind::Break || s.kind == StmtKind::Continue) {
                emit(s.kind == StmtKind::Break ? Op::Break : Op::Continue, Type::Void, {}, 0, s.span);
                return false; // the rest of the list is unreachable
            }
            // `if (c) { ...return } rest` is `if (c) { ...return } else { rest }`: no flag needed
            if (!simple_ && s.kind == StmtKind::If && i + 1 < list.size() &&
                (always_returns(*s.then_s) || (s.else_s && always_returns(*s.else_s)))) {
                bool then_returns = always_returns(*s.then_s);
                ValueId c = expr(*s.value);
                Inst inst = make_control(Op::If, 2, s.span);
                inst.args = {c};
                in_region(inst, 0, [&] {
                    block(*s.then_s);
                    if (!then_returns) stmt_list(list, i + 1);
                });
                in_region(inst, 1, [&] {
                    if (s.else_s) block(*s.else_s);
                    if (then_returns) stmt_list(list, i + 1);
                });
                push(std::move(inst));
                return false;
            }
            stmt(s);
            // Inside a loop a return breaks out by itself, unless it sits in an inner loop: then the flag
            // is tested after that loop, even after the last statement, or this loop would go on.
            // Outside loops, the rest of the list runs only while the flag is clear.
            bool guard =
                loop_depth_ > 0 ? returns_from_inner_loop(s) : contains_return(s) && i + 1 < list.size();
            if (!simple_ && guard) {
                ValueId flag = load(flag_var_);
                if (loop_depth_ > 0) {
                    Inst inst = make_control(Op::If, 2, s.span);
                    inst.args = {flag};
                    in_region(inst, 0, [&] { emit(Op::Break, Type::Void, {}); });
                    push(std::move(inst));
                } else {
                    ValueId go_on = emit(Op::Not, Type::Bool, {flag});
                    Inst inst = make_control(Op::If, 2, s.span);
                    inst.args = {go_on};
                    in_region(inst, 0, [&] { stmt_list(list, i + 1); });
                    push(std::move(inst));
                    return false;
                }
            }
        }
        return false;
    }

    void ret_stmt(const Stmt& s) {
        if (func_->ret_strct) { // into the return slots; the IR function returns nothing
            const std::vector<ValueId> leaves = svalues(*s.value);
            for (size_t i = 0; i < leaves.size(); ++i)
                emit(Op::StoreGlobalVar, Type::Void, {leaves[i]},
                     out_slot(func_, kReturnSlot) + static_cast<int>(i), s.span);
        }
        ValueId v = !s.value || func_->ret_strct ? 0
                    : ret_col_ >= 0              ? mexpr(*s.value).v[ret_col_]
                                                 : expr(*s.value);
        if (simple_ && loop_depth_ == 0 && cur_ == &fn_->body) {
            store_out_params(s.span);
            emit(Op::Ret, Type::Void, v ? std::vector<ValueId>{v} : std::vector<ValueId>{}, 0, s.span);
            return;
        }
        if (ret_var_ >= 0) store(ret_var_, v, s.span);
        store(flag_var_, konst(Constant::b(true)), s.span);
        if (loop_depth_ > 0) emit(Op::Break, Type::Void, {}, 0, s.span);
    }

    // The body of an if / loop: a block, or a single statement such as `if (c) return x;`.
    void block(const Stmt& s) {
        if (s.kind == StmtKind::Block)
            stmt_list(s.body, 0);
        else if (s.kind == StmtKind::Return)
            ret_stmt(s);
        else if (s.kind == StmtKind::Break || s.kind == StmtKind::Continue)
            emit(s.kind == StmtKind::Break ? Op::Break : Op::Continue, Type::Void, {}, 0, s.span);
        else
            stmt(s);
    }

    void stmt(const Stmt& s) {
        switch (s.kind) {
        case StmtKind::Empty: break;
        case StmtKind::Block: stmt_list(s.body, 0); break;
        case StmtKind::Var:
            for (const auto& v : s.vars) {
                if (v->array_len) {
                    array_var(*v);
                    continue;
                }
                if (v->strct) {
                    const int var = struct_var(v->name, *v->strct);
                    vars_[v.get()] = var;
                    store_struct(var, v->init ? svalues(*v->init) : zero_leaves(*v->strct, v->name_span),
                                 v->name_span);
                    continue;
                }
                int var = new_var(v->name, v->type);
                vars_[v.get()] = var;
                if (is_matrix(v->type)) {
                    store_matrix(var, v->init ? mexpr(*v->init) : mx(v->name_span).zero(v->type),
                                 v->name_span);
                    continue;
                }
                store(var, v->init ? expr(*v->init) : konst(Constant::zero(v->type)), v->name_span);
            }
            break;
        case StmtKind::Assign: assign(*s.target, s.op, s.value.get(), s.span); break;
        case StmtKind::IncDec:
            assign(*s.target, s.op == Tok::PlusPlus ? Tok::PlusEq : Tok::MinusEq, nullptr, s.span);
            break;
        case StmtKind::Expr: // pure, unless it calls a function that writes a global or an argument
            if ((s.value->kind == ExprKind::Call && s.value->ref == RefKind::UserFunc &&
                 s.value->func->writes_globals) ||
                call_copies_out(*s.value))
                expr(*s.value);
            break;
        case StmtKind::If: {
            ValueId c = expr(*s.value);
            Inst inst = make_control(Op::If, 2, s.span);
            inst.args = {c};
            in_region(inst, 0, [&] { block(*s.then_s); });
            if (s.else_s) in_region(inst, 1, [&] { block(*s.else_s); });
            push(std::move(inst));
            break;
        }
        case StmtKind::For: {
            if (s.init) stmt(*s.init);
            Inst inst = make_control(Op::Loop, 2, s.span);
            inst.imm = static_cast<int32_t>(s.trip_count);
            ++loop_depth_;
            in_region(inst, 0, [&] {
                exit_unless(*s.value);
                block(*s.loop_body);
            });
            in_region(inst, 1, [&] { stmt(*s.step); });
            --loop_depth_;
            push(std::move(inst));
            break;
        }
        case StmtKind::While: { // the IR loop of `for`; a do-while tests in the latch, where `continue` goes
            Inst inst = make_control(Op::Loop, 2, s.span);
            inst.imm = static_cast<int32_t>(s.trip_count);
            ++loop_depth_;
            in_region(inst, 0, [&] {
                if (!s.is_do_while) exit_unless(*s.value);
                block(*s.loop_body);
            });
            in_region(inst, 1, [&] {
                if (s.is_do_while) exit_unless(*s.value);
            });
            --loop_depth_;
            push(std::move(inst));
            break;
        }
        case StmtKind::ForLights: {
            Inst inst = make_control(Op::ForeachLight, 1, s.span);
            ++loop_depth_;
            in_region(inst, 0, [&] { block(*s.loop_body); });
            --loop_depth_;
            push(std::move(inst));
            break;
        }
        case StmtKind::Break:
        case StmtKind::Continue:
        case StmtKind::Return: assert(false && "handled by stmt_list / rejected by sema"); break;
        }
    }

    // `if (!cond) break;`: a loop's exit test
    void exit_unless(const Expr& cond) {
        ValueId c = expr(cond);
        ValueId stop = emit(Op::Not, Type::Bool, {c});
        Inst exit = make_control(Op::If, 2, cond.span);
        exit.args = {stop};
        in_region(exit, 0, [&] { emit(Op::Break, Type::Void, {}); });
        push(std::move(exit));
    }

    // target op= value (value null: ++/--)
    void assign(const Expr& target, Tok op, const Expr* value, Span loc) {
        if (target.type == Type::Struct) { // a whole struct or a struct field (sema: `=` only)
            store_struct(*place_of(target), svalues(*value), loc);
            return;
        }
        if (const Expr* root = matrix_root(target); root || (value && is_matrix(value->type))) {
            assign_matrix(target, root, op, value, loc);
            return;
        }
        if (target.array_len) { // a whole array (sema: `=` only)
            store_array(target, array_values(*value), loc);
            return;
        }
        ValueId v;
        if (op == Tok::Eq) {
            v = expr(*value);
        } else {
            ValueId cur = expr(target);
            Type t = target.type;
            ValueId rhs = value ? expr(*value)
                                : konst(Constant::splat(is_int_based(t) ? Type::Int : Type::Float, 1), loc);
            rhs = splat_to(rhs, t, loc);
            v = emit(binary_op(op), t, {cur, rhs}, 0, loc);
        }
        store_place(target, v, loc);
    }
    // Stores v into an l-value: a variable, a swizzle or component of one, an array element (a dynamic
    // index's value may be given: an out argument's is taken before the call).
    void store_place(const Expr& target, ValueId v, Span loc, ValueId dyn_index = 0) {
        if (is_field(target)) { // s.a = v
            store_to(*place_of(target), v, loc);
            return;
        }
        const Expr& base = target.kind == ExprKind::Name ? target : *target.args[0];
        if (is_field(base)) { // s.a.xy = v, s.a[i] = v
            write_back(target, *place_of(base), v, loc, dyn_index);
            return;
        }
        if (base.kind == ExprKind::Index && base.args[0]->array_len) { // a[i].xy = v, a[i][j] = v
            store_into_element(target, v, loc, dyn_index);
            return;
        }
        if (base.array_len) {
            store_element(target, v, loc, dyn_index);
            return;
        }
        write_back(target, var_of(base), v, loc, dyn_index);
    }
    // Stores v into target, a variable `var` or a part of it (a swizzle, a component).
    void write_back(const Expr& target, int var, ValueId v, Span loc, ValueId dyn_index = 0) {
        const Expr& base = target.kind == ExprKind::Name ? target : *target.args[0];
        if (target.kind == ExprKind::Name) {
            store_to(var, v, loc);
            return;
        }
        ValueId whole = load_from(var, loc);
        if (target.kind == ExprKind::Member) {
            store_to(var, emit(Op::Insert, base.type, {whole, v}, target.index, loc), loc);
        } else if (const Expr& idx = *target.args[1]; idx.kind == ExprKind::IntLit) {
            int comp = static_cast<int>(idx.ival);
            store_to(var, emit(Op::Insert, base.type, {whole, v}, make_swizzle(&comp, 1), loc), loc);
        } else {
            store_to(var,
                     emit(Op::InsertDyn, base.type, {whole, dyn_index ? dyn_index : expr(idx), v}, 0, loc),
                     loc);
        }
    }
    void store_to(int place, ValueId v, Span loc) {
        if (place >= 0)
            store(place, v, loc);
        else
            emit(Op::StoreGlobalVar, Type::Void, {v}, -1 - place, loc);
    }
    ValueId load_from(int place, Span loc) {
        if (place >= 0) return load(place, loc);
        return emit(Op::LoadGlobalVar, mod_.global_vars[static_cast<size_t>(-1 - place)].type, {}, -1 - place,
                    loc);
    }

    // A place to store to: a variable of the function (>= 0) or global variable k (-1 - k).
    int var_of(const Expr& name) {
        if (name.ref == RefKind::GlobalVar) return -1 - global_index(name.konst);
        if (name.ref == RefKind::Local) return vars_.at(name.local);
        assert(name.ref == RefKind::Arg);
        return arg_vars_[name.index];
    }

    // ---- matrices: N column variables; the operations are MatrixEmitter's (lang/lower_matrix.h) ----
    MatrixEmitter mx(Span loc);
    int matrix_var(const Expr& name);
    static int column_place(int place, int c);
    MatValue load_matrix(int place, Type t, Span loc);
    void store_matrix(int place, const MatValue& m, Span loc);
    std::pair<ValueId, std::optional<int>> matrix_index(const Expr& idx);
    MatValue operand(const Expr& e);
    std::vector<MatValue> operands(const Expr& e);
    MatValue mexpr(const Expr& e);
    MatValue matrix_call(const Expr& e);
    ValueId matrix_operation(const Expr& e);
    ValueId mexpr_binary_value(const Expr& e);
    static const Expr* matrix_root(const Expr& t);
    void assign_matrix(const Expr& target, const Expr* root, Tok op, const Expr* value, Span loc);

    // ---- expressions ----
    ValueId expr(const Expr& e) {
        assert(!is_matrix(e.type)); // mexpr's
        if (ValueId v = matrix_operation(e)) return v;
        switch (e.kind) {
        case ExprKind::IntLit: return konst(Constant::i(e.ival), e.span);
        case ExprKind::FloatLit: return konst(Constant::f(e.fval), e.span);
        case ExprKind::BoolLit: return konst(Constant::b(e.bval), e.span);
        case ExprKind::Name: return name(e);
        case ExprKind::Convert: {
            ValueId v = expr(*e.args[0]);
            if (width(e.type) > 1 && width(fn_->type_of(v)) == 1)
                return emit(Op::Splat, e.type, {v}, 0, e.span);
            return emit(Op::Convert, e.type, {v}, 0, e.span);
        }
        case ExprKind::Unary: {
            ValueId v = expr(*e.args[0]);
            if (e.op == Tok::Plus) return v;
            return emit(e.op == Tok::Minus ? Op::Neg : Op::Not, e.type, {v}, 0, e.span);
        }
        case ExprKind::Binary: {
            if (e.args[0]->type == Type::Struct) return struct_equal(e);
            ValueId a = expr(*e.args[0]);
            ValueId b = expr(*e.args[1]);
            return emit(binary_op(e.op), e.type, {a, b}, 0, e.name_span);
        }
        case ExprKind::Ternary: {
            ValueId c = expr(*e.args[0]);
            ValueId a = expr(*e.args[1]);
            ValueId b = expr(*e.args[2]);
            return emit(Op::Select, e.type, {c, a, b}, 0, e.span);
        }
        case ExprKind::Call: return call(e);
        case ExprKind::Member:
            if (is_field(e)) return struct_field(e);
            if (e.ref == RefKind::LightField) return emit(Op::LightField, e.type, {}, e.index, e.span);
            if (e.name == "length()") return konst(Constant::i(e.index), e.span);
            return emit(Op::Swizzle, e.type, {expr(*e.args[0])}, e.index, e.span);
        case ExprKind::Index: {
            if (e.args[0]->array_len) return load_element(e);
            ValueId v = expr(*e.args[0]);
            const Expr& idx = *e.args[1];
            if (idx.kind == ExprKind::IntLit) {
                int comp = static_cast<int>(idx.ival);
                return emit(Op::Swizzle, e.type, {v}, make_swizzle(&comp, 1), e.span);
            }
            return emit(Op::ExtractDyn, e.type, {v, expr(idx)}, 0, e.span);
        }
        }
        return 0;
    }

    ValueId name(const Expr& e) {
        switch (e.ref) {
        case RefKind::Local: return load(vars_.at(e.local), e.span);
        case RefKind::Arg:
            if (arg_vars_[e.index] >= 0) return load(arg_vars_[e.index], e.span);
            return arg_value_[e.index];
        case RefKind::MaterialParam: {
            int idx = 0;
            for (size_t i = 0; i < mat_.params.size(); ++i)
                if (mat_.params[i].get() == e.param) idx = static_cast<int>(i);
            return emit(Op::Param, e.type, {}, idx, e.span);
        }
        case RefKind::Const: return konst(e.konst->value, e.span);
        case RefKind::GlobalVar: return load_from(var_of(e), e.span);
        case RefKind::BuiltinConst: return konst(Constant::f(kBuiltinConstValues[e.index]), e.span);
        case RefKind::Global: return emit(Op::Global, e.type, {}, e.index, e.span);
        default: assert(false); return 0;
        }
    }

    ValueId call(const Expr& e) {
        if (call_copies_out(e)) return call_with_out_args(e);
        std::vector<ValueId> args;
        for (const auto& a : e.args) push_arg(args, *a);
        if (e.ref == RefKind::Constructor) {
            if (is_scalar(e.type)) {
                if (fn_->type_of(args[0]) == e.type) return args[0];
                return emit(Op::Convert, e.type, {args[0]}, 0, e.span);
            }
            // every argument converted to the vector's component type, per component (ivec3(v)
            // truncates, bvec3(v) is v != 0, vec3(b) is 0 or 1)
            const Type comp = scalar_of(e.type);
            for (auto& a : args)
                if (const Type at = fn_->type_of(a); scalar_of(at) != comp)
                    a = emit(Op::Convert, vector_of(comp, width(at)), {a}, 0, e.span);
            if (args.size() == 1 && width(fn_->type_of(args[0])) == 1)
                return emit(Op::Splat, e.type, {args[0]}, 0, e.span);
            if (args.size() == 1) {
                if (fn_->type_of(args[0]) == e.type) return args[0];
                int comps[4] = {0, 1, 2, 3};
                return emit(Op::Swizzle, e.type, {args[0]}, make_swizzle(comps, width(e.type)), e.span);
            }
            return emit(Op::Construct, e.type, args, 0, e.span);
        }
        if (e.ref == RefKind::Builtin) {
            const BuiltinOverload& b = builtin(e.index);
            if (op_info(b.op).flags & CW)
                for (auto& a : args) a = splat_to(a, b.ret, e.span);
            order_operands(b, args);
            return emit(b.op, b.ret, args, 0, e.span);
        }
        assert(e.ref == RefKind::UserFunc);
        return emit(Op::Call, e.strct ? Type::Void : e.type, args, func_index(e.func),
                    e.span); // a struct: slots
    }

    // A call that writes arguments: `in` and `inout` arguments are evaluated (an `out` one passes 0,
    // the value an out parameter starts from), then the call, then each out / inout argument gets its
    // parameter's final value, in parameter order (GLSL's copy-out). modf and frexp: two pure ops, the
    // value and the out argument's (builtins.def).
    ValueId call_with_out_args(const Expr& e) {
        const std::vector<ParamQual> quals = call_quals(e);
        std::vector<ValueId> args, dyn(e.args.size(), 0);
        for (size_t k = 0; k < e.args.size(); ++k) {
            const Expr& a = *e.args[k];
            if (copies_out(quals[k]) && a.kind == ExprKind::Index && a.args[1]->kind != ExprKind::IntLit)
                dyn[k] = expr(*a.args[1]); // the place is decided before the call, as in GLSL
            if (quals[k] == ParamQual::Out && a.strct)
                for (ValueId z : zero_leaves(*a.strct, a.span)) args.push_back(z);
            else if (quals[k] == ParamQual::Out && is_matrix(a.type))
                for (ValueId z : mx(a.span).zero(a.type).v) args.push_back(z);
            else if (quals[k] == ParamQual::Out)
                args.push_back(e.ref == RefKind::Builtin ? 0 : konst(Constant::zero(a.type), a.span));
            else
                push_arg(args, a);
        }
        if (e.ref == RefKind::Builtin) {
            const BuiltinOverload& b = builtin(e.index);
            args.pop_back(); // the out argument, last
            ValueId part = emit(b.out_op, fn_->type_of(args[0]), args, 0, e.span);
            if (fn_->type_of(part) != b.args.back())
                part = emit(Op::Convert, b.args.back(), {part}, 0, e.span);
            ValueId v = emit(b.op, b.ret, args, 0, e.span);
            store_place(*e.args.back(), part, e.args.back()->span, dyn.back());
            return v;
        }
        ValueId v = emit(Op::Call, e.strct ? Type::Void : e.type, args, func_index(e.func), e.span);
        for (size_t k = 0; k < e.args.size(); ++k)
            if (copies_out(quals[k]) && e.args[k]->strct) { // a struct: its leaves, from its slots
                const Expr& a = *e.args[k];
                std::vector<ValueId> back;
                for (size_t i = 0; i < a.strct->leaves.size(); ++i)
                    back.push_back(emit(Op::LoadGlobalVar, a.strct->leaves[i], {},
                                        out_slot(e.func, k) + static_cast<int>(i), a.span));
                store_struct(*place_of(a), back, a.span);
            } else if (copies_out(quals[k]) && is_matrix(e.args[k]->type)) { // its columns
                const Expr& a = *e.args[k];
                MatValue back{a.type, {}};
                for (int c = 0; c < mat_dim(a.type); ++c)
                    back.v.push_back(emit(Op::LoadGlobalVar, vec_type(mat_dim(a.type)), {},
                                          out_slot(e.func, k) + c, a.span));
                store_matrix(var_of(a), back, a.span);
            } else if (copies_out(quals[k])) {
                const Expr& a = *e.args[k];
                ValueId back = emit(Op::LoadGlobalVar, a.type, {}, out_slot(e.func, k), a.span);
                store_place(a, back, a.span, dyn[k]);
            }
        return v;
    }

    // ---- structs: one variable, argument or slot per leaf (lang/lower_struct.cpp) ----
    int struct_var(const std::string& name, const StructDecl& s);
    std::vector<ValueId> zero_leaves(const StructDecl& s, Span loc);
    void store_struct(int place, const std::vector<ValueId>& v, Span loc);
    std::optional<int> place_of(const Expr& e); // a struct's or a field's first variable / global
    std::vector<ValueId> svalues(const Expr& e);
    ValueId struct_field(const Expr& e);
    ValueId struct_equal(const Expr& e);
    void push_arg(std::vector<ValueId>& args, const Expr& a); // a matrix's columns, a struct's leaves
    static bool is_field(const Expr& e) {
        return e.kind == ExprKind::Member && e.args[0]->type == Type::Struct;
    }

    // ---- fixed-size arrays: one variable per element, vars_ naming the first ----
    void array_var(const VarDecl& v);
    std::vector<ValueId> array_values(const Expr& e);
    void store_array(const Expr& target, const std::vector<ValueId>& v, Span loc);
    int array_place(const Expr& a);
    ValueId load_element(const Expr& e);
    void store_element(const Expr& target, ValueId v, Span loc, ValueId dyn_index);
    void store_into_element(const Expr& target, ValueId v, Span loc, ValueId dyn_index);

    const MaterialDecl& mat_;
    Module mod_;
    std::deque<Function> funcs_;
    std::map<std::pair<const FuncDecl*, int>, int> index_; // (function, column it returns if a matrix)
    std::vector<std::pair<const FuncDecl*, int>> pending_;
    std::map<const ConstDecl*, int> global_index_;
    std::vector<const ConstDecl*> global_decls_; // Module::global_vars, in order (null: an out slot)
    std::map<std::pair<const FuncDecl*, size_t>, int> out_slots_;
    const FuncDecl* func_ = nullptr; // the function being lowered
    Function* fn_ = nullptr;
    Region* cur_ = nullptr;
    std::map<const VarDecl*, int> vars_;
    std::vector<int> arg_vars_;
    std::vector<ValueId> arg_value_; // each source argument's value (a matrix: its first column's)
    int ret_col_ = -1;               // a function returning a matrix: the column this copy returns
    bool simple_ = true;
    MathPolicy literals_; // how float literals and builtin constants are rounded
    int ret_var_ = -1, flag_var_ = -1;
    int loop_depth_ = 0;
};

} // namespace lobe::lowering
