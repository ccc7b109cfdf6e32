// `lobe check --numerics` against the suite: for every case whose CPU render has a material with
// NaN, Inf or negative samples, the numerics analysis of that very module (specialized to the case's
// scene, with the scene's light radiance and mesh box as assumptions) must not claim "proven finite
// and non-negative" (issue 10: never proven where the suite finds a hazard).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <sstream>

#include "lang/analysis/numerics.h"
#include "runtime/render/scene_renderer.h"
#include "tests/hard_cases/hard_case.h"

namespace lobe::hard_cases {
namespace {

NumericsAssumptions assumptions_for(const Scene& scene) {
    NumericsAssumptions a;
    double light = 0;
    for (const Light& l : scene.lights)
        for (int c = 0; c < 3; ++c) light = std::max(light, double(l.radiance()[c]));
    a.light_max = light;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const Object& o : scene.objects)
        for (const glm::vec3& p : build_mesh(o, scene).positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    if (lo.x <= hi.x) {
        std::array<range::Itv, 3> box;
        for (int c = 0; c < 3; ++c) {
            const double pad = 1e-3 * (double(hi[c]) - double(lo[c])) + 1e-30;
            box[size_t(c)] = range::Itv::of(double(lo[c]) - pad, double(hi[c]) + pad);
        }
        a.position = box;
    }
    return a;
}

TEST(HardCaseSuite, NumericsNeverProvesWhatTheSuiteRendersBad) {
    int checked = 0;
    for (const HardCase& c : load_all_cases(cases_dir())) {
        if (c.expect.error) continue; // the scene does not load or render
        SCOPED_TRACE(c.name);
        Scene scene = parse_scene(c.scene.dump(), cases_dir(), c.name + ".json");
        RenderOptions o;
        o.threads = 1;
        if (c.specialize) o.specialize = *c.specialize;
        std::ostringstream diag;
        RenderResult r = render_scene(scene, c.name, o, diag);
        MaterialOptions mo;
        mo.env_samples = scene.quality.env_samples;
        mo.env_scheme = scene.quality.env_scheme;
        mo.specialize = o.specialize;
        std::map<std::string, CompiledMaterial> mats = compile_scene_materials(scene, c.name, mo, diag);
        for (const MaterialNumerics& n : r.stats.numerics) {
            if (!n.any()) continue;
            const NumericsResult a = analyze_numerics(mats.at(n.material).module, assumptions_for(scene));
            ASSERT_TRUE(a.analysed) << n.material;
            EXPECT_FALSE(a.output.finite() && !a.output.may_neg())
                << c.name << ": material '" << n.material << "' rendered " << n.nan << " NaN, " << n.inf
                << " Inf, " << n.negative << " negative samples, but the analysis proves its output in "
                << range::to_string(a.output);
            ++checked;
        }
    }
    EXPECT_GE(checked,
              3); // the suite's bad-colour cases (overflowing light, exp, negative lobe): not vacuous
}

} // namespace
} // namespace lobe::hard_cases
