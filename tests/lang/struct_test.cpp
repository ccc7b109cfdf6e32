// Structs (docs/language.md, "Structs"): the limits on their size and nesting are clear errors, fast,
// a struct never reaches the IR (lowering flattens it into its leaves), and struct code (and arrays at
// file and material scope) compute what the source says.
#include <gtest/gtest.h>

#include <chrono>

#include "lang/ir/eval.h"
#include "lang/ir/print.h"
#include "lang/passes/passes.h"
#include "tests/lang/test_util.h"

namespace lobe {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The first user material's surface at shading point P, unoptimized and at -O2: both must be `want`.
void expect_surface(const Compilation& c, const float (&p)[3], const float (&want)[3]) {
    Module m = test::lower_first(c);
    EvalInputs in;
    in.globals[static_cast<int>(GlobalId::P)] = {Type::Vec3, {p[0], p[1], p[2], 0}};
    for (bool optimized : {false, true}) {
        Module run = m;
        if (optimized) {
            ASSERT_EQ(run_passes(run, optimization_pipeline(2), true), "");
        }
        EvalResult r = evaluate(run, in);
        ASSERT_TRUE(r.ok);
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(r.value.v[k], want[k]) << "component " << k << ", -O2 " << optimized;
    }
}

// 10^5 nested declarations and a struct of 10^6 floats: one error each, in well under the time a
// quadratic check would take, and no crash.
TEST(Structs, LimitsAreClearErrors) {
    std::string deep = "struct S0 { float a; };\n";
    for (int k = 1; k < 100000; ++k)
        deep += "struct S" + std::to_string(k) + " { S" + std::to_string(k - 1) + " a; };\n";
    deep += "material m { color surface() { S99999 s; return color(0.0); } }\n";
    auto t0 = std::chrono::steady_clock::now();
    std::string d = test::diagnostics_of(deep);
    EXPECT_LT(seconds_since(t0), 20.0);
    EXPECT_NE(d.find("error: struct 'S16' nests structs more than 16 levels deep (docs/limits.md)"),
              std::string::npos)
        << d.substr(0, 400);
    EXPECT_EQ(d.find("S17'"), std::string::npos) << "one error, the deeper structs stay quiet";

    std::string wide = "struct Big {";
    for (int k = 0; k < 1000000; ++k) wide += " float f" + std::to_string(k) + ";";
    wide += " };\nmaterial m { color surface() { Big b; return color(b.f7); } }\n";
    t0 = std::chrono::steady_clock::now();
    d = test::diagnostics_of(wide);
    EXPECT_LT(seconds_since(t0), 20.0);
    EXPECT_NE(d.find("error: struct 'Big' holds more than 256 scalars and vectors, the most a lobe struct "
                     "may (docs/limits.md)"),
              std::string::npos)
        << d.substr(0, 400);

    std::string fits = "struct Ok {";
    for (int k = 0; k < kMaxStructLeaves; ++k) fits += " float f" + std::to_string(k) + ";";
    fits += " };\nmaterial m { color surface() { Ok b; b.f255 = 1.0; return color(b.f255); } }\n";
    EXPECT_EQ(test::diagnostics_of(fits), "");
}

// The lowered module holds no struct type: every value, variable, argument and global is a scalar
// or a vector.
TEST(Structs, TheIrSeesNoStruct) {
    auto c = test::compile_ok(R"(
struct In { vec3 n; float k; };
struct Out { In a; vec2 b; };
Out f(In x, inout Out o) { o.a.k += x.k; return Out(x, o.b); }
material m {
    color surface() {
        Out o = Out(In(N, 1.0), vec2(2));
        Out r = f(In(V, 2.0), o);
        return r.a.n * o.a.k;
    }
})");
    Module m = test::lower_first(*c);
    const std::string ir = print_module(m);
    EXPECT_EQ(ir.find("struct"), std::string::npos) << ir;
    for (const auto& g : m.global_vars) EXPECT_NE(g.type, Type::Struct) << g.name;
    for (const auto& fn : m.functions) {
        for (Type t : fn.values) EXPECT_NE(t, Type::Struct) << fn.name;
        for (const auto& v : fn.vars) EXPECT_NE(v.type, Type::Struct) << fn.name << " " << v.name;
    }
}

// What the struct code computes, by hand: constructors with int -> float, field writes through a
// swizzle, a dynamic index and an inout parameter, a struct returned from behind an early return,
// whole-struct `=`, `==` and `!=`, a const and a non-const global, and an array element's swizzle
// written with a dynamic index. (The back ends share the lowered IR, so CPU = GL cannot see a
// wrong lowering; these values can.)
TEST(Structs, ComputeWhatTheSourceSays) {
    auto c = test::compile_ok(R"(
struct In { vec3 n; float k; };
struct Out { In a; vec2 b; };
const Out kO = Out(In(vec3(1, 2, 3), 4), vec2(5, 6));
Out g = Out(In(vec3(0.5), 1), vec2(0));
void bump(inout In x, float by) { x.n.yz += vec2(by); x.k *= 2.0; }
Out pick(Out a, float t) {
    if (t > 0.5) return a;
    Out b = a;
    b.b = vec2(t);
    return b;
}
material m {
    color surface() {
        Out o = kO;                    // (1,2,3),4,(5,6)
        o.a.n.xy = vec2(10, 20);       // (10,20,3)
        o.a.n[int(P.x)] = 7.0;         // P.x = 2: (10,20,7)
        bump(o.a, 1.0);                // (10,21,8), k = 8
        Out p = pick(o, 0.25);         // b = (0.25, 0.25)
        Out q = pick(o, 0.75);         // o itself
        g.a.k += 1.0;                  // 2
        vec3 taps[2];
        taps[int(P.x) - 1].yz = o.b;   // taps[1] = (0,5,6)
        float eq = (q == o ? 1.0 : 0.0) + (p != o ? 10.0 : 0.0) + (kO == o ? 100.0 : 0.0);
        return vec3(o.a.n.y + o.a.n.z * 0.5 + o.a.k, p.b.x + g.a.k, eq + taps[1].y * taps[1].z);
    }
})");
    expect_surface(*c, {2, 0, 0}, {21.0f + 4.0f + 8.0f, 0.25f + 2.0f, 11.0f + 30.0f});
}

// Arrays at file and material scope (docs/language.md, "Arrays"), by hand likewise.
TEST(GlobalArrays, ComputeWhatTheSourceSays) {
    auto c = test::compile_ok(R"(
const float kW[3] = float[3](0.25, 0.5, 1.0);
float g[2];
vec2 h[2] = vec2[](vec2(1, 2), vec2(3, 4));
void bump(int i) { g[i] += 1.0; h[i].y *= 10.0; }
material m {
    const int kN[2] = int[2](7, 9);
    color surface() {
        bump(int(P.x));       // P.x = 1: g = (0, 1), h[1] = (3, 40)
        bump(int(P.x) + 5);   // clamped to 1: g = (0, 2), h[1] = (3, 400)
        g[0] = kW[int(P.y)];  // P.y = -3: clamped to kW[0]
        return vec3(g[0] + g[1], h[1].y + h[0].x, float(kN[1]) + float(kW.length()));
    }
})");
    expect_surface(*c, {1, -3, 0}, {0.25f + 2.0f, 400.0f + 1.0f, 9.0f + 3.0f});
}

} // namespace
} // namespace lobe
