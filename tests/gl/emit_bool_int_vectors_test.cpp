// bvecN and ivecN on llvmpipe (issue 12): each expression below, emitted for GLSL 4.50 and ESSL 3.00 and
// run on llvmpipe, gives the reference evaluator's bits in every component, on random points and on
// points with NaN, infinities, zeros and large values. Every op involved is exact (int arithmetic with
// lobe's division and remainder, comparisons, selections, conversions, ldexp), so the allowance is 0 ulps,
// except that llvmpipe flushes denormal results to zero (docs/glsl.md).
#include "lang/pipeline.h"
#include "tests/gl/emit_util.h"
#include "tests/gl/gl_test_util.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <random>

namespace lobe::test {
namespace {

using glsl::Target;

// A vec3 expression of P; a, b, c = P.x, P.y, P.z, i and j are ivec3s of them, lt a bvec3.
constexpr const char* kExpressions[] = {
    "vec3(i / j)",
    "vec3(i % j)",
    "vec3(abs(i) + sign(j))",
    "vec3(min(i, j) - max(i, 2))",
    "vec3(clamp(j, -1, 1) + clamp(i, j, ivec3(1)))",
    "vec3(-i * j + i - 3)",
    "vec3(ivec3(P * 1e9))",
    "vec3(ivec3(bvec3(i)))",
    "vec3(lt)",
    "vec3(lessThanEqual(i, j))",
    "vec3(greaterThan(P, vec3(0.5)))",
    "vec3(greaterThanEqual(j, i))",
    "vec3(equal(i, j))",
    "vec3(notEqual(P, vec3(b, c, a)))",
    "vec3(not(lt))",
    "vec3(bvec3(P))",
    "vec3(bvec3(i))",
    "vec3(isnan(P))",
    "vec3(isinf(P * 1e38))",
    // selectors that do not compare the two operands: Mesa turns mix(x, y, lessThan(x, y)) into fmax
    // without `precise` (ESSL), as it does x < y ? y : x (docs/glsl.md, "Known differences")
    "mix(P, vec3(b, c, a), greaterThan(vec3(c, a, b), vec3(0.0)))",
    "vec3(mix(a, b, c > 0.0), mix(b, c, lt.x), mix(c, a, not(lt).y))",
    "ldexp(P, i)",
    "ldexp(P, ivec3(b * 20.0))",
    "vec3(any(lt), all(lt), any(not(lt)))",
    "vec3(i.zyx) + vec3(j.xx, i.y)",
    "vec3(float(i[int(abs(a))]), float(j[i.x]), 0.0)",
    "vec3(ivec3(i.xy, 7) * ivec3(j.z))",
};

std::string material(const char* expression) {
    return std::string(
               "material bv {\n    color surface() {\n        float a = P.x;\n        float b = P.y;\n"
               "        float c = P.z;\n        ivec3 i = ivec3(P * 3.0);\n"
               "        ivec3 j = ivec3(b, c, a);\n        bvec3 lt = lessThan(P, vec3(b, c, a));\n"
               "        return ") +
           expression + ";\n    }\n}\n";
}

std::vector<glm::vec3> points() {
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> u(-10, 10);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    std::vector<glm::vec3> out = {{nan, 1, 2},      {1, nan, -3},      {inf, -inf, 0}, {-0.0f, 0, 1},
                                  {3e9f, -3e9f, 5}, {-2.5f, 2.5f, -7}, {0, 0, 0},      {nan, nan, nan}};
    for (int k = 0; k < 504; ++k) out.push_back({u(rng), u(rng), u(rng)});
    for (int k = 0; k < 256; ++k) out.push_back({std::round(u(rng)), std::round(u(rng)), std::round(u(rng))});
    return out;
}

void check(Target target) {
    ASSERT_TRUE(gl::test::require_context());
    const std::vector<glm::vec3> ps = points();
    for (const char* e : kExpressions) {
        SCOPED_TRACE(std::string(e) + " on " + std::string(glsl::target_name(target)));
        std::string error;
        Module m = library_module(lower_material(material(e), "bv", &error), &error);
        ASSERT_TRUE(error.empty()) << error;
        glsl::LibraryShader lib = glsl::emit_library(m, {target, {}});
        std::vector<glm::vec3> got = run_on_llvmpipe(lib, ps, &error);
        ASSERT_TRUE(error.empty()) << error;
        int wrong = 0;
        for (size_t k = 0; k < ps.size(); ++k) {
            const glm::vec3 want = evaluate_at(m, ps[k]);
            for (int c = 0; c < 3; ++c)
                if (!same_bits(want[c], got[k][c]) &&
                    !(std::fabs(want[c]) < std::numeric_limits<float>::min() && got[k][c] == 0) && // FTZ
                    wrong++ < 3)
                    ADD_FAILURE() << "P = (" << ps[k].x << ", " << ps[k].y << ", " << ps[k].z
                                  << ") component " << c << ": evaluator " << want[c] << ", llvmpipe "
                                  << got[k][c] << "\n"
                                  << lib.text;
        }
        std::printf("%-52s %zu points, %d components differ\n", e, ps.size(), wrong);
    }
}

TEST(GlEmitBoolIntVectors, Glsl450MatchesTheEvaluatorBitForBit) {
    check(Target::Glsl450);
}

TEST(GlEmitBoolIntVectors, Essl300MatchesTheEvaluatorBitForBit) {
    check(Target::Essl300);
}

} // namespace
} // namespace lobe::test
