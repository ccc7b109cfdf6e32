// lobe's order of evaluation on the GL side (docs/glsl.md, "precise"): glsl450 qualifies every float
// temporary `precise`, so Mesa may not regroup (15 x) 3.18e37 1e-37 into x (15 3.18e37 1e-37) = x inf.
// glsl330 and essl300 have no `precise`: there Mesa does regroup, and this test pins that documented
// limitation (it fails if the emitter or the driver changes, so the docs can be updated with it).
#include "lang/pipeline.h"
#include "tests/gl/emit_util.h"
#include "tests/gl/gl_test_util.h"

#include <gtest/gtest.h>

namespace lobe::test {
namespace {

using glsl::Target;

// non-finite results of the product at x = 0.05 ... 0.5 (finite in lobe's order: at most 23.85)
int regrouped_on_llvmpipe(Target target, std::string& glsl) {
    const std::string source = "material rg {\n    color surface() {\n"
                               "        return color(((15.0 * P.x) * 3.18e37) * 1e-37);\n    }\n}\n";
    std::string error;
    Module m = library_module(lower_material(source, "rg", &error), &error);
    EXPECT_TRUE(error.empty()) << error;
    glsl::LibraryShader lib = glsl::emit_library(m, {target, {}});
    glsl = lib.text;
    std::vector<glm::vec3> points;
    for (int k = 1; k <= 10; ++k) points.push_back({0.05f * float(k), 0.0f, 0.0f});
    std::vector<glm::vec3> got = run_on_llvmpipe(lib, points, &error);
    EXPECT_TRUE(error.empty()) << error;
    int bad = 0;
    for (size_t k = 0; k < points.size(); ++k) {
        const float want = evaluate_at(m, points[k]).x;
        EXPECT_TRUE(std::isfinite(want));
        if (!std::isfinite(got[k].x))
            ++bad;
        else
            EXPECT_EQ(want, got[k].x) << glsl::target_name(target) << " at x = " << points[k].x;
    }
    return bad;
}

TEST(GlEmitPrecise, Glsl450KeepsLobesOrder) {
    ASSERT_TRUE(gl::test::require_context());
    std::string glsl;
    EXPECT_EQ(regrouped_on_llvmpipe(Target::Glsl450, glsl), 0) << glsl;
    EXPECT_NE(glsl.find("precise vec3"), std::string::npos) << glsl;
}

TEST(GlEmitPrecise, Glsl330AndEssl300CannotBeHeldToIt) {
    ASSERT_TRUE(gl::test::require_context());
    for (Target t : {Target::Glsl330, Target::Essl300}) {
        std::string glsl;
        EXPECT_EQ(regrouped_on_llvmpipe(t, glsl), 10) << glsl; // every point: x * inf
        EXPECT_EQ(glsl.find("precise"), std::string::npos) << glsl;
    }
}

} // namespace
} // namespace lobe::test
