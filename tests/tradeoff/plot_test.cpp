// Plot geometry, the SVG (well-formed XML, its parts) and the PNG (size, pixels where points must be).
#include "runtime/tradeoff/plot_layout.h"
#include "runtime/tradeoff/plot_png.h"
#include "runtime/tradeoff/svg.h"
#include "sweep_table.h"
#include "xml_check.h"

#include <OpenImageIO/imageio.h>
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <unistd.h>

#include "tests/temp_dir.h"

namespace lobe::tradeoff {
namespace {

using namespace test;
namespace fs = std::filesystem;

PlotOptions options(std::string font, std::string title = "", int width = 820, int height = 520) {
    PlotOptions o;
    o.font = std::move(font);
    o.title = std::move(title);
    o.width = width;
    o.height = height;
    return o;
}

size_t count(const std::string& s, const std::string& what) {
    size_t n = 0;
    for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
    return n;
}

TEST(XmlCheck, CatchesBrokenDocuments) {
    EXPECT_EQ(xml_problem("<?xml version=\"1.0\"?>\n<a x=\"1\"><b/><c y='2'>t &amp; &#38;</c></a>\n"), "");
    EXPECT_NE(xml_problem("<a><b></a></b>"), "");
    EXPECT_NE(xml_problem("<a>x & y</a>"), "");
    EXPECT_NE(xml_problem("<a x=1/>"), "");
    EXPECT_NE(xml_problem("<a x=\"1\" x=\"2\"/>"), "");
    EXPECT_NE(xml_problem("<a/><b/>"), "");
    EXPECT_NE(xml_problem("<a>"), "");
    EXPECT_NE(xml_problem("<a t=\"<\"/>"), "");
    EXPECT_NE(xml_problem("text<a/>"), "");
}

TEST(PlotLayout, DecadesAndZeroErrorFloor) {
    Table t = sweep_table();
    PlotLayout l = plot_layout(t, sweep_series(), {});
    // time 10..900 ms; rmse 0.02..0.08 and a 0 (the reference): one more decade below for it.
    EXPECT_EQ(l.x_lo, 1);
    EXPECT_EQ(l.x_hi, 3);
    EXPECT_EQ(l.y_lo, -3);
    EXPECT_EQ(l.y_hi, -1);
    EXPECT_DOUBLE_EQ(l.error_floor, 1e-3);
    EXPECT_DOUBLE_EQ(l.py(0), l.py(1e-3));
    EXPECT_LT(l.px(10), l.px(100));
    EXPECT_GT(l.py(0.01), l.py(0.1)); // y down
    // Decades are evenly spaced; everything plotted lies inside the plot area.
    EXPECT_NEAR(l.px(100) - l.px(10), l.px(1000) - l.px(100), 1e-9);
    for (const Row& r : t.rows) {
        PlotPoint p = l.at(r);
        EXPECT_GT(p.x, l.left);
        EXPECT_LT(p.x, l.right);
        EXPECT_GT(p.y, l.top);
        EXPECT_LT(p.y, l.bottom);
    }
    Table none;
    none.rows.push_back(t.rows[0]); // only the zero error
    PlotLayout z = plot_layout(none, {}, {});
    EXPECT_EQ(z.y_lo, -3);
    EXPECT_EQ(z.y_hi, 0);
    EXPECT_EQ(z.x_hi, z.x_lo + 1);
    // The floor's tick reads 0 (the decade under it holds nothing else); without zeros it is a decade.
    EXPECT_TRUE(l.zero_floor);
    EXPECT_EQ(l.y_label(-3), "0");
    EXPECT_EQ(l.y_label(-2), "0.01");
    Table nonzero = t;
    nonzero.rows.erase(nonzero.rows.begin());
    PlotLayout n = plot_layout(nonzero, {}, {});
    EXPECT_FALSE(n.zero_floor);
    EXPECT_EQ(n.y_lo, -2);
    EXPECT_EQ(n.y_label(-2), "0.01");
}

TEST(PlotLayout, DecadeLabels) {
    EXPECT_EQ(decade_label(0), "1");
    EXPECT_EQ(decade_label(3), "1000");
    EXPECT_EQ(decade_label(-1), "0.1");
    EXPECT_EQ(decade_label(-3), "0.001");
    EXPECT_EQ(decade_label(-4), "1e-04");
    EXPECT_EQ(decade_label(6), "1e+06");
}

TEST(PlotLayout, FrontIsAStepLine) {
    Table t = sweep_table();
    mark_front(t); // spp=1, math=fast, spp=4, spp=16
    PlotLayout l = plot_layout(t, sweep_series(), {});
    std::vector<PlotPoint> f = front_path(t, l);
    ASSERT_EQ(f.size(), 7u);
    EXPECT_DOUBLE_EQ(f[0].x, l.px(10));
    EXPECT_DOUBLE_EQ(f[0].y, l.py(0.08));
    for (size_t i = 1; i < f.size(); i += 2) {
        EXPECT_DOUBLE_EQ(f[i].y, f[i - 1].y); // right at the previous error...
        EXPECT_DOUBLE_EQ(f[i + 1].x, f[i].x); // ...then down
        EXPECT_GT(f[i + 1].y, f[i].y);
    }
    EXPECT_DOUBLE_EQ(f.back().x, l.px(160));
}

TEST(Svg, WellFormedWithItsParts) {
    Table t = sweep_table();
    mark_front(t);
    t.rows[4].config = "fast <&> \"q\"";
    std::vector<Series> s = sweep_series();
    s[1].name = "math & <more>";
    std::string svg = write_svg(t, s, options("", "materials.json"));
    EXPECT_EQ(xml_problem(svg), "") << svg;
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_EQ(count(svg, "<polyline"), 3u);    // two series, the front
    EXPECT_EQ(count(svg, "<circle"), 6u + 2u); // the series' points, two legend swatches
    for (const char* label : {">10<", ">100<", ">1000<", ">0<", ">0.01<", ">0.1<", ">time (ms)<", ">RMSE<",
                              ">Pareto front<", ">spp<", ">math &amp; &lt;more&gt;<", ">materials.json<",
                              "<title>fast &lt;&amp;&gt; &quot;q&quot;</title>"})
        EXPECT_NE(svg.find(label), std::string::npos) << label;
}

TEST(Svg, ZeroErrorRowHasAnOpenMarkerOnTheFloor) {
    Table t = sweep_table();
    std::vector<Series> s = {{"spp", {1, 2, 3, 0}}}; // the reference closes the sweep
    std::string svg = write_svg(t, s, {});
    EXPECT_EQ(xml_problem(svg), "");
    PlotLayout l = plot_layout(t, s, {});
    char want[96];
    std::snprintf(want, sizeof want, "cy=\"%.2f\" r=\"4\" stroke-width=\"1.5\" fill=\"#ffffff\"", l.py(0));
    EXPECT_NE(svg.find(want), std::string::npos) << want;
    EXPECT_EQ(svg.find("nan"), std::string::npos);
    EXPECT_EQ(svg.find("inf"), std::string::npos);
}

TEST(Svg, EmptyTableIsStillADocument) {
    EXPECT_EQ(xml_problem(write_svg(Table{}, {}, {})), "");
}

struct TempDir : ::lobe::test::TempDir {
    TempDir() : ::lobe::test::TempDir("lobe_tradeoff_test") {}
};

struct Png {
    int width = 0, height = 0, channels = 0;
    std::vector<uint8_t> pixels;
    std::array<int, 3> at(double x, double y) const {
        size_t i = (size_t(y) * size_t(width) + size_t(x)) * size_t(channels);
        return {pixels[i], pixels[i + 1], pixels[i + 2]};
    }
};

Png read_png(const fs::path& path) {
    auto in = OIIO::ImageInput::open(path.string());
    EXPECT_TRUE(in) << OIIO::geterror();
    Png p;
    if (!in) return p;
    p.width = in->spec().width;
    p.height = in->spec().height;
    p.channels = in->spec().nchannels;
    p.pixels.resize(size_t(p.width * p.height * p.channels));
    EXPECT_TRUE(in->read_image(0, 0, 0, p.channels, OIIO::TypeDesc::UINT8, p.pixels.data()));
    return p;
}

std::array<int, 3> bytes(std::array<double, 3> c) {
    return {int(std::lround(255 * c[0])), int(std::lround(255 * c[1])), int(std::lround(255 * c[2]))};
}

TEST(PlotPng, PointsWhereTheLayoutPutsThem) {
    TempDir dir;
    Table t = sweep_table();
    mark_front(t);
    std::vector<Series> s = {{"spp", {1, 2, 3, 0}}, {"math", {4, 5}}};
    PlotOptions o = options("none", "", 640, 400);
    EXPECT_FALSE(write_plot_png(t, s, dir.path / "plot.png", o)); // no text asked for
    Png png = read_png(dir.path / "plot.png");
    ASSERT_EQ(png.width, 640);
    ASSERT_EQ(png.height, 400);
    ASSERT_GE(png.channels, 3);
    PlotLayout l = plot_layout(t, s, o);
    // A filled marker's centre has the series' colour, exactly (8-bit sRGB of the palette).
    for (size_t row : {1u, 2u, 3u}) {
        PlotPoint p = l.at(t.rows[row]);
        EXPECT_EQ(png.at(p.x, p.y), bytes(series_colour(0))) << row;
    }
    for (size_t row : {4u, 5u}) {
        PlotPoint p = l.at(t.rows[row]);
        EXPECT_EQ(png.at(p.x, p.y), bytes(series_colour(1))) << row;
    }
    // The reference (rmse 0): an open marker on the floor: white inside, the colour on its ring.
    PlotPoint r = l.at(t.rows[0]);
    EXPECT_EQ(png.at(r.x, r.y), (std::array<int, 3>{255, 255, 255}));
    EXPECT_EQ(png.at(r.x + 4, r.y), bytes(series_colour(0)));
    // The background away from everything; the frame's corner.
    EXPECT_EQ(png.at(3, 3), (std::array<int, 3>{255, 255, 255}));
    EXPECT_NE(png.at(l.left, l.top), (std::array<int, 3>{255, 255, 255}));
    // The legend's swatches.
    EXPECT_EQ(png.at(l.legend_rows[1].x + 12, l.legend_rows[1].y), bytes(series_colour(1)));
}

TEST(PlotPng, LabelsWhenAFontIsThere) {
    Table t = sweep_table();
    std::vector<Series> s = sweep_series();
    PlotImage with = render_plot(t, s, {}), without = render_plot(t, s, options("none"));
    ASSERT_EQ(with.image.width, 820);
    ASSERT_EQ(with.image.height, 520);
    EXPECT_FALSE(without.labels);
    bool font = fs::exists("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
    if (font) {
        EXPECT_TRUE(with.labels);
    }
    // Text only adds pixels: the unlabelled plot differs exactly where labels were drawn.
    EXPECT_EQ(with.image.rgb != without.image.rgb, with.labels);
    // A font OIIO cannot open: drawn without text, no throw.
    EXPECT_FALSE(render_plot(t, s, options("/nonexistent/font.ttf")).labels);
}

} // namespace
} // namespace lobe::tradeoff
