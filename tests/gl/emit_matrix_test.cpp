// Matrices on llvmpipe: every matrix operation (lowered to vector IR, lang/lower_matrix.cpp) against
// the reference evaluator, on random well-conditioned matrices built from P. glsl450 in the exact
// policy declares every temporary `precise`, so llvmpipe keeps lobe's order of the sums of products
// and may not contract: bit-exact, like the + − × / it is made of (docs/glsl.md). glsl330 and
// essl300 have no `precise`: llvmpipe may contract a·b + c into an fma or regroup a·b + a·c, which
// changes a sum of products by a few of its largest term's ulps; a matrix of entries ≤ 3, whose
// inverse (≤ 1.5 here: diagonally dominant) multiplies a few such sums, stays within 2e-6 absolute.
// Measured on Mesa 22.3.6 llvmpipe (1024 points): glsl450 bit-exact everywhere; glsl330 and essl300
// bit-exact except the componentwise m / n, 5.96e-8 (1 ulp of a quotient below 1; GLSL allows a / b
// 2.5 ulp). The singular inverse (s: two equal columns,
// whose determinant's terms cancel exactly) is the zero matrix on all three, as on the CPU.
#include "lang/pipeline.h"
#include "tests/gl/emit_util.h"
#include "tests/gl/gl_test_util.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace lobe::test {
namespace {

using glsl::Target;

// m: diagonally dominant for a, b, c in [-1, 1] (diagonal ≥ 2, the rest of each row ≤ 2 · 0.5).
const char* kPrelude = R"(
        vec3 p = vec3(a, b, c);
        mat3 m = mat3(2.5 + a, 0.5 * b, 0.5 * c, -0.5 * b, 2.5 + c, 0.5 * a, 0.5 * c * a, 0.5 * (b - a), 2.5 + b * c);
        mat3 s = mat3(p, p, vec3(1.0, c, 2.0));   // two equal columns: singular
)";

constexpr const char* kExpressions[] = {
    "m * p",
    "p * m",
    "transpose(m) * p",
    "(m * transpose(m))[1]",
    "inverse(m)[0]",
    "inverse(m)[2]",
    "inverse(mat4(m))[1].xyz + inverse(mat4(m))[3].xyz",
    "vec3(inverse(mat2(m))[1], inverse(mat2(m))[0].x)",
    "vec3(determinant(m), determinant(mat2(m)), determinant(mat4(m) * 0.5))",
    "inverse(s)[0] + inverse(s)[2] + vec3(determinant(s))",
    "outerProduct(p, p.zxy)[1]",
    "matrixCompMult(m, m)[2] - (m / (m + 4.0))[0]",
    "m[int(floor(a * 3.0))] + (-m)[int(b * 4.0)]",
    "(mat3(mat2(m)) + 1.0)[2] * float(m == m)",
};

std::string material(const std::string& expr) {
    return std::string(
               "material mx {\n    color surface() {\n        float a = P.x;\n        float b = P.y;\n"
               "        float c = P.z;\n") +
           kPrelude + "        return color(" + expr + ");\n    }\n}\n";
}

void sweep(Target target, double tolerance) {
    ASSERT_TRUE(gl::test::require_context());
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1, 1);
    std::vector<glm::vec3> points;
    for (int k = 0; k < 1024; ++k) points.push_back({u(rng), u(rng), u(rng)});
    std::printf("%-56s %12s\n", "expression", "worst abs");
    for (const char* expr : kExpressions) {
        SCOPED_TRACE(std::string(expr) + " on " + std::string(glsl::target_name(target)));
        std::string error;
        Module m = library_module(lower_material(material(expr), "mx", &error), &error);
        ASSERT_TRUE(error.empty()) << error;
        glsl::LibraryShader lib = glsl::emit_library(m, {target, {}});
        std::vector<glm::vec3> got = run_on_llvmpipe(lib, points, &error);
        ASSERT_TRUE(error.empty()) << error;
        double worst = 0;
        std::string where;
        for (size_t k = 0; k < points.size(); ++k) {
            const glm::vec3 want = evaluate_at(m, points[k]);
            for (int c = 0; c < 3; ++c) {
                ASSERT_TRUE(std::isfinite(want[c]) && std::isfinite(got[k][c])) << k;
                const double d = std::fabs(double(want[c]) - double(got[k][c]));
                if (d > worst)
                    worst = d, where = "P=(" + std::to_string(points[k].x) + ", " +
                                       std::to_string(points[k].y) + ", " + std::to_string(points[k].z) + ")";
            }
        }
        std::printf("%-56s %12.3g\n", expr, worst);
        EXPECT_LE(worst, tolerance) << "worst at " << where;
    }
}

TEST(GlEmitMatrices, Glsl450IsBitExact) {
    sweep(Target::Glsl450, 0.0);
}

TEST(GlEmitMatrices, Glsl330WithinTheContractionAllowance) {
    sweep(Target::Glsl330, 2e-6);
}

TEST(GlEmitMatrices, Essl300WithinTheContractionAllowance) {
    sweep(Target::Essl300, 2e-6);
}

} // namespace
} // namespace lobe::test
