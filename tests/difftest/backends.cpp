#include "tests/difftest/backends.h"

#include "lang/eval_light.h"
#include "lang/ir/eval.h"
#include "lang/passes/passes.h"
#include "runtime/interp/interpreter.h"
#include "tests/difftest/gl_backend.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>

namespace lobe::difftest {

bool same_value(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

bool same_float(float a, double b) {
    const float fb = float(b);
    return (std::isnan(a) && std::isnan(fb)) || std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(fb);
}

namespace {

std::string show3(const double* v) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", v[0], v[1], v[2]);
    return buf;
}

// The interpreter's results for every point (3 floats each), or an error.
std::vector<float> run_interp(const Module& m, MathPolicy policy, std::span<const Point> pts,
                              std::string* error) {
    std::vector<float> out;
    try {
        interp::Bytecode prog = interp::compile(m);
        interp::Frame frame(prog, policy);
        for (size_t first = 0; first < pts.size(); first += interp::kLanes) {
            const int n = int(std::min<size_t>(interp::kLanes, pts.size() - first));
            for (int g = 0; g < kGlobalCount; ++g)
                for (int c = 0; c < 4; ++c)
                    if (float* dst = frame.global(static_cast<GlobalId>(g), c))
                        for (int i = 0; i < n; ++i) {
                            const Point& p = pts[first + size_t(i)];
                            const GlobalId id = static_cast<GlobalId>(g);
                            float v = 0;
                            if (id == GlobalId::P && c < 3) v = p.P[c];
                            if (id == GlobalId::N && c < 3) v = p.N[c];
                            if (id == GlobalId::V && c < 3) v = p.V[c];
                            if (id == GlobalId::UV && c < 2) v = p.uv[c];
                            dst[i] = v;
                        }
            frame.run(n, test_lights());
            for (int i = 0; i < n; ++i)
                for (int c = 0; c < 3; ++c) out.push_back(frame.result(c)[i]);
        }
    } catch (const std::exception& e) {
        *error = e.what();
        out.clear();
    }
    return out;
}

} // namespace

Outcome run_program(const std::string& source, std::span<const Point> pts, const Checks& checks) {
    Outcome o;
    Compiled c = compile_source(source, &o.diagnostics);
    if (!c.material) return o;
    o.accepted = true;
    o.points = (long long)pts.size();
    if (checks.cpu)
        for (MathPolicy policy : {MathPolicy::Exact, MathPolicy::Fast, MathPolicy::Double}) {
            if (!(checks.policies & (1u << unsigned(policy)))) continue;
            const std::string pname(policy_name(policy));
            auto fail = [&](const std::string& check, int point, const std::string& detail) {
                o.findings.push_back({check, pname, point, detail});
            };
            Module o0 = c.comp->lower(*c.material, policy);
            o0.math = policy;
            Module inl = o0, o2 = o0;
            std::string err = run_passes(inl, {"inline"}, true);
            if (err.empty()) err = run_passes(o2, optimization_pipeline(2), true);
            if (!err.empty()) {
                fail("verifier", -1, err);
                continue;
            }
            std::vector<EvalResult> want;
            for (size_t k = 0; k < pts.size(); ++k) {
                const EvalInputs in = inputs_at(pts[k], policy);
                EvalResult a = evaluate(o0, in, policy), b = evaluate(o2, in, policy);
                ++o.comparisons;
                if (!a.ok || !b.ok) {
                    fail("evaluator error", int(k), a.ok ? b.error : a.error);
                } else if (!(same_value(a.value.v[0], b.value.v[0]) &&
                             same_value(a.value.v[1], b.value.v[1]) &&
                             same_value(a.value.v[2], b.value.v[2]))) {
                    fail("eval -O0 vs -O2", int(k),
                         "-O0 " + show3(a.value.v.data()) + ", -O2 " + show3(b.value.v.data()));
                }
                want.push_back(a);
            }
            for (const auto& [label, mod] :
                 {std::pair<const char*, const Module*>{"interp inline vs eval", &inl},
                  {"interp -O2 vs eval", &o2}}) {
                std::string ierr;
                std::vector<float> got = run_interp(*mod, policy, pts, &ierr);
                if (!ierr.empty()) {
                    fail(label, -1, "interpreter: " + ierr);
                    continue;
                }
                for (size_t k = 0; k < pts.size(); ++k) {
                    if (!want[k].ok) continue;
                    ++o.comparisons;
                    const float* g = &got[3 * k];
                    const double* w = want[k].value.v.data();
                    if (!(same_float(g[0], w[0]) && same_float(g[1], w[1]) && same_float(g[2], w[2]))) {
                        const double gd[3] = {g[0], g[1], g[2]};
                        fail(label, int(k), "interpreter " + show3(gd) + ", evaluator " + show3(w));
                    }
                }
            }
        }
    if (checks.gl) run_gl(c, pts, o, checks.mask_llvmpipe_bugs);
    return o;
}

} // namespace lobe::difftest
