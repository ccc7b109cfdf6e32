// Analytic oracles for the CPU renderer (docs/rendering.md, ../shared/oracles/README.md):
// a Lambert sphere (brdf 1/pi) under a directional light of intensity pi shows max(N·L, 0);
// its image integral is (2/3)(sin g + (pi - g) cos g); under a uniform sky every pixel is rho·L.
#include <cmath>
#include <filesystem>

#include "runtime/image/image_io.h"

#include "tests/render/render_util.h"

namespace lobe {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Pixel centre -> point on the view plane, for the orthographic camera of lambert_sphere_scene.
void pixel_to_plane(int x, int y, int size, double height, double& px, double& py) {
    px = ((x + 0.5) / size - 0.5) * height;
    py = (0.5 - (y + 0.5) / size) * height;
}

TEST(Analytic, LambertSphereShowsTheCosineAtEveryPixelCentre) {
    const int size = 96;
    const double height = 2.2;
    // The mesh's interpolated normals differ from the sphere's by O(h^2): at 1024 x 512 segments the
    // interior N·V >= 0.7 is within 6e-6 (256: 1e-4, 512: 2.6e-5), so 1e-5 tests the shading.
    const auto exr = std::filesystem::temp_directory_path() / "lobe_lambert_sphere.exr";
    for (double gamma_deg : {0.0, 60.0}) {
        SCOPED_TRACE(gamma_deg);
        const double g = gamma_deg * kPi / 180.0;
        RenderResult rendered = test::render_json(test::lambert_sphere_scene(size, height, g, 1, 1024));
        write_image(exr, rendered.image.width, rendered.image.height, rendered.image.rgb.data());
        ImageData back = read_image(exr);
        std::filesystem::remove(exr);
        ASSERT_EQ(back.rgb, std::vector<float>(rendered.image.rgb.begin(), rendered.image.rgb.end())); // EXR keeps the floats
        const raster::Framebuffer& img = rendered.image;
        int checked = 0;
        double worst = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                double px, py;
                pixel_to_plane(x, y, size, height, px, py);
                double r2 = px * px + py * py;
                if (r2 > 0.5) continue; // the tessellated silhouette differs from the sphere's
                double nz = std::sqrt(1.0 - r2);
                double want = std::max(0.0, px * std::sin(g) + nz * std::cos(g));
                worst = std::max(worst, std::fabs(img.at(x, y).x - want));
                ++checked;
            }
        EXPECT_GT(checked, 2000);
        EXPECT_LE(worst, 1e-5);
    }
}

TEST(Analytic, ImageIntegralConvergesToTheClosedForm) {
    const int size = 192;
    const double height = 2.2, area = (height / size) * (height / size);
    for (double gamma_deg : {0.0, 60.0, 90.0}) {
        SCOPED_TRACE(gamma_deg);
        const double g = gamma_deg * kPi / 180.0;
        RenderResult r = test::render_json(test::lambert_sphere_scene(size, height, g, 16, 512));
        double sum = 0;
        for (float v : r.image.rgb) sum += v;
        sum /= 3.0;
        double want = (2.0 / 3.0) * (std::sin(g) + (kPi - g) * std::cos(g));
        EXPECT_NEAR(sum * area, want, 2e-3 * std::max(1.0, want)) << "want " << want;
    }
}

TEST(Analytic, UniformEnvironmentGivesAlbedoTimesRadiance) {
    const std::string env = R"({ "type": "environment", "color": [1, 0.5, 0.25], "intensity": 2 })";
    RenderResult r = test::render_json(test::lambert_sphere_scene(64, 2.2, 0, 1, 64, env, "[0.7, 0.7, 0.7]"));
    int covered = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            glm::vec3 c = r.image.at(x, y);
            if (c == glm::vec3(0.0f)) continue; // background
            ++covered;
            EXPECT_NEAR(c.x, 0.7 * 2.0, 2e-6);
            EXPECT_NEAR(c.y, 0.7 * 1.0, 2e-6);
            EXPECT_NEAR(c.z, 0.7 * 0.5, 2e-6);
        }
    EXPECT_GT(covered, 2000);
}

TEST(Analytic, PointLightFollowsTheInverseSquareLaw) {
    // a plane facing the camera, a point light on the axis at distance d: E = I cos / d^2
    for (double d : {1.0, 2.0, 4.0}) {
        std::ostringstream s;
        s << R"({ "image": { "width": 9, "height": 9 },
  "camera": { "type": "orthographic", "eye": [0, 0, 5], "target": [0, 0, 0], "height": 2 },
  "lights": [ { "type": "point", "position": [0, 0, )"
          << d << R"(], "intensity": 10 } ],
  "materials": { "m": { "shader": "lambert", "params": { "kd": [1, 1, 1] } } },
  "objects": [ { "mesh": "plane", "size": 4, "material": "m", "transform": { "rotate": [90, 0, 0] } } ] })";
        RenderResult r = test::render_json(s.str());
        EXPECT_NEAR(r.image.at(4, 4).x, 10.0 / (d * d) / kPi, 1e-5) << "d = " << d;
    }
}

} // namespace
} // namespace lobe
