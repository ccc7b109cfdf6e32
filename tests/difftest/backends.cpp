#include "tests/difftest/backends.h"

#include "lang/eval_light.h"
#include "lang/ir/eval.h"
#include "lang/passes/passes.h"
#include "runtime/interp/interpreter.h"
#include "stdlib/stdlib_sources.h"
#include "tests/difftest/generator.h"
#include "tests/difftest/gl_backend.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>

namespace lobe::difftest {

std::vector<Point> make_points(uint64_t seed, int count) {
    Rng r(seed * 0x2545F4914F6CDD1Dull + 17);
    const float inf = std::numeric_limits<float>::infinity();
    const std::vector<float> hard = {0.0f,        -0.0f,       1.0f,   -1.0f,    0.5f, 2.5f,    -2.5f,
                                     1e30f,       -1e-30f,     1e-45f, 3.0f,     inf,  -inf,    1e-7f,
                                     1.00000012f, 0.99999994f, -1e30f, 65536.5f, 0.1f, -3.4e38f};
    auto normal = [&] { // Box-Muller on the generator's own uniforms
        const double u1 = 1.0 - r.unit(), u2 = r.unit();
        return float(std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2));
    };
    auto unit = [&](float* v) {
        float x = normal(), y = normal(), z = normal();
        const float l = std::sqrt(x * x + y * y + z * z);
        v[0] = x / l, v[1] = y / l, v[2] = z / l;
    };
    std::vector<Point> pts(static_cast<size_t>(count));
    for (int k = 0; k < count; ++k) {
        Point& p = pts[size_t(k)];
        if (k % 2 == 0) {
            for (float& c : p.P) c = float(r.unit() * 4.0 - 2.0);
            unit(p.N);
            unit(p.V);
            for (float& c : p.uv) c = float(r.unit());
        } else {
            for (float* c : {&p.P[0], &p.P[1], &p.P[2], &p.N[0], &p.N[1], &p.N[2], &p.V[0], &p.V[1], &p.V[2],
                             &p.uv[0], &p.uv[1]})
                *c = r.chance(0.7) ? r.pick(hard) : float(r.unit() * 8.0 - 4.0);
        }
    }
    return pts;
}

const std::vector<LightDesc>& test_lights() {
    static const std::vector<LightDesc> lights = [] {
        std::vector<LightDesc> ls(4);
        ls[0].type = LightType::Directional;
        ls[0].direction = glm::normalize(glm::vec3(-1, -1, -1));
        ls[0].radiance = glm::vec3(1.0f, 0.9f, 0.8f);
        ls[1].type = LightType::Point;
        ls[1].position = glm::vec3(0.5f, 1.5f, 2.0f);
        ls[1].radiance = glm::vec3(20.0f);
        ls[2].type = LightType::Spot;
        ls[2].position = glm::vec3(0, 4, 0);
        ls[2].direction = glm::vec3(0, -1, 0);
        ls[2].radiance = glm::vec3(10.0f, 5.0f, 2.0f);
        ls[2].cos_outer = std::cos(glm::radians(30.0f));
        ls[2].cos_inner = std::cos(glm::radians(25.0f));
        ls[3].type = LightType::Point;
        ls[3].inverse_square = false;
        ls[3].position = glm::vec3(-2.0f, 0.0f, 0.5f);
        ls[3].radiance = glm::vec3(0.2f, 0.2f, 0.3f);
        return ls;
    }();
    return lights;
}

std::string describe(const Point& p) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "P=(%.9g, %.9g, %.9g) N=(%.9g, %.9g, %.9g) V=(%.9g, %.9g, %.9g) uv=(%.9g, %.9g)", p.P[0],
                  p.P[1], p.P[2], p.N[0], p.N[1], p.N[2], p.V[0], p.V[1], p.V[2], p.uv[0], p.uv[1]);
    return buf;
}

bool same_value(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

bool same_float(float a, double b) {
    const float fb = float(b);
    return (std::isnan(a) && std::isnan(fb)) || std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(fb);
}

Compiled compile_source(const std::string& source, std::string* diagnostics) {
    Compiled c;
    c.comp = std::make_unique<Compilation>();
    std::vector<SourceInput> stdlib;
    for (const auto& s : stdlib_sources()) stdlib.push_back({s.name, s.text});
    if (!c.comp->load({{"difftest.lobe", source}}, stdlib)) {
        if (diagnostics) *diagnostics = c.comp->diagnostics().render_to_string();
        return c;
    }
    c.material = c.comp->find_material("g");
    if (!c.material && diagnostics) *diagnostics = "no material g";
    return c;
}

namespace {

EvalInputs inputs_at(const Point& p, MathPolicy policy) {
    EvalInputs in;
    in.globals[static_cast<int>(GlobalId::P)] = {Type::Vec3, {p.P[0], p.P[1], p.P[2], 0}};
    in.globals[static_cast<int>(GlobalId::N)] = {Type::Vec3, {p.N[0], p.N[1], p.N[2], 0}};
    in.globals[static_cast<int>(GlobalId::V)] = {Type::Vec3, {p.V[0], p.V[1], p.V[2], 0}};
    in.globals[static_cast<int>(GlobalId::UV)] = {Type::Vec2, {p.uv[0], p.uv[1], 0, 0}};
    for (const LightDesc& l : test_lights()) in.lights.push_back(eval_light_at(l, p.P, policy));
    return in;
}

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
