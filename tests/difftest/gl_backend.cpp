#include "tests/difftest/gl_backend.h"

#include "lang/eval_light.h"
#include "lang/glsl/emit.h"
#include "lang/ir/eval.h"
#include "lang/pipeline.h"
#include "lang/testgen/gl_tolerance.h"
#include "runtime/gl/context.h"
#include "runtime/gl/draw.h"
#include "runtime/testgen/harness.h"

#include <cmath>
#include <cstdio>

namespace lobe::difftest {
namespace {

std::string show(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", x);
    return buf;
}

} // namespace

bool gl_available() {
    return gl::Context::get() != nullptr;
}

void run_gl(const Compiled& c, std::span<const Point> pts, Outcome& o, bool mask_llvmpipe_bugs) {
    for (glsl::Target t : {glsl::Target::Glsl450, glsl::Target::Glsl330, glsl::Target::Essl300})
        run_gl_target(c, pts, o, mask_llvmpipe_bugs, t);
}

void run_gl_target(const Compiled& c, std::span<const Point> pts, Outcome& o, bool mask_llvmpipe_bugs,
                   glsl::Target target) {
    // "gl glsl330 vs eval": the target in the check's name, so that the reducer keeps to it
    const std::string gl = "gl " + std::string(glsl::target_name(target));
    auto fail = [&](const std::string& check, int point, const std::string& detail) {
        o.findings.push_back(
            {check.starts_with("gl ") ? gl + check.substr(2) : check, "exact", point, detail});
    };
    std::string err;
    const Module lowered = c.comp->lower(*c.material);
    const Module m = library_module(lowered, &err);
    if (!err.empty()) return fail("gl verifier", -1, err);
    Module dbl = c.comp->lower(*c.material, MathPolicy::Double);
    dbl.math = MathPolicy::Double;
    glsl::LibraryShader lib;
    try {
        lib = glsl::emit_library(m, {target, {}});
    } catch (const std::exception& e) {
        return fail("gl emit", -1, e.what());
    }
    std::string herr;
    const Harness h = make_harness(lib, target, kMaxHarnessPoints, &herr);
    if (!herr.empty()) return fail("gl entry", -1, herr);
    const char* bug = known_llvmpipe_bug(m);
    constexpr size_t kBatch = kMaxHarnessPoints;
    gl::ShaderProgram program = gl::ShaderProgram::from_source(h.vertex, h.fragment);
    if (!program.ok()) return fail("gl compile", -1, program.log());
    const gl::Mesh mesh = harness_mesh();
    for (size_t first = 0; first < pts.size(); first += kBatch) {
        const size_t n = std::min(kBatch, pts.size() - first);
        const std::vector<gl::Uniform> u = harness_uniforms(h, m, pts.subspan(first, n));
        gl::DrawOptions opt;
        opt.width = int(n);
        opt.height = 1;
        opt.allow_trimmed_arrays = true; // as lobe testgen --check: the light arrays at their declared length
        const gl::DrawResult r = gl::draw(program, {&mesh, 1}, u, opt);
        if (!r.ok) return fail("gl draw", -1, r.error);
        for (size_t k = 0; k < n; ++k) {
            const Point& p = pts[first + k];
            EvalInputs in, ind;
            in.globals[static_cast<int>(GlobalId::P)] = {Type::Vec3, {p.P[0], p.P[1], p.P[2], 0}};
            in.globals[static_cast<int>(GlobalId::N)] = {Type::Vec3, {p.N[0], p.N[1], p.N[2], 0}};
            in.globals[static_cast<int>(GlobalId::V)] = {Type::Vec3, {p.V[0], p.V[1], p.V[2], 0}};
            in.globals[static_cast<int>(GlobalId::UV)] = {Type::Vec2, {p.uv[0], p.uv[1], 0, 0}};
            ind = in;
            for (const LightDesc& l : test_lights()) {
                in.lights.push_back(eval_light_at(l, p.P, MathPolicy::Exact));
                ind.lights.push_back(eval_light_at(l, p.P, MathPolicy::Double));
            }
            Watch watch;
            const EvalResult want = evaluate(m, in, MathPolicy::Exact, &watch);
            const EvalResult ref = evaluate(dbl, ind, MathPolicy::Double);
            ++o.gl_points;
            ++o.comparisons;
            if (!want.ok || !ref.ok) continue;
            if (watch.exempt) { // a denormal input counts where an op reads it (a global's value)
                ++o.gl_exempt;
                ++o.gl_exempt_why[watch.why];
                continue;
            }
            const Allowance al = allowance_at(watch);
            const double ulps = al.ulps, rel = al.rel, abs_tol = al.abs;
            bool ill = false, bad = false;
            std::string detail;
            for (int ch = 0; ch < 3; ++ch) {
                const double lobe_v = want.value.v[size_t(ch)], dref = double(float(ref.value.v[size_t(ch)]));
                const double have = r.rgb[3 * k + size_t(ch)];
                if (std::isnan(lobe_v)) continue; // lobe's NaN may be a number on llvmpipe
                // The program's amplification of rounding errors, as lobe's float result shows it
                // against the double policy's: llvmpipe's errors (ulps each) are amplified alike.
                const double amp = std::isnan(dref) ? 0.0 : std::fabs(lobe_v - dref);
                if (ill_conditioned(lobe_v, dref)) ill = true;
                const double tol =
                    abs_tol + rel * std::max(std::fabs(lobe_v), std::fabs(have)) + amp * ulps * kAmplified;
                const bool ok = lobe_v == have || (std::isfinite(lobe_v) && std::isfinite(have) &&
                                                   std::fabs(lobe_v - have) <= tol);
                if (!ok) {
                    bad = true;
                    detail += " [" + std::to_string(ch) + "] lobe " + show(lobe_v) + " llvmpipe " +
                              show(have) + " double " + show(ref.value.v[size_t(ch)]);
                }
            }
            if (ill && bad) {
                ++o.gl_exempt;
                ++o.gl_exempt_why["ill-conditioned"];
                continue;
            }
            if (bad && watch.regroup_risk() && target != glsl::Target::Glsl450) {
                ++o.gl_exempt;
                ++o.gl_exempt_why[kRegroupedWhy];
                continue;
            }
            if (bad && mask_llvmpipe_bugs && bug) {
                ++o.gl_exempt;
                ++o.gl_exempt_why[bug];
                continue;
            }
            if (bad) fail("gl vs eval", int(first + k), detail.substr(1));
        }
    }
}

} // namespace lobe::difftest
