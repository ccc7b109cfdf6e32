#include "lang/pipeline.h"

#include <stdexcept>

#include "lang/passes/clamp_output.h"
#include "lang/passes/passes.h"

namespace lobe {

namespace {
// Each loop instance's trips and exit test (iterations), and every instruction once per time it runs
// (work), nested loops multiplied; both saturate far beyond any limit instead of overflowing.
struct LoopCost {
    long long iterations = 0, work = 0;
    static constexpr long long kCap = 1LL << 50;
    static long long mul(long long a, long long b) { return b != 0 && a > kCap / b ? kCap : a * b; }
    static void add(long long& to, long long n) { to = to > kCap - n ? kCap : to + n; }
    void region(const Region& r, long long instances) {
        for (const Inst& in : r.insts) {
            add(work, instances);
            long long trips = -1;
            if (in.op == Op::Loop) trips = in.imm;
            if (in.op == Op::ForeachLight) trips = 16; // the GLSL light loop's bound (lang/glsl/interface.h)
            if (trips >= 0) {
                add(iterations, mul(instances, trips + 1));
                for (const Region& sub : in.regions) region(sub, mul(instances, trips));
            } else {
                for (const Region& sub : in.regions) region(sub, instances);
            }
        }
    }
};
LoopCost loop_cost(const Module& m) {
    LoopCost c;
    for (const Function& f : m.functions) c.region(f.body, 1);
    return c;
}
} // namespace

long long loop_iterations(const Module& m) {
    return loop_cost(m).iterations;
}
long long work_per_point(const Module& m) {
    return loop_cost(m).work;
}

void check_loop_budget(const Module& m, const std::string& what) {
    const LoopCost c = loop_cost(m);
    if (c.iterations > kMaxLoopIterations)
        throw std::runtime_error(
            what + ": its loops run " + std::to_string(c.iterations) +
            " iterations per shading point (each loop's trips and exit test, nested loops "
            "multiplied, with the environment integral's directions), beyond the " +
            std::to_string(kMaxLoopIterations) +
            " that both back ends execute (llvmpipe stops there silently; docs/limits.md)");
    if (c.work > kMaxWorkPerPoint)
        throw std::runtime_error(what + ": it executes " + std::to_string(c.work) +
                                 " IR instructions per shading point (each loop body's size times its trips, "
                                 "nested loops multiplied, with the environment integral's directions), "
                                 "beyond the " +
                                 std::to_string(kMaxWorkPerPoint) + " that lobe runs (docs/limits.md)");
}

int count_ops(const Module& m) {
    int n = 0;
    for (const auto& f : m.functions) for_each_inst(f.body, [&](const Inst&) { ++n; });
    return n;
}

namespace {

void run_or_throw(Module& m, const std::vector<std::string>& names, std::vector<PassTrace>* trace = nullptr,
                  const PassContext& ctx = {}) {
    if (auto err = run_passes(m, names, true, trace, ctx); !err.empty())
        throw std::runtime_error("internal error: " + err);
}

// "lobe", or "cosine (the material declares no sample_brdf)" where lobe falls back
std::string env_scheme_text(const Module& m, EnvScheme asked) {
    const EnvScheme used = effective_env_scheme(m, asked);
    std::string s(env_scheme_name(used));
    if (used != asked) s += " (the material declares no sample_brdf)";
    return s;
}

} // namespace

PreparedModule prepare_material(Module m, const PipelineOptions& opts) {
    PreparedModule out;
    m.math = opts.math;
    if (m.form == MaterialForm::Brdf) {
        const ReflectionOptions& r = opts.reflection;
        const std::string scheme = env_scheme_text(m, r.env_scheme);
        m = wrap_brdf(m, r);
        out.explain.push_back(
            std::string("reflection equation: ") + (r.lights ? "direct lights" : "no direct lights") +
            (r.ambient ? ", ambient" : ", no ambient") +
            (r.env_samples > 0
                 ? ", environment integral (" + std::to_string(r.env_samples) + " directions, " + scheme + ")"
                 : ", no environment integral"));
    }
    if (opts.clamp_negative) {
        clamp_negative_output(m);
        out.explain.push_back("negative radiance clamped to 0 (scene key negative_radiance; NaN kept)");
    }
    run_or_throw(m, {"inline"});
    {
        Module generic = m; // the unspecialized, optimized shader: what --no-specialize runs
        run_or_throw(generic, optimization_pipeline(opts.opt_level));
        out.ops_before = count_ops(generic);
        if (!opts.scene) m = std::move(generic);
    }
    if (opts.scene) {
        std::vector<PassTrace> trace;
        PassContext ctx{&*opts.scene, &out.explain};
        run_or_throw(m, {"specialize", "fixpoint", "zero", "fixpoint"}, &trace, ctx);
        for (const auto& t : trace)
            if (t.pass == "zero" && t.changed)
                out.explain.push_back(
                    "zero factors: terms multiplied by a constant 0 removed (proven exact)");
    } else {
        out.explain.push_back(
            "not specialized (--no-specialize): parameters bound at run time, light loop generic");
    }
    out.ops_after = count_ops(m);
    std::string globals;
    for (const auto& g : globals_read(m)) globals += (globals.empty() ? "" : ", ") + g;
    out.explain.push_back("globals needed: " + (globals.empty() ? std::string("none") : globals));
    out.module = std::move(m);
    return out;
}

namespace {
bool optimize(Module& m, std::string* error) {
    std::string err = run_passes(m, optimization_pipeline(2), true);
    if (!err.empty()) {
        if (error) *error = err;
        return false;
    }
    return true;
}
} // namespace

Module program_module(const Module& lowered, const ReflectionOptions& reflection, std::string* error) {
    Module m = lowered.form == MaterialForm::Brdf ? wrap_brdf(lowered, reflection) : lowered;
    optimize(m, error);
    return m;
}

Module library_module(const Module& lowered, std::string* error) {
    Module m = lowered;
    optimize(m, error);
    return m;
}

} // namespace lobe
