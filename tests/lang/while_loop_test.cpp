// while and do-while loops (lang/sema_while.cpp): their trip counts, and what they compute through
// lowering and the reference evaluator, break and continue included, next to the same loop in C++.
#include <gtest/gtest.h>

#include "lang/ir/eval.h"
#include "lang/pipeline.h"
#include "tests/lang/test_util.h"

namespace lobe {
namespace {

using test::compile_ok;
using test::diagnostics_of;

const Stmt& stmt_at(const Compilation& c, size_t k) {
    return *c.program().units.back().funcs.at(0)->body->body.at(k);
}

TEST(WhileLoop, TripCountsFollowTheCounter) {
    auto c = compile_ok(R"(float f() {
    float s = 0.0;
    int i = 0;
    while (i < 8) { s += 1.0; i++; }
    i = 10;
    while (i > 0) { i -= 3; s += 1.0; }
    float t = 0.0;
    while (t < 1.0) { t += 0.1; }
    int k = 5;
    do { k++; } while (k < 5);
    k = 0;
    do { k += 2; } while (k != 10);
    return s;
})");
    EXPECT_EQ(stmt_at(*c, 2).trip_count, 8);
    EXPECT_EQ(stmt_at(*c, 4).trip_count, 4);
    int trips = 0;
    for (float x = 0.0f; x < 1.0f; x += 0.1f) ++trips; // the same float steps as the shader
    EXPECT_EQ(stmt_at(*c, 6).trip_count, trips);
    EXPECT_EQ(stmt_at(*c, 8).trip_count, 1); // a do-while runs its body once before the first test
    EXPECT_EQ(stmt_at(*c, 10).trip_count, 5);
}

// The material's surface() at P, through lowering, the whole pipeline and the evaluator.
Constant run_at(const std::string& src, Constant P) {
    auto c = compile_ok(src);
    PreparedModule pm = prepare_material(test::lower_first(*c), {});
    EvalInputs in;
    in.globals[static_cast<int>(GlobalId::P)] = P;
    EvalResult r = evaluate(pm.module, in);
    EXPECT_TRUE(r.ok) << r.error;
    return r.value;
}

TEST(WhileLoop, BreakBeforeAndContinueAfterTheUpdate) {
    const std::string src = R"(material m { color surface() {
    float s = 0.0;
    int i = 12;
    while (i > 0) {
        if (float(i) < P.x * 2.0) break;
        i -= 2;
        if (i % 4 == 0) continue;
        s += float(i);
    }
    float t = 0.0;
    int k = 0;
    do {
        k += 2;
        if (k == 4) continue;
        t += float(k) * P.y;
        if (t > 20.0) break;
    } while (k < 10);
    return color(s, t, float(i + k));
} })";
    for (float px : {0.3f, 1.1f, 2.6f, 5.0f})
        for (float py : {0.5f, 3.0f}) {
            float s = 0, t = 0;
            int i = 12, k = 0;
            while (i > 0) {
                if (float(i) < px * 2.0f) break;
                i -= 2;
                if (i % 4 == 0) continue;
                s += float(i);
            }
            do {
                k += 2;
                if (k == 4) continue;
                t += float(k) * py;
                if (t > 20.0f) break;
            } while (k < 10);
            Constant v = run_at(src, Constant{Type::Vec3, {px, py, 0, 0}});
            EXPECT_EQ(v.v[0], s) << px << " " << py;
            EXPECT_EQ(v.v[1], t) << px << " " << py;
            EXPECT_EQ(v.v[2], float(i + k)) << px << " " << py;
        }
}

TEST(WhileLoop, DoWhileRunsItsBodyBeforeTheFirstTest) {
    const Constant v = run_at(R"(material m { color surface() {
    int d = 8;
    float u = 0.0;
    do { d++; u += P.x; } while (d < 3);
    int w = 8;
    while (w < 3) { w++; u += 100.0; }
    int z;                            // locals start at zero: a counter from 0
    while (z < 4) { ++z; }
    return color(u, float(d), float(w + z));
} })",
                              Constant{Type::Vec3, {0.75, 0, 0, 0}});
    EXPECT_EQ(v.v[0], 0.75);
    EXPECT_EQ(v.v[1], 9.0);
    EXPECT_EQ(v.v[2], 12.0);
}

TEST(WhileLoop, CountsIntoTheIterationBudget) {
    // 60000 trips of a while nested in a 2-trip for: beyond the per-point iterations (docs/limits.md)
    const std::string d = diagnostics_of(R"(material m { color surface() {
    float s = 0.0;
    for (int j = 0; j < 2; j++) {
        int i = 0;
        while (i < 60000) { s += 1.0; i++; }
    }
    return color(s);
} })");
    EXPECT_NE(d.find("iterations per shading point"), std::string::npos) << d;
}

} // namespace
} // namespace lobe
