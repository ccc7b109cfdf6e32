// examples/scenes/matrices.json: ward_tbn.lobe (Ward's lobe through a TBN matrix) renders as
// ward_brushed.lobe (the same lobe with dot products) does. The scene is rendered as it is and with
// ward_brushed on both spheres; the two images pass idiff's thresholds (runtime/image/compare.h).
#include <filesystem>
#include <sstream>

#include "runtime/image/compare.h"
#include "tests/lang/test_util.h"
#include "tests/render/render_util.h"

namespace lobe {
namespace {

ImageData to_image(const raster::Framebuffer& f) {
    return {f.width, f.height, {f.rgb.begin(), f.rgb.end()}};
}

TEST(MatrixExample, WardThroughATbnMatrixRendersAsWardWithDots) {
    const std::filesystem::path scenes = std::filesystem::path(LOBE_SOURCE_DIR) / "examples" / "scenes";
    std::string json = test::read_text(scenes / "matrices.json");
    RenderOptions o;
    o.width = 160;
    o.height = 80;
    std::ostringstream diag;
    RenderResult with_matrices =
        render_scene(parse_scene(json, scenes, "matrices.json"), "matrices.json", o, diag);
    const std::string name = "ward_tbn.lobe";
    ASSERT_NE(json.find(name), std::string::npos);
    for (size_t at; (at = json.find(name)) != std::string::npos;)
        json.replace(at, name.size(), "ward_brushed.lobe");
    RenderResult with_dots = render_scene(parse_scene(json, scenes, "dots.json"), "dots.json", o, diag);
    EXPECT_EQ(diag.str(), "");
    CompareResult c = compare_images(to_image(with_matrices.image), to_image(with_dots.image));
    EXPECT_TRUE(c.pass) << c.summary();
    EXPECT_LT(c.max_error, 1e-4) << c.summary(); // float rounding only
    double sum = 0;
    for (float v : with_matrices.image.rgb) sum += v;
    EXPECT_GT(sum, 10.0); // something is lit
}

} // namespace
} // namespace lobe
