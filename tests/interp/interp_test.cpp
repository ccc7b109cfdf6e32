// The batched interpreter computes exactly (bit for bit) what the reference evaluator computes,
// lane by lane, for every stdlib and example material, optimized and not, on random and on
// degenerate shading points; and its program uses only the globals it reads.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <random>

#include "lang/eval_light.h"
#include "lang/ir/eval.h"
#include "lang/ir/print.h"
#include "lang/passes/reflection.h"
#include "lang/passes/passes.h"
#include "runtime/interp/interpreter.h"
#include "tests/lang/hard_cases.h"
#include "tests/lang/test_util.h"

namespace lobe {
namespace {

struct Point {
    float g[kGlobalCount][4] = {};
};

glm::vec3 unit(std::mt19937& rng) {
    std::normal_distribution<float> n(0, 1);
    glm::vec3 v(n(rng), n(rng), n(rng));
    return glm::normalize(v);
}

std::vector<Point> make_points(int count, std::mt19937& rng, bool degenerate) {
    std::uniform_real_distribution<float> u(0, 1);
    std::vector<Point> pts(count);
    for (int k = 0; k < count; ++k) {
        Point& p = pts[k];
        auto set = [&](GlobalId id, glm::vec3 v) {
            for (int c = 0; c < 3; ++c) p.g[static_cast<int>(id)][c] = v[c];
        };
        glm::vec3 n = unit(rng), v = unit(rng);
        if (degenerate) { // zero vectors, grazing and back-facing directions, a light at P
            switch (k % 5) {
            case 0: n = glm::vec3(0); break;
            case 1: v = glm::vec3(0); break;
            case 2: v = glm::normalize(glm::cross(n, unit(rng))); break; // V exactly perpendicular-ish
            case 3: v = -n; break;
            default: break;
            }
        }
        set(GlobalId::P, degenerate && k % 7 == 0
                             ? glm::vec3(1, 2, 3)
                             : glm::vec3(u(rng) * 4 - 2, u(rng) * 4 - 2, u(rng) * 4 - 2));
        set(GlobalId::N, n);
        set(GlobalId::Ng, n);
        set(GlobalId::V, v);
        p.g[static_cast<int>(GlobalId::UV)][0] = u(rng);
        p.g[static_cast<int>(GlobalId::UV)][1] = u(rng);
        set(GlobalId::T, unit(rng));
        set(GlobalId::B, unit(rng));
        set(GlobalId::Ambient, glm::vec3(0.05f, 0.1f, 0.02f));
        set(GlobalId::Environment, glm::vec3(0.3f, 0.4f, 0.5f));
    }
    return pts;
}

std::vector<LightDesc> make_lights() {
    std::vector<LightDesc> ls(3);
    ls[0].type = LightType::Directional;
    ls[0].direction = glm::normalize(glm::vec3(-1, -1, -1));
    ls[0].radiance = glm::vec3(1.0f, 0.9f, 0.8f);
    ls[1].type = LightType::Point;
    ls[1].position = glm::vec3(1, 2, 3); // some degenerate points sit exactly here
    ls[1].radiance = glm::vec3(20.0f);
    ls[2].type = LightType::Spot;
    ls[2].position = glm::vec3(0, 4, 0);
    ls[2].direction = glm::vec3(0, -1, 0);
    ls[2].radiance = glm::vec3(10.0f);
    ls[2].cos_outer = std::cos(glm::radians(30.0f));
    ls[2].cos_inner = std::cos(glm::radians(25.0f));
    return ls;
}

bool same(float a, double b) {
    float fb = static_cast<float>(b);
    return std::memcmp(&a, &fb, sizeof a) == 0;
}

// Returns every result component, in order (the points are the same on every call).
std::vector<float> check_module(const Module& m, const std::string& what,
                                MathPolicy policy = MathPolicy::Exact) {
    std::vector<float> results;
    interp::Bytecode prog = interp::compile(m);
    interp::Frame frame(prog, policy);
    std::mt19937 rng(42);
    auto lights = make_lights();
    for (int round = 0; round < 4; ++round) {
        // 37 and 200 lanes: partial batches (and a partial last block of the 64-lane geometric kernels)
        const int count = round == 1 ? 37 : round == 3 ? 200 : interp::kLanes;
        auto pts = make_points(count, rng, round >= 2);
        for (int g = 0; g < kGlobalCount; ++g)
            for (int c = 0; c < 4; ++c)
                if (float* dst = frame.global(static_cast<GlobalId>(g), c))
                    for (int i = 0; i < count; ++i) dst[i] = pts[i].g[g][c];
        frame.run(count, lights);
        for (int i = 0; i < count; ++i) {
            EvalInputs in;
            for (int g = 0; g < kGlobalCount; ++g)
                in.globals[g] = {g == static_cast<int>(GlobalId::UV) ? Type::Vec2 : Type::Vec3,
                                 {pts[i].g[g][0], pts[i].g[g][1], pts[i].g[g][2], 0}};
            for (const auto& l : lights) in.lights.push_back(eval_light_at(l, pts[i].g[0], policy));
            EvalResult want = evaluate(m, in, policy);
            if (!want.ok) {
                ADD_FAILURE() << want.error;
                return results;
            }
            for (int c = 0; c < 3; ++c) results.push_back(frame.result(c)[i]);
            for (int c = 0; c < 3; ++c)
                if (!same(frame.result(c)[i], want.value.v[c])) {
                    ADD_FAILURE() << what << " (" << policy_name(policy) << "): lane " << i << " round "
                                  << round << " component " << c << ": interpreter " << frame.result(c)[i]
                                  << ", evaluator " << want.value.v[c] << "\n"
                                  << print_module(m) << prog.describe();
                    return results;
                }
        }
    }
    return results;
}

// In each policy: the interpreter = the evaluator, before and after folding in that policy.
void check_material(const Compilation& comp, const MaterialDecl& mat,
                    std::initializer_list<MathPolicy> policies = {MathPolicy::Exact}) {
    Module base = comp.lower(mat);
    if (base.form == MaterialForm::Brdf) base = wrap_brdf(base, {true, true, 8});
    for (MathPolicy policy : policies) {
        base.math = policy;
        Module inlined = base;
        ASSERT_EQ(run_passes(inlined, {"inline"}, true), "");
        std::vector<float> before = check_module(inlined, mat.name + " (inline only)", policy);
        Module o2 = base;
        ASSERT_EQ(run_passes(o2, optimization_pipeline(2), true), "");
        std::vector<float> after = check_module(o2, mat.name + " (-O2)", policy);
        // folding = execution: the optimized module computes the same bits in this policy
        ASSERT_EQ(before.size(), after.size());
        for (size_t k = 0; k < before.size(); ++k)
            ASSERT_EQ(std::memcmp(&before[k], &after[k], sizeof(float)), 0)
                << mat.name << " (" << policy_name(policy) << "): result " << k << " is " << before[k]
                << " unoptimized, " << after[k] << " after -O2";
    }
}

// The fast and double policies: folding = execution holds in each (the folder folds in the
// module's policy), and the double interpreter computes everything in double, rounding once.
TEST(Interpreter, MatchesTheReferenceEvaluatorInTheFastAndDoublePolicies) {
    Compilation std_only;
    ASSERT_TRUE(std_only.load({}, test::stdlib_inputs()));
    int checked = 0;
    for (const auto& name : std_only.material_names())
        check_material(std_only, *std_only.find_material(name), {MathPolicy::Fast, MathPolicy::Double}),
            ++checked;
    auto c = test::compile_ok(R"(
material transcendental {
    param float a = 0.7;
    color surface() {
        float x = dot(N, V);
        float y = pow(abs(x), a * 40.0) + exp(x) + exp2(-x) + log(abs(x)) + log2(x) + sin(3.0 * x)
                + cos(x) + tan(x) + asin(x) + acos(x) + atan(x) + atan(x, a) + pow(-2.0, x);
        // folded at compile time: in the module's policy, or the interpreter would disagree
        float k = sin(0.54) + log2(0.05) + asin(0.52) + exp2(0.48) + cos(0.12) + atan(0.1) + log(0.18);
        return color(y, inversesqrt(x), sqrt(x) * k);
    }
})");
    for (const MaterialDecl* m : c->user_materials())
        check_material(*c, *m, {MathPolicy::Exact, MathPolicy::Fast, MathPolicy::Double}), ++checked;
    EXPECT_GE(checked, 7);
}

// The double policy really computes in double: its results differ from the exact policy's on a
// material whose float rounding is visible, and agree with a double-precision formula.
TEST(Interpreter, DoublePolicyComputesInDouble) {
    auto c = test::compile_ok(R"(
material cancel {
    color surface() { float x = 1.0 + N.x * 1e-4; return color((x * x - 1.0) * 1e4, 0.0, 0.0); }
})");
    Module m = c->lower(*c->user_materials()[0]);
    ASSERT_EQ(run_passes(m, {"inline"}, true), "");
    interp::Bytecode prog = interp::compile(m);
    interp::Frame fd(prog, MathPolicy::Double), fe(prog, MathPolicy::Exact);
    const float nx = 0.3f;
    for (interp::Frame* f : {&fd, &fe}) {
        for (int c3 = 0; c3 < 3; ++c3)
            if (float* d = f->global(GlobalId::N, c3)) d[0] = c3 == 0 ? nx : 0.0f;
        f->run(1, {});
    }
    const double x = 1.0 + double(nx) * double(1e-4f);
    const float want = static_cast<float>((x * x - 1.0) * double(1e4f));
    EXPECT_EQ(fd.result(0)[0], want);
    EXPECT_NE(fe.result(0)[0], want); // float cancellation loses digits here
}

TEST(Interpreter, MatchesTheReferenceEvaluatorOnEveryMaterial) {
    std::vector<SourceInput> files;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(LOBE_SOURCE_DIR) /
                                                             "examples" / "materials"))
        if (e.path().extension() == ".lobe")
            files.push_back({e.path().filename().string(), test::read_text(e.path())});
    int checked = 0;
    for (const auto& f : files) {
        Compilation c;
        ASSERT_TRUE(c.load({f}, test::stdlib_inputs())) << c.diagnostics().render_to_string();
        for (const MaterialDecl* m : c.user_materials()) check_material(c, *m), ++checked;
    }
    Compilation std_only;
    ASSERT_TRUE(std_only.load({}, test::stdlib_inputs()));
    for (const auto& name : std_only.material_names())
        check_material(std_only, *std_only.find_material(name)), ++checked;
    EXPECT_GE(checked, 10);
}

TEST(Interpreter, ControlFlowWithBreakContinueAndEarlyReturn) {
    auto c = test::compile_ok(R"(
float f(float x) {
    if (x < 0.0) return -1.0;
    float s = 0.0;
    for (int i = 0; i < 10; i++) {
        if (i == 2) continue;
        s += x;
        if (s > 3.0) break;
    }
    return s;
}
material m { color surface() {
    color c = color(f(P.x), f(P.y), 0.0);
    for light in lights { if (light.distance > 5.0) continue; c.z += light.distance; }
    vec3 v = N;
    v[int(uv.x * 3.0)] = 9.0;
    return c + v * (uv.y > 0.5 ? 1.0 : 2.0);
} })");
    Module m = test::lower_first(*c);
    Module inlined = m;
    ASSERT_EQ(run_passes(inlined, {"inline"}, true), "");
    check_module(inlined, "control flow");
    ASSERT_EQ(run_passes(m, optimization_pipeline(2), true), "");
    check_module(m, "control flow -O2");
}

// Every hard case, computed over a batch, agrees bit for bit with the reference evaluator.
TEST(Interpreter, HardCasesMatchTheEvaluator) {
    const auto& values = test::hard_case_values();
    std::vector<Point> pts;
    for (double a : values)
        for (double b : values)
            for (double c : {0.0, -1.0, 2.5, 1e39}) {
                Point p;
                p.g[static_cast<int>(GlobalId::P)][0] = static_cast<float>(a);
                p.g[static_cast<int>(GlobalId::P)][1] = static_cast<float>(b);
                p.g[static_cast<int>(GlobalId::P)][2] = static_cast<float>(c);
                pts.push_back(p);
            }
    for (const auto& e : test::hard_case_expressions()) {
        SCOPED_TRACE(e);
        Compilation comp;
        ASSERT_TRUE(
            comp.load({{"t.lobe", test::hard_case_prelude() + "material t { color surface() { return vec3(" +
                                      test::substitute(e, "P.x", "P.y", "P.z") + "); } }"}},
                      {}));
        Module m = test::lower_first(comp);
        ASSERT_EQ(run_passes(m, optimization_pipeline(2), true), "");
        interp::Bytecode prog = interp::compile(m);
        interp::Frame frame(prog);
        for (size_t base = 0; base < pts.size(); base += interp::kLanes) {
            int count = static_cast<int>(std::min<size_t>(interp::kLanes, pts.size() - base));
            for (int c = 0; c < 3; ++c)
                if (float* d = frame.global(GlobalId::P, c))
                    for (int i = 0; i < count; ++i) d[i] = pts[base + i].g[static_cast<int>(GlobalId::P)][c];
            frame.run(count, {});
            for (int i = 0; i < count; ++i) {
                EvalInputs in;
                const float* p = pts[base + i].g[static_cast<int>(GlobalId::P)];
                in.globals[static_cast<int>(GlobalId::P)] = {Type::Vec3, {p[0], p[1], p[2], 0}};
                EvalResult want = evaluate(m, in);
                ASSERT_TRUE(want.ok);
                ASSERT_TRUE(same(frame.result(0)[i], want.value.v[0]))
                    << "P = (" << p[0] << ", " << p[1] << ", " << p[2] << "): interpreter "
                    << frame.result(0)[i] << ", evaluator " << want.value.v[0];
            }
        }
    }
}

TEST(Interpreter, ReportsOnlyTheGlobalsItReads) {
    auto c = test::compile_ok("material m { color surface() { return N * 0.5 + 0.5; } }");
    Module m = test::lower_first(*c);
    ASSERT_EQ(run_passes(m, optimization_pipeline(2), true), "");
    interp::Bytecode p = interp::compile(m);
    EXPECT_TRUE(p.globals_needed[static_cast<int>(GlobalId::N)]);
    EXPECT_FALSE(p.globals_needed[static_cast<int>(GlobalId::P)]);
    EXPECT_FALSE(p.globals_needed[static_cast<int>(GlobalId::V)]);
    EXPECT_FALSE(p.uses_lights);
}

TEST(Interpreter, SlotsAreReused) {
    auto c = test::compile_ok("material m { color surface() { color x = N; for (int i = 0; i < 4; i++) x = "
                              "normalize(x * 2.0 + V); return x; } }");
    Module m = test::lower_first(*c);
    ASSERT_EQ(run_passes(m, {"inline"}, true), "");
    interp::Bytecode p = interp::compile(m);
    size_t values = m.functions[0].values.size();
    EXPECT_LT(static_cast<size_t>(p.slot_count), values * 3);
}

// Matrices (lowered to column vectors): the interpreter = the evaluator, before and after folding, in
// every policy, on a tangent frame, its inverse and determinant, products both ways and a clamped
// dynamic column index.
TEST(Interpreter, MatricesMatchTheReferenceEvaluatorInEveryPolicy) {
    auto c = test::compile_ok(R"(
mat3 frame(vec3 t, vec3 b, vec3 n) { return mat3(t, b, n); }
material matrices {
    color brdf(vec3 L, vec3 V, vec3 N) {
        mat3 TBN = frame(T, B, N);
        mat3 K = mat3(2.0, 0.5, 0.0, 0.25, 3.0, 1.0, 0.0, 0.5, 4.0);   // folded
        mat3 W = TBN * inverse(K) + outerProduct(L, V);
        W[int(uv.x * 5.0) - 1] *= 0.5;
        vec3 l = transpose(W) * L + V * W;
        mat4 big = mat4(W);
        big[3][0] = determinant(W);
        return abs(l) * 0.1 + vec3(determinant(inverse(big)), determinant(mat2(W)), 0.0);
    }
})");
    check_material(*c, *c->user_materials()[0], {MathPolicy::Exact, MathPolicy::Fast, MathPolicy::Double});
}

// Structs (lowered to their leaves): the interpreter = the evaluator, before and after folding, in
// every policy, on the CPU = GL material (tests/render_gl/structs.lobe: nested structs, a struct
// result through early returns, in / out / inout struct parameters, ==, globals) and on constant
// structs the folder computes whole; and the arrays at file and material scope of
// tests/render_gl/global_arrays.lobe.
TEST(Interpreter, StructsMatchTheReferenceEvaluatorInEveryPolicy) {
    auto c =
        test::compile_ok(test::read_text(std::string(LOBE_SOURCE_DIR) + "/tests/render_gl/structs.lobe") +
                         R"(
struct P2 { vec2 a; float w; };
P2 mid(P2 x, P2 y) { return P2((x.a + y.a) * 0.5, x.w * y.w); }
material folded {
    color surface() {
        P2 c = mid(P2(vec2(1.0, 2.0), 3), P2(vec2(0.5), 0.25));
        P2 d = c;
        d.a[int(uv.x * 2.0)] += N.x;
        return vec3(c.a, c.w) + (d != c ? vec3(d.a, 1.0) : vec3(0.0));
    }
})");
    for (const MaterialDecl* m : c->user_materials())
        check_material(*c, *m, {MathPolicy::Exact, MathPolicy::Fast, MathPolicy::Double});
    // arrays at file and material scope (tests/render_gl/global_arrays.lobe)
    auto g = test::compile_ok(
        test::read_text(std::string(LOBE_SOURCE_DIR) + "/tests/render_gl/global_arrays.lobe"));
    check_material(*g, *g->user_materials()[0], {MathPolicy::Exact, MathPolicy::Fast, MathPolicy::Double});
}

// bvecN and ivecN (issue 12): interpreter = reference evaluator, and folding = execution, in the exact,
// fast and double policies, on a material that uses every new form, with constant operands (folded at
// -O2) beside run-time ones, and NaN in the operand that mix with a bvec selector does not choose.
TEST(Interpreter, BoolAndIntVectorsMatchTheEvaluatorInEveryPolicy) {
    auto c = test::compile_ok(R"(
const ivec3 kStep = ivec3(1, -1, 2);
bvec2 g_flip = bvec2(false, true);
ivec3 cell_of(vec3 p, int scale) { return ivec3(floor(p * float(scale))); }
bool none_of(bvec3 b) { return !any(b); }
material boolvec {
    param float k = 0.5;
    color surface() {
        ivec3 cell = cell_of(P, 4);
        ivec3 q = cell / ivec3(2, 0, -1) + cell % ivec3(3, 0, -2) * kStep;
        q += 1;
        q[int(abs(N.x) * 3.0)] = -2147483647 - 1;
        ivec2 m = abs(q.xy) + min(q.yz, 1) - max(q.zx, ivec2(-1)) + clamp(q.xz, -2, 2) + sign(q.yx);
        bvec3 lt = lessThan(P, N);
        bvec3 ge = greaterThanEqual(ivec3(m, q.z), ivec3(0));
        bvec2 e = notEqual(q.xy, q.yx);
        bvec3 f = equal(lessThanEqual(V, N), greaterThan(ivec3(V * 5.0), ivec3(1)));
        bool odd = (any(lt) && !all(ge)) || any(not(e)) || g_flip.y != all(f);
        float nan = exp(1000.0 * (N.x + 2.0)) - exp(1000.0 * (N.x + 2.0));
        vec3 sel = mix(vec3(nan, N.y, 3.0), vec3(V.x, nan, nan), bvec3(true, false, lt.z));
        vec3 n = vec3(ge) + vec3(q) * 0.25 + vec3(bvec3(P));
        bvec3 bad = any(isinf(sel / n)) || isnan(sel.xy).x ? bvec3(true) : isnan(sel);
        vec3 l = ldexp(P, ivec3(m, 1)) + ldexp(vec3(1.5), ivec3(127, -149, 3));
        float pick = none_of(bad) ? l.x : float(q[1]) + float(ivec3(sel * 1e9).x);
        float cst = float(clamp(ivec3(-5, 0, 9), ivec3(-1), ivec3(1, -2, 3)).z + abs(-2147483647 - 1));
        return color(odd ? 1.0 : 0.0, float(m.x) + cst, pick) + sel + n * k + l;
    }
})");
    for (const MaterialDecl* m : c->user_materials())
        check_material(*c, *m, {MathPolicy::Exact, MathPolicy::Fast, MathPolicy::Double});
}

} // namespace
} // namespace lobe
