// PNG written in-process with libpng (runtime/image/png_write.h) against OpenImageIO's PNG writer,
// which wrote every .png before: the same file byte for byte, and the same 8-bit values decoded.
#include "runtime/image/image_io.h"
#include "runtime/image/oiio.h"
#include "runtime/image/png_write.h"
#include "runtime/image/srgb.h"

#include <OpenImageIO/imageio.h>
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <limits>

#include "tests/temp_dir.h"

namespace lobe {
namespace {

namespace fs = std::filesystem;

struct TempDir : test::TempDir {
    TempDir() : test::TempDir("lobe_png_test") {}
};

std::vector<unsigned char> bytes_of(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// The file's pixels as stored, 8-bit RGB, decoded by OIIO (no conversion).
std::vector<uint8_t> decoded_srgb8(const fs::path& p, int& w, int& h) {
    auto in = OIIO::ImageInput::open(p.string());
    EXPECT_TRUE(in) << OIIO::geterror();
    if (!in) return {};
    w = in->spec().width, h = in->spec().height;
    EXPECT_EQ(in->spec().nchannels, 3);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT8);
    std::vector<uint8_t> px(size_t(w) * size_t(h) * 3);
    EXPECT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data())) << in->geterror();
    return px;
}

// Noise over [-0.25, 1.25] with the values lobe clamps (negatives, over 1, inf, NaN, -0) mixed in:
// rows that libpng's adaptive filter treats differently, and more than one IDAT chunk when large.
ImageData noise(int w, int h, uint32_t seed) {
    ImageData img{w, h, std::vector<float>(size_t(w) * size_t(h) * 3)};
    for (size_t i = 0; i < img.rgb.size(); ++i) {
        seed = seed * 1664525u + 1013904223u;
        img.rgb[i] = float(seed >> 8) / float(1 << 24) * 1.5f - 0.25f;
        if (i % 97 == 0) img.rgb[i] = std::numeric_limits<float>::infinity();
        if (i % 101 == 0) img.rgb[i] = std::nanf("");
        if (i % 103 == 0) img.rgb[i] = -0.0f;
        if ((i / 3) % 211 < 40) img.rgb[i] = float(i % 7) / 6.0f; // flat-ish runs
    }
    return img;
}

TEST(PngWrite, SameFileAsOpenImageIO) {
    TempDir dir;
    for (auto [w, h] : {std::pair{1, 1}, {37, 11}, {16, 16}, {320, 200}, {3, 500}}) {
        const ImageData img = noise(w, h, uint32_t(w * 1000 + h));
        const fs::path ours = dir.path / "ours.png", theirs = dir.path / "theirs.png";
        write_image(ours, img);                                           // libpng (image_api.cpp)
        oiio::write_image(theirs, img.width, img.height, img.rgb.data()); // OIIO, as before
        const auto a = bytes_of(ours), b = bytes_of(theirs);
        ASSERT_GT(a.size(), 8u);
        EXPECT_EQ(a, b) << w << "x" << h << ": the files differ (sizes " << a.size() << ", " << b.size()
                        << ")";
        // and, whatever the bytes, the decoded 8-bit values are lobe's quantization of the pixels
        int wa = 0, ha = 0, wb = 0, hb = 0;
        const auto pa = decoded_srgb8(ours, wa, ha), pb = decoded_srgb8(theirs, wb, hb);
        EXPECT_EQ(wa, w);
        EXPECT_EQ(ha, h);
        EXPECT_EQ(pa, pb) << w << "x" << h;
        EXPECT_EQ(pa, to_srgb8(img.rgb.data(), img.rgb.size())) << w << "x" << h;
    }
}

TEST(PngWrite, ReadsBackAsSrgb) {
    TempDir dir;
    const ImageData img = noise(20, 10, 7);
    write_image(dir.path / "x.png", img);
    auto in = OIIO::ImageInput::open((dir.path / "x.png").string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().get_string_attribute("oiio:ColorSpace"), "sRGB");
    // and as .tif (OIIO, the same 8-bit bytes): the same decoded image
    write_image(dir.path / "x.tif", img);
    EXPECT_EQ(read_image(dir.path / "x.png").rgb, read_image(dir.path / "x.tif").rgb);
}

// libpng's own errors come back as an ImageError naming the file (its error handler longjmps out of
// the encoder, not out of lobe), and nothing is written: libpng refuses widths over 10^6 by default.
TEST(PngWrite, EncoderErrorLeavesNoFile) {
    TempDir dir;
    const int w = 1000001;
    std::vector<float> row(size_t(w) * 3, 0.5f);
    const fs::path out = dir.path / "wide.png";
    try {
        write_image(out, w, 1, row.data());
        ADD_FAILURE() << "no error";
    } catch (const ImageError& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.rfind(out.string() + ": cannot write: ", 0), 0u) << msg;
        EXPECT_NE(msg.find("width"), std::string::npos) << msg;
    }
    EXPECT_EQ(dir.entries(), 0u);
    std::vector<unsigned char> file;
    std::string error;
    const uint8_t px[3] = {1, 2, 3};
    EXPECT_FALSE(encode_png_srgb8(0, 1, px, file, error));
    EXPECT_TRUE(encode_png_srgb8(1, 1, px, file, error)) << error; // the encoder is usable after a failure
}

} // namespace
} // namespace lobe
