// Sema over the call graph: recursion, what brdf may reach, and the budgets a material's calls
// must keep before any pass runs (inlined size, loop iterations; docs/limits.md).
#include <algorithm>
#include <functional>
#include <map>

#include "lang/sema_impl.h"

namespace lobe {

namespace {

// Calls on_stmt / on_expr for each child statement and expression of s that is present.
template <class OnStmt, class OnExpr> void for_each_child(const Stmt& s, OnStmt&& on_stmt, OnExpr&& on_expr) {
    for (const auto& b : s.body)
        if (b) on_stmt(*b);
    for (const auto& v : s.vars)
        if (v->init) on_expr(*v->init);
    if (s.target) on_expr(*s.target);
    if (s.value) on_expr(*s.value);
    for (const StmtPtr* c : {&s.then_s, &s.else_s, &s.init, &s.step, &s.loop_body})
        if (*c) on_stmt(**c);
}

// The first call of `to` inside an expression / statement (for diagnostics about call edges).
const Expr* find_call(const Expr& e, const FuncDecl* to) {
    if (e.kind == ExprKind::Call && e.ref == RefKind::UserFunc && e.func == to) return &e;
    for (const auto& a : e.args)
        if (const Expr* r = find_call(*a, to)) return r;
    return nullptr;
}
const Expr* find_call(const Stmt& s, const FuncDecl* to) {
    const Expr* r = nullptr;
    for_each_child(
        s, [&](const Stmt& c) { r = r ? r : find_call(c, to); },
        [&](const Expr& e) { r = r ? r : find_call(e, to); });
    return r;
}
Span call_site(const FuncDecl& from, const FuncDecl* to) {
    const Expr* e = from.body ? find_call(*from.body, to) : nullptr;
    return e ? e->name_span : from.name_span;
}

using Size = unsigned long long;
Size add_sat(Size a, Size b) {
    return a > kMaxInlinedNodes * 4 - b ? kMaxInlinedNodes * 4 : a + b;
}

// Nodes of one function's own code; calls to user functions are returned in `calls` (one entry
// per call site), to be replaced by the callee's inlined size.
struct NodeCount {
    Size nodes = 0;
    std::vector<const FuncDecl*> calls;
    void expr(const Expr& e) {
        ++nodes;
        if (e.kind == ExprKind::Call && e.ref == RefKind::UserFunc && e.func) // a matN: N calls (lowering)
            for (int k = 0; k < std::max(1, mat_dim(e.type)); ++k) calls.push_back(e.func);
        for (const auto& a : e.args) expr(*a);
    }
    void stmt(const Stmt& s) {
        ++nodes;
        for_each_child(
            s, [&](const Stmt& c) { stmt(c); }, [&](const Expr& e) { expr(e); });
    }
};

// (LoopCount walks the children itself: how often each runs depends on which child it is.)
// Loop iterations of one function's own code per call (as lang/pipeline.h's loop_iterations counts
// them on the IR), and its calls with the number of times each runs.
// `work` counts every node once per time it runs (kMaxWorkPerPoint).
struct LoopCount {
    Size iters = 0, work = 0;
    std::vector<std::pair<const FuncDecl*, Size>> calls;
    static Size mul(Size a, Size b) { return b != 0 && a > kSizeCap / b ? kSizeCap : a * b; }
    static constexpr Size kSizeCap = Size(1) << 62;
    static void add_to(Size& to, Size n) { to = to > kSizeCap - n ? kSizeCap : to + n; }
    void add(Size n) { add_to(iters, n); }
    void expr(const Expr* e, Size times) {
        if (!e) return;
        add_to(work, times);
        if (e->kind == ExprKind::Call && e->ref == RefKind::UserFunc && e->func) // a matN: N calls
            calls.push_back({e->func, mul(times, Size(std::max(1, mat_dim(e->type))))});
        for (const auto& a : e->args) expr(a.get(), times);
    }
    void stmt(const Stmt* s, Size times) {
        if (!s) return;
        add_to(work, times);
        Size trips = 0;
        const bool loop =
            s->kind == StmtKind::For || s->kind == StmtKind::ForLights || s->kind == StmtKind::While;
        if (s->kind == StmtKind::For || s->kind == StmtKind::While)
            trips = Size(std::max<long long>(s->trip_count, 0));
        if (s->kind == StmtKind::ForLights) trips = 16;
        if (loop) add(mul(times, trips + 1));
        const Size inner = loop ? mul(times, trips) : times;
        for (const auto& b : s->body) stmt(b.get(), times);
        for (const auto& v : s->vars) expr(v->init.get(), times);
        expr(s->target.get(), times);
        expr(s->value.get(), loop ? mul(times, trips + 1) : times); // a loop's condition: every test
        stmt(s->then_s.get(), times);
        stmt(s->else_s.get(), times);
        stmt(s->init.get(), times);
        stmt(s->step.get(), inner);
        stmt(s->loop_body.get(), inner);
    }
};

} // namespace

// The inline pass copies every callee into its caller, so a function's inlined size is its own
// nodes plus, per call site, the callee's inlined size: exponential for functions that call the
// next one twice. It is bounded here, before any pass runs (docs/limits.md).
void Sema::check_inline_budget() {
    std::map<const FuncDecl*, Size> inlined;
    std::map<const FuncDecl*, NodeCount> own;
    std::function<Size(const FuncDecl*)> size_of = [&](const FuncDecl* f) -> Size {
        if (auto it = inlined.find(f); it != inlined.end()) return it->second;
        NodeCount& n = own[f];
        if (f->body) n.stmt(*f->body);
        Size s = n.nodes;
        for (const FuncDecl* g : n.calls) s = add_sat(s, size_of(g));
        return inlined[f] = s;
    };
    std::map<const FuncDecl*, std::pair<Size, Size>> loops; // iterations, work per call
    std::function<std::pair<Size, Size>(const FuncDecl*)> loops_of = [&](const FuncDecl* f) {
        if (auto it = loops.find(f); it != loops.end()) return it->second;
        LoopCount n;
        n.stmt(f->body.get(), 1);
        for (const auto& [g, times] : n.calls) {
            const auto [it, work] = loops_of(g);
            n.add(LoopCount::mul(times, it));
            LoopCount::add_to(n.work, LoopCount::mul(times, work));
        }
        return loops[f] = {n.iters, n.work};
    };
    for (auto& [name, m] : prog_.materials)
        for (auto& f : m->funcs) {
            if (f->name != "brdf" && f->name != "surface" && f->name != "sample_brdf" &&
                f->name != "pdf_brdf")
                continue;
            const auto [it, work] = loops_of(f.get());
            if (it <= Size(kMaxLoopIterations) && work > Size(kMaxWorkPerPoint))
                diags_.error(f->name_span,
                             "'" + f->name + "' executes " +
                                 (work >= LoopCount::kSizeCap ? "more than 2^62" : std::to_string(work)) +
                                 " operations per shading point (each loop body's size times its trips, "
                                 "nested loops multiplied, calls counted by their callee's work), beyond "
                                 "the " +
                                 std::to_string(kMaxWorkPerPoint) + " that lobe runs (docs/limits.md)");
            if (it > Size(kMaxLoopIterations))
                diags_.error(
                    f->name_span,
                    "the loops of '" + f->name + "' run " +
                        (it >= LoopCount::kSizeCap ? "more than 2^62" : std::to_string(it)) +
                        " iterations per shading point (each loop's trips and exit test, nested "
                        "loops multiplied), beyond the " +
                        std::to_string(kMaxLoopIterations) +
                        " that both back ends execute (llvmpipe stops there silently; docs/limits.md)");
            const Size s = size_of(f.get());
            if (s <= kMaxInlinedNodes) continue;
            // the callee that contributes most, to say where the growth comes from
            const FuncDecl* worst = nullptr;
            Size worst_size = 0;
            for (const FuncDecl* g : own[f.get()].calls)
                if (inlined[g] > worst_size) worst = g, worst_size = inlined[g];
            Diagnostic& d =
                diags_.error(f->name_span, "'" + f->name + "' would grow to " +
                                               (s >= kMaxInlinedNodes * 4
                                                    ? "more than " + std::to_string(kMaxInlinedNodes * 4)
                                                    : std::to_string(s)) +
                                               " nodes once its calls are inlined, beyond the limit of " +
                                               std::to_string(kMaxInlinedNodes) + " (docs/limits.md)");
            if (worst)
                Diagnostics::note(d, call_site(*f, worst),
                                  "the call to '" + worst->name + "' alone inlines " +
                                      (worst_size >= kMaxInlinedNodes * 4 ? "more than " : "") +
                                      std::to_string(worst_size) +
                                      " nodes (a function that calls another twice doubles its size)");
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
    std::map<const FuncDecl*, int> state; // 0 new, 1 on stack, 2 done
    std::vector<const FuncDecl*> path;    // the call chain being explored
    std::function<void(const FuncDecl*)> dfs = [&](const FuncDecl* f) {
        state[f] = 1;
        path.push_back(f);
        for (const FuncDecl* g : f->callees) {
            if (state[g] == 1) {
                // the cycle is path[g..f] -> g; report it at the call that closes it
                std::vector<const FuncDecl*> cycle(std::find(path.begin(), path.end(), g), path.end());
                if (cycle.size() == 1) {
                    diags_.error(call_site(*f, g),
                                 "'" + f->name + "' calls itself: lobe functions cannot be recursive");
                } else {
                    std::string chain;
                    for (const FuncDecl* c : cycle) chain += "'" + c->name + "' -> ";
                    Diagnostic& d =
                        diags_.error(call_site(*f, g), "recursive call cycle " + chain + "'" + g->name +
                                                           "': lobe functions cannot be recursive");
                    for (size_t k = 0; k + 1 < cycle.size(); ++k)
                        Diagnostics::note(d, call_site(*cycle[k], cycle[k + 1]),
                                          "'" + cycle[k]->name + "' calls '" + cycle[k + 1]->name + "' here");
                }
            } else if (state[g] == 0) {
                dfs(g);
            }
        }
        path.pop_back();
        state[f] = 2;
    };
    for (FuncDecl* f : all)
        if (state[f] == 0) dfs(f);

    for (auto& [name, m] : prog_.materials)
        for (auto& f : m->funcs) {
            if (f->name != "brdf") continue;
            // breadth first, remembering who called whom, to show the path from brdf
            std::map<const FuncDecl*, const FuncDecl*> caller = {{f.get(), nullptr}};
            std::vector<const FuncDecl*> queue = {f.get()};
            for (size_t q = 0; q < queue.size(); ++q) {
                const FuncDecl* g = queue[q];
                if (g->uses_surface_only) {
                    bool is_ambient = sm_.text(g->surface_only_span) == "ambient";
                    Diagnostic& d = diags_.error(
                        g->surface_only_span, std::string(is_ambient ? "'ambient' is" : "a light loop is") +
                                                  " only available in the surface form");
                    std::vector<const FuncDecl*> chain;
                    for (const FuncDecl* c = g; c; c = caller[c]) chain.insert(chain.begin(), c);
                    for (size_t k = 0; k + 1 < chain.size(); ++k)
                        Diagnostics::note(d, call_site(*chain[k], chain[k + 1]),
                                          "'" + chain[k]->name + "' calls '" + chain[k + 1]->name + "' here");
                    Diagnostics::note(d, f->name_span,
                                      "material '" + m->name +
                                          "' has the brdf form: the renderer sums the lights; "
                                          "write 'color surface()' to loop over them yourself");
                    break;
                }
                for (const FuncDecl* h : g->callees)
                    if (caller.emplace(h, g).second) queue.push_back(h);
            }
        }
}

void analyze(AnalyzedProgram& prog, const SourceManager& sm, Diagnostics& diags) {
    Sema s(prog, sm, diags);
    s.run();
}

} // namespace lobe
