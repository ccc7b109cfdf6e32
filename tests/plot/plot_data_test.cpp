// lobe plot's numbers against analytic oracles (runtime/plot/brdf_data.h), and its drawing (cairo,
// linked directly here): SVG well formed, PNG readable by the image library at the chart's size.
//   - Lambert: the polar curve is ρ/π at every angle, the albedo ρ at every θ within the stated error;
//   - Phong's polar lobe peaks at the mirror direction;
//   - reciprocity on the symmetric pair f(θi = a, θo = b) = f(θi = b, θo = a) (isotropic models);
//   - every microfacet material's white-furnace albedo is ≤ 1 within the stated error, and the
//     stated error (the curve's) bounds the distance to a quadrature 8 times finer.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "runtime/image/image_io.h"
#include "runtime/plot/plot_api.h"
#include "runtime/plot/plot_charts.h"
#include "runtime/render/material_setup.h"
#include "tests/lang/test_util.h"
#include "tests/temp_dir.h"
#include "tests/tradeoff/xml_check.h"

namespace lobe::plot {
namespace {

const Compilation& stdlib() {
    static std::unique_ptr<Compilation> c = test::compile_ok("");
    return *c;
}

// A stdlib material with some parameters set (JSON values, as --set gives them).
BrdfSetup setup(const std::string& material, const nlohmann::json& values = nlohmann::json::object(),
                double phi = 0) {
    const MaterialDecl* d = stdlib().find_material(material);
    EXPECT_NE(d, nullptr) << material;
    BrdfSetup b;
    b.module = stdlib().lower(*d, MathPolicy::Double);
    b.phi_deg = phi;
    for (const IrParam& p : b.module.params) b.params.push_back(p.def);
    for (const auto& [name, v] : values.items())
        EXPECT_EQ(bind_named_param(material, b.module.params, name, v, b.params), "");
    return b;
}

size_t index_of(const std::vector<double>& angles, double a) {
    for (size_t k = 0; k < angles.size(); ++k)
        if (angles[k] == a) return k;
    ADD_FAILURE() << "no sample at " << a;
    return 0;
}

TEST(PlotData, LambertPolarIsRhoOverPi) {
    const BrdfSetup b = setup("lambert", {{"kd", {0.8, 0.5, 0.2}}});
    for (double ti : {0.0, 30.0, 75.0, 89.0}) {
        const PolarData d = polar_lobe(b, ti, false);
        ASSERT_EQ(d.f.size(), 359u);
        for (size_t k = 0; k < d.f.size(); ++k)
            for (int c = 0; c < 3; ++c) {
                const double want = std::array{0.8f, 0.5f, 0.2f}[c] / M_PI; // the float-rounded kd
                EXPECT_NEAR(d.f[k][c], want, 1e-6 * want) << "θi " << ti << " θo " << d.theta_o[k];
            }
    }
    // × cos θo
    const PolarData d = polar_lobe(b, 30, true);
    EXPECT_NEAR(d.f[index_of(d.theta_o, 60)].x, 0.8f / M_PI * 0.5, 1e-6);
}

TEST(PlotData, LambertAlbedoIsRhoWithinTheStatedError) {
    const BrdfSetup b = setup("lambert", {{"kd", {0.8, 0.5, 0.2}}});
    for (EnvScheme s : {EnvScheme::Cosine, EnvScheme::Hammersley}) {
        const AlbedoData d = directional_albedo(b, 1024, s);
        ASSERT_EQ(d.rho.size(), 90u);
        for (size_t k = 0; k < d.rho.size(); ++k)
            for (int c = 0; c < 3; ++c) {
                const double want = std::array{0.8f, 0.5f, 0.2f}[c];
                EXPECT_NEAR(d.rho[k][c], want, d.max_error() + 1e-6)
                    << env_scheme_name(s) << " θ " << d.theta_v[k];
            }
        if (s == EnvScheme::Cosine) {
            EXPECT_LT(d.max_error(), 1e-6); // exact for Lambert
        }
    }
}

TEST(PlotData, PhongPolarLobePeaksAtTheMirrorDirection) {
    for (const char* m : {"phong", "phong_normalized", "blinn_phong"})
        for (double ti : {0.0, 20.0, 45.0, 70.0}) {
            const BrdfSetup b = setup(m, {{"kd", {0, 0, 0}}, {"ks", {1, 1, 1}}});
            const PolarData d = polar_lobe(b, ti, false);
            size_t best = 0;
            for (size_t k = 0; k < d.f.size(); ++k)
                if (d.f[k].x > d.f[best].x) best = k;
            EXPECT_EQ(d.theta_o[best], ti) << m << " θi " << ti;
        }
}

TEST(PlotData, ReciprocityOnASymmetricPair) {
    // L at −a, V at +b against L at −b, V at +a: the same pair of directions with L and V swapped,
    // mirrored about N in the plane (which an isotropic BRDF does not see)
    for (const char* m : {"ggx", "cook_torrance", "oren_nayar", "phong_normalized", "disney"}) {
        const BrdfSetup b = setup(m);
        for (auto [a, c] : {std::pair{10.0, 50.0}, {30.0, 75.0}, {0.0, 40.0}}) {
            const PolarData da = polar_lobe(b, a, false), dc = polar_lobe(b, c, false);
            const glm::dvec3 x = da.f[index_of(da.theta_o, c)], y = dc.f[index_of(dc.theta_o, a)];
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR(x[k], y[k], 2e-6 * std::fabs(x[k]) + 1e-9) << m << " " << a << " " << c;
        }
    }
}

TEST(PlotData, MicrofacetWhiteFurnaceAlbedoIsAtMostOne) {
    struct Case {
        const char* material;
        nlohmann::json params;
    };
    const std::vector<Case> cases = {
        {"ggx", {{"kd", {0, 0, 0}}, {"ks", {1, 1, 1}}, {"alpha", 0.05}}},
        {"ggx", {{"kd", {0, 0, 0}}, {"ks", {1, 1, 1}}, {"alpha", 0.3}}},
        {"ggx", {{"kd", {0, 0, 0}}, {"ks", {1, 1, 1}}, {"alpha", 1.0}}},
        {"ggx_anisotropic", {{"kd", {0, 0, 0}}, {"ks", {1, 1, 1}}, {"alpha_t", 0.5}, {"alpha_b", 0.1}}},
        {"oren_nayar", {{"rho", {1, 1, 1}}, {"sigma", 1.0}}},
    };
    for (const Case& c : cases)
        for (double phi : {0.0, 60.0}) {
            const AlbedoData d = directional_albedo(setup(c.material, c.params, phi), 4096, EnvScheme::Lobe);
            for (size_t k = 0; k < d.rho.size(); ++k) {
                EXPECT_LE(d.rho[k].x, 1 + d.max_error() + 1e-6)
                    << c.material << " " << c.params << " θ " << k;
                EXPECT_GT(d.rho[k].x, 0.3) << c.material << " θ " << k; // and nothing lost
            }
            EXPECT_LT(d.max_error(), 2e-2) << c.material;
        }
}

TEST(PlotData, TheStatedErrorBoundsTheDistanceToAFinerQuadrature) {
    const BrdfSetup b = setup("ggx", {{"kd", {0, 0, 0}}, {"ks", {1, 1, 1}}, {"alpha", 0.2}});
    for (EnvScheme s : {EnvScheme::Cosine, EnvScheme::Lobe}) {
        const AlbedoData coarse = directional_albedo(b, 2048, s), fine = directional_albedo(b, 16384, s);
        for (size_t k = 0; k < coarse.rho.size(); ++k)
            EXPECT_LE(std::fabs(coarse.rho[k].x - fine.rho[k].x), coarse.max_error() + 1e-6)
                << env_scheme_name(s) << " θ " << k;
    }
}

TEST(PlotData, SurfaceFormMaterialsHaveNoLobe) {
    auto c = test::compile_ok("material glow { color surface() { return color(1.0); } }");
    BrdfSetup b;
    b.module = c->lower(*c->find_material("glow"), MathPolicy::Double);
    EXPECT_THROW(polar_lobe(b, 30, false), std::runtime_error);
    EXPECT_THROW(directional_albedo(b, 64, EnvScheme::Cosine), std::runtime_error);
}

// ---- drawing ----

TEST(PlotDraw, SvgIsWellFormedAndNamesTheMaterial) {
    const BrdfSetup b = setup("ggx", {{"kd", {0.8, 0.2, 0.1}}});
    for (const Chart& c :
         {polar_chart(b, polar_lobe(b, 30, false), {}), polar_chart(b, polar_lobe(b, 30, true), {true, 4}),
          albedo_chart(b, directional_albedo(b, 256, EnvScheme::Lobe))}) {
        const std::string svg = render_chart(c, ChartFormat::Svg);
        EXPECT_EQ(tradeoff::test::xml_problem(svg), "");
        EXPECT_NE(svg.find("<svg"), std::string::npos);
        EXPECT_NE(svg.find("width=\"720"), std::string::npos) << svg.substr(0, 300);
        EXPECT_GT(svg.size(), 10000u); // curves, ticks and text were drawn
        EXPECT_NE(c.title.find("ggx"), std::string::npos);
        EXPECT_NE(c.subtitle.find("kd = (0.8, 0.2, 0.1)"), std::string::npos) << c.subtitle;
    }
}

TEST(PlotDraw, PngIsReadableAtTheChartsSize) {
    test::TempDir dir("plot");
    const BrdfSetup b = setup("lambert");
    const std::string path = (dir.path / "polar.png").string();
    write_chart(path, polar_chart(b, polar_lobe(b, 10, false), {}));
    const ImageData img = read_image(path);
    EXPECT_EQ(img.width, 720);
    EXPECT_EQ(img.height, 480); // polar charts are lower than the default 540
    // white paper with dark ink: the curve (black, grey Lambert) crosses the centre column
    double min = 1, max = 0;
    for (float v : img.rgb) min = std::min<double>(min, v), max = std::max<double>(max, v);
    EXPECT_LT(min, 0.05);
    EXPECT_GT(max, 0.95);
}

TEST(PlotDraw, BadPathsLeaveNoFile) {
    test::TempDir dir("plot");
    const BrdfSetup b = setup("lambert");
    const Chart c = albedo_chart(b, directional_albedo(b, 64, EnvScheme::Cosine));
    EXPECT_THROW(write_chart((dir.path / "a.pdf").string(), c), std::runtime_error);
    EXPECT_THROW(write_chart((dir.path / "no" / "a.svg").string(), c), std::runtime_error);
    EXPECT_TRUE(std::filesystem::is_empty(dir.path));
}

} // namespace
} // namespace lobe::plot
