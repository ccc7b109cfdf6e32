#include "tests/difftest/gl_backend.h"

#include "runtime/gl/light_uniforms.h"

#include "lang/glsl/emit.h"
#include "lang/ir/eval.h"
#include "lang/pipeline.h"
#include "runtime/gl/context.h"
#include "runtime/gl/draw.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace lobe::difftest {
namespace {

// docs/glsl.md, "Known differences from the CPU renderer", as rules. Everything not listed is bit-exact
// on llvmpipe; a random program still compares within a tolerance because Mesa may refactor
// a·b + a·c (6 ulps in the hard-case cross-check) and the errors below propagate through what follows.
struct OpAllowance {
    Op op;
    int ulps; // the largest documented distance over the hard cases and the ordinary-range sweeps
};
constexpr OpAllowance kOpAllowances[] = {
    {Op::Exp, 9}, {Op::Exp2, 9}, {Op::Log, 960},  {Op::Log2, 960}, {Op::Sin, 2},    {Op::Cos, 2},
    {Op::Tan, 2}, {Op::Pow, 26}, {Op::Asin, 350}, {Op::Acos, 350}, {Op::Atan, 350}, {Op::Atan2, 400},
};
constexpr int kBaseUlps = 8;                // Mesa's refactoring of sums of products (docs/glsl.md: 6 ulps)
constexpr double kPropagation = 4.0;        // slack for the errors carried through the ops that follow
constexpr double kAmplified = 16.0;         // the same for the amplification measured at the point (below)
constexpr double kTranscendentalAbs = 1e-5; // atan-based ≈ 2e-6 and log ≈ 3e-8 absolute, summed
constexpr float kTrigExemptArg = 65536.0f;  // sin/cos/tan of |x| >= 2^16: exempt (argument reduction)
constexpr double kIllConditioned = 1e-5;    // relative: see below
// Also by rule (docs/glsl.md): a point where any executed op saw a denormal operand or result is exempt
// (llvmpipe flushes them); so is one where an op made a NaN on the way (x * 0.0 -> 0 and x - x -> 0 may
// give llvmpipe a number there, which later ops such as inversesqrt, min or a comparison turn into any
// finite value); zeros of either sign are equal (x + 0.0 -> x, fmin); lobe's NaN result may be a number
// on llvmpipe; a NaN or inf from llvmpipe where lobe is finite is a disagreement. The tolerance grows with
// the program's amplification of rounding errors, measured at the point as the distance between lobe's
// float result and its double-policy result (llvmpipe's errors are amplified alike); a point is exempt
// as ill-conditioned where that distance exceeds kIllConditioned relative (the float result is mostly
// rounding) or one of the two is not finite.
// Denormal intermediates inside a composite op (mod's x/y, dot's products, normalize's squares...) are
// flushed too: a point where a product or quotient of an op's operand components is denormal is exempt,
// and so is one where such an op has an infinite operand (inf - inf inside dot or faceforward: Mesa's
// simplifications may make that NaN a number).

int allowance(Op op) {
    for (const OpAllowance& a : kOpAllowances)
        if (a.op == op) return a.ulps;
    return 0;
}

bool denormal(double x) {
    const float f = float(x);
    return f != 0.0f && std::fabs(f) < std::numeric_limits<float>::min();
}

// Ops whose GLSL helper computes products or quotients of its operands before the result.
bool is_composite(Op op) {
    switch (op) {
    case Op::Mod:
    case Op::Smoothstep:
    case Op::Normalize:
    case Op::Length:
    case Op::Distance:
    case Op::Dot:
    case Op::Reflect:
    case Op::Refract:
    case Op::Mix:
    case Op::Cross:
    case Op::Faceforward:
    case Op::Atan2:
    case Op::Pow: return true;
    default: return false;
    }
}

// Ops that jump: a result may change by a whole step when an operand moves by an ulp.
bool is_discontinuous(Op op) {
    switch (op) {
    case Op::Floor:
    case Op::Ceil:
    case Op::Fract:
    case Op::Mod:
    case Op::Step:
    case Op::Sign:
    case Op::Convert:
    case Op::Lt:
    case Op::Le:
    case Op::Gt:
    case Op::Ge:
    case Op::Eq:
    case Op::Ne:
    case Op::InverseSqrt: // 0 for x <= 0
    case Op::Log:         // log(smallest normal) for x <= 0
    case Op::Log2:
    case Op::Div: return true; // 0 for a non-finite quotient
    default: return false;
    }
}

// The distance of x from the nearest point where op jumps (integers for floor, ceil, fract, int(x);
// the other operand for comparisons and step; 0 for sign), or infinity when not known.
double jump_distance(const Inst& inst, std::span<const Constant> args, int k) {
    const Op op = inst.op;
    auto comp = [&](size_t a) { return args[a].v[size_t(width(args[a].type) == 1 ? 0 : k)]; };
    switch (op) {
    case Op::Convert:
        if (inst.type == Type::Bool) return std::fabs(comp(0)); // bool(x): x != 0
        [[fallthrough]];
    case Op::Floor:
    case Op::Ceil:
    case Op::Fract: {
        const double x = comp(0);
        return std::fabs(x - std::nearbyint(x));
    }
    case Op::Sign:
    case Op::InverseSqrt:
    case Op::Log:
    case Op::Log2: return std::fabs(comp(0));
    case Op::Div: return std::fabs(comp(1));
    case Op::Mod: {
        const double q = comp(0) / comp(1);
        return std::isfinite(q) ? std::fabs(q - std::nearbyint(q)) * std::fabs(comp(1)) : 0.0;
    }
    default: // comparisons, step, min, max, clamp: any two operands close together
        if (args.size() < 2) return INFINITY;
        double d = INFINITY;
        for (size_t a = 0; a < args.size(); ++a)
            for (size_t b = a + 1; b < args.size(); ++b) d = std::min(d, std::fabs(comp(a) - comp(b)));
        return d;
    }
}

// What the executed ops of one point imply for the comparison.
class Watch : public EvalObserver {
  public:
    int ulps = 0;
    bool exempt = false;
    std::string why;
    void on_inst(const Function&, const Inst& inst, std::span<const Constant> args,
                 const Constant* result) override {
        // after an approximate op, an operand within its error of a jump may land on the other side
        const bool same_operands = inst.args.size() == 2 && inst.args[0] == inst.args[1]; // x < x
        if (ulps > 0 && !exempt && is_discontinuous(inst.op) && !args.empty() &&
            is_float_based(args[0].type) && !same_operands) {
            const double rel = ulps * kPropagation * 0x1p-23;
            for (int k = 0; k < width(args[0].type) && !exempt; ++k) {
                double mag = 0;
                for (const Constant& a : args)
                    if (is_float_based(a.type))
                        mag = std::max(mag, std::fabs(a.v[size_t(width(a.type) == 1 ? 0 : k)]));
                if (jump_distance(inst, args, k) <= kTranscendentalAbs + rel * mag)
                    exempt = true, why = "near a jump after an approximation";
            }
        }
        ulps = std::max(ulps, allowance(inst.op));
        auto check = [&](const Constant& c) {
            if (!is_float_based(c.type)) return;
            for (int k = 0; k < width(c.type); ++k)
                if (denormal(c.v[size_t(k)]) && !exempt) exempt = true, why = "denormal";
        };
        for (const Constant& a : args) check(a);
        if (result) check(*result);
        if (result && is_float_based(result->type))
            for (int k = 0; k < width(result->type); ++k)
                if (std::isnan(result->v[size_t(k)]) && !exempt) exempt = true, why = "NaN on the way";
        if (!exempt && args.size() >= 1 && is_composite(inst.op)) {
            std::vector<double> xs;
            for (const Constant& a : args)
                if (is_float_based(a.type))
                    for (int k = 0; k < width(a.type); ++k) xs.push_back(a.v[size_t(k)]);
            for (double x : xs)
                for (double y : xs)
                    if (std::isinf(x))
                        exempt = true, why = "inf inside an op";
                    else if (denormal(x * y) || (y != 0 && denormal(x / y)))
                        exempt = true, why = "denormal inside an op";
        }
        if ((inst.op == Op::Sin || inst.op == Op::Cos || inst.op == Op::Tan) && !args.empty())
            for (int k = 0; k < width(args[0].type); ++k)
                if (std::fabs(args[0].v[size_t(k)]) >= kTrigExemptArg && !exempt)
                    exempt = true, why = "trig of a huge argument";
    }
};

struct Entry {
    std::string name;
    std::vector<std::string> globals; // the entry's parameters, in order
};

Entry parse_signature(const std::string& sig) {
    Entry e;
    const size_t open = sig.find('('), close = sig.rfind(')');
    e.name = sig.substr(sig.rfind(' ', open) + 1, open - sig.rfind(' ', open) - 1);
    std::stringstream args(sig.substr(open + 1, close - open - 1));
    for (std::string a; std::getline(args, a, ',');) {
        while (!a.empty() && a.back() == ' ') a.pop_back();
        if (!a.empty()) e.globals.push_back(a.substr(a.rfind(' ') + 1));
    }
    return e;
}

std::vector<gl::Uniform> lighting_uniforms() {
    return gl::light_uniforms(test_lights(), glm::vec3(0.0f), glm::vec3(0.0f));
}

gl::Uniform param_uniform(const std::string& name, const Constant& d) {
    switch (d.type) {
    case Type::Bool: return gl::Uniform::of(name, d.v[0] != 0);
    case Type::Int: return gl::Uniform::of(name, int32_t(d.v[0]));
    case Type::Float: return gl::Uniform::of(name, float(d.v[0]));
    case Type::Vec2: return gl::Uniform::of(name, glm::vec2(d.v[0], d.v[1]));
    case Type::Vec3: return gl::Uniform::of(name, glm::vec3(d.v[0], d.v[1], d.v[2]));
    default: return gl::Uniform::of(name, glm::vec4(d.v[0], d.v[1], d.v[2], d.v[3]));
    }
}

const float* global_of(const Point& p, const std::string& g) {
    if (g == "P") return p.P;
    if (g == "N") return p.N;
    if (g == "V") return p.V;
    if (g == "uv") return p.uv;
    return nullptr;
}

std::string show(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", x);
    return buf;
}

// Known llvmpipe bugs (Mesa 22.3.6), reported; the emitted GLSL is right. A disagreement in a program
// that has the shape is counted apart ("llvmpipe bug: ..."), unless Checks::mask_llvmpipe_bugs is off
// (the regression replay). tests/difftest/regressions/llvmpipe_*.lobe reproduce them.
//  - a uniform vector swizzled into a local and indexed at run time (`t = u.zyx; t[i]`) reads u[i]: the
//    swizzle is dropped (past the member's end, the next member's value).
void collect_defs(const Region& r, std::vector<const Inst*>& def) {
    for (const Inst& in : r.insts) {
        if (in.result && in.result < def.size()) def[in.result] = &in;
        for (const Region& sub : in.regions) collect_defs(sub, def);
    }
}
bool indexes_swizzled_uniform(const Region& r, const std::vector<const Inst*>& def) {
    for (const Inst& in : r.insts) {
        if ((in.op == Op::ExtractDyn || in.op == Op::InsertDyn) && !in.args.empty()) {
            const Inst* v = in.args[0] < def.size() ? def[in.args[0]] : nullptr;
            const Inst* src = v && v->op == Op::Swizzle && !v->args.empty() && v->args[0] < def.size()
                                  ? def[v->args[0]]
                                  : nullptr;
            if (src && src->op == Op::Param) return true;
        }
        for (const Region& sub : in.regions)
            if (indexes_swizzled_uniform(sub, def)) return true;
    }
    return false;
}
const char* known_llvmpipe_bug(const Module& m) {
    const Function& f = m.functions[size_t(m.entry)];
    std::vector<const Inst*> def(f.values.size(), nullptr);
    collect_defs(f.body, def);
    if (indexes_swizzled_uniform(f.body, def)) return "llvmpipe bug: swizzled uniform indexed at run time";
    return nullptr;
}

} // namespace

bool gl_available() {
    return gl::Context::get() != nullptr;
}

void run_gl(const Compiled& c, std::span<const Point> pts, Outcome& o, bool mask_llvmpipe_bugs) {
    auto fail = [&](const std::string& check, int point, const std::string& detail) {
        o.findings.push_back({check, "exact", point, detail});
    };
    std::string err;
    const Module lowered = c.comp->lower(*c.material);
    const Module m = library_module(lowered, &err);
    if (!err.empty()) return fail("gl verifier", -1, err);
    Module dbl = c.comp->lower(*c.material, MathPolicy::Double);
    dbl.math = MathPolicy::Double;
    glsl::LibraryShader lib;
    try {
        lib = glsl::emit_library(m, {glsl::Target::Glsl450, {}});
    } catch (const std::exception& e) {
        return fail("gl emit", -1, e.what());
    }
    const Entry entry = parse_signature(lib.signature);
    const char* bug = known_llvmpipe_bug(m);
    constexpr size_t kBatch = 64;
    std::string fs = lib.text;
    std::string call = entry.name + "(";
    for (size_t k = 0; k < entry.globals.size(); ++k) {
        const std::string& g = entry.globals[k];
        const char* type = g == "uv" ? "vec2" : "vec3";
        if (!global_of(Point{}, g)) return fail("gl entry", -1, "unexpected global in " + lib.signature);
        fs += "\nuniform " + std::string(type) + " lobe_dt_" + g + "[" + std::to_string(kBatch) + "];";
        call += std::string(k ? ", " : "") + "lobe_dt_" + g + "[int(gl_FragCoord.x)]";
    }
    fs += "\nlayout(location = 0) out vec4 lobe_dt_out;\nvoid main() { lobe_dt_out = vec4(" + call +
          "), 1.0); }\n";
    const std::string vs = "#version 450 core\nlayout(location = 0) in vec3 position;\n"
                           "void main() { gl_Position = vec4(position, 1.0); }\n";
    gl::ShaderProgram program = gl::ShaderProgram::from_source(vs, fs);
    if (!program.ok()) return fail("gl compile", -1, program.log());
    gl::Mesh mesh;
    mesh.attributes = {-1, -1, 0, 3, -1, 0, -1, 3, 0};
    mesh.layout = {{0, 3, 0}};
    std::vector<gl::Uniform> base = lighting_uniforms();
    for (size_t k = 0; k < m.params.size(); ++k)
        base.push_back(param_uniform(lib.param_uniforms[k], m.params[k].def));
    for (size_t first = 0; first < pts.size(); first += kBatch) {
        const size_t n = std::min(kBatch, pts.size() - first);
        std::vector<gl::Uniform> u = base;
        for (const std::string& g : entry.globals) {
            const int w = g == "uv" ? 2 : 3;
            std::vector<float> values;
            for (size_t k = 0; k < n; ++k)
                values.insert(values.end(), global_of(pts[first + k], g), global_of(pts[first + k], g) + w);
            u.push_back(gl::Uniform::array("lobe_dt_" + g,
                                           w == 2 ? gl::UniformType::Vec2 : gl::UniformType::Vec3, values));
        }
        gl::DrawOptions opt;
        opt.width = int(n);
        opt.height = 1;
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
                float L[3], col[3], dist;
                double Ld[3], cold[3], distd, P[3] = {p.P[0], p.P[1], p.P[2]};
                float* Lp[3] = {&L[0], &L[1], &L[2]};
                float* cp[3] = {&col[0], &col[1], &col[2]};
                double* Ldp[3] = {&Ld[0], &Ld[1], &Ld[2]};
                double* cdp[3] = {&cold[0], &cold[1], &cold[2]};
                sample_light_batch<float>(l, 1, &p.P[0], &p.P[1], &p.P[2], Lp, cp, &dist);
                sample_light_batch<double>(l, 1, &P[0], &P[1], &P[2], Ldp, cdp, &distd);
                in.lights.push_back({{Type::Vec3, {L[0], L[1], L[2], 0}},
                                     {Type::Vec3, {col[0], col[1], col[2], 0}},
                                     Constant::f(dist)});
                ind.lights.push_back({{Type::Vec3, {Ld[0], Ld[1], Ld[2], 0}},
                                      {Type::Vec3, {cold[0], cold[1], cold[2], 0}},
                                      Constant::f(distd)});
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
            const double ulps = std::max(kBaseUlps, watch.ulps);
            const double rel = ulps * kPropagation * 0x1p-23;
            const double abs_tol = watch.ulps > 0 ? kTranscendentalAbs : 0.0;
            bool ill = false, bad = false;
            std::string detail;
            for (int ch = 0; ch < 3; ++ch) {
                const double lobe_v = want.value.v[size_t(ch)], dref = double(float(ref.value.v[size_t(ch)]));
                const double have = r.rgb[3 * k + size_t(ch)];
                if (std::isnan(lobe_v)) continue; // lobe's NaN may be a number on llvmpipe
                // The program's amplification of rounding errors, as lobe's float result shows it
                // against the double policy's: llvmpipe's errors (ulps each) are amplified alike.
                const double amp = std::isnan(dref) ? 0.0 : std::fabs(lobe_v - dref);
                if (std::isnan(dref) || std::isinf(dref) != std::isinf(lobe_v) ||
                    amp > kIllConditioned * std::fabs(lobe_v))
                    ill = true;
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
