// Image files (OIIO): sRGB encoding, round trips, atomic writes, comparisons.
#include "runtime/image/compare.h"
#include "runtime/image/image_io.h"
#include "runtime/image/srgb.h"

#include <bit>
#include <cmath>
#include <filesystem>
#include <limits>
#include <gtest/gtest.h>
#include <csignal>
#include <sys/resource.h>
#include <unistd.h>

#include "tests/temp_dir.h"

namespace lobe {
namespace {

namespace fs = std::filesystem;

// A temporary folder per test (tests/temp_dir.h).
struct TempDir : test::TempDir {
    TempDir() : test::TempDir("lobe_image_test") {}
};

// A gradient with values over [0, 1.5] (and a few exact zeros and ones).
ImageData gradient(int w, int h) {
    ImageData img{w, h, std::vector<float>(size_t(w * h * 3))};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                img.rgb[size_t((y * w + x) * 3 + c)] = float(x + y * w) / float(w * h - 1) *
                                                       (c == 0 ? 1.5f : 1.0f) *
                                                       (c == 2 ? float(y % 2) : 1.0f);
    return img;
}

TEST(Srgb, TransferFunction) {
    EXPECT_EQ(linear_to_srgb8(0.0f), 0);
    EXPECT_EQ(linear_to_srgb8(1.0f), 255);
    EXPECT_EQ(linear_to_srgb8(0.5f), 188); // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354 -> 187.5 + 0.03
    EXPECT_EQ(linear_to_srgb8(0.001f), 3); // linear segment: 12.92e-3 * 255 = 3.29
    EXPECT_EQ(linear_to_srgb8(-1.0f), 0);
    EXPECT_EQ(linear_to_srgb8(7.0f), 255);
    EXPECT_EQ(linear_to_srgb8(std::nanf("")), 0);
    EXPECT_NEAR(srgb_encode(0.0031308), 0.04045, 1e-5); // the two pieces meet
    for (double x : {0.0, 0.002, 0.01, 0.2, 0.5, 0.9, 1.0})
        EXPECT_NEAR(srgb_decode(srgb_encode(x)), x, 1e-12);
    // Round half up: find an input encoding to exactly k + 0.5 and check both sides.
    double v = 100.5 / 255.0, x = srgb_decode(v);
    EXPECT_EQ(linear_to_srgb8(float(std::nextafter(x, 1.0) + 1e-7)), 101);
    EXPECT_EQ(linear_to_srgb8(float(x - 1e-6)), 100);
}

// to_srgb8 answers from tables (srgb.cpp); it must give linear_to_srgb8's byte for every float.
// Every float of [0, 1] is 1.07e9 values (about a minute: checked once when the tables were written);
// here a stride through all of them, every float near each step the stride crosses (where a table
// off by one would show), and the values outside [0, 1].
TEST(Srgb, TablesGiveTheFormulasByteForEveryFloat) {
    auto same = [](uint32_t bits) {
        const float f = std::bit_cast<float>(bits);
        return linear_to_srgb8_table(f) == linear_to_srgb8(f);
    };
    const uint32_t one = std::bit_cast<uint32_t>(1.0f);
    size_t checked = 0, steps = 0;
    uint8_t last = 0;
    for (uint32_t b = 0; b <= one; b += 4099) {
        const uint8_t byte = linear_to_srgb8(std::bit_cast<float>(b));
        if (byte != last) { // a step lies in (b - 4099, b]: check every float there
            ++steps;
            for (uint32_t c = b >= 4099 ? b - 4099 : 0; c <= b; ++c, ++checked)
                ASSERT_TRUE(same(c)) << std::bit_cast<float>(c);
            last = byte;
        }
        ASSERT_TRUE(same(b)) << std::bit_cast<float>(b);
        ++checked;
    }
    EXPECT_EQ(steps, 255u); // every byte value is reached
    EXPECT_GT(checked, 1000000u);
    for (float f : {-0.0f, -1e-30f, -1.0f, 1.0f, 1.0000001f, 7.0f, 1e38f,
                    std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                    std::nanf(""), -std::nanf(""), std::numeric_limits<float>::denorm_min()})
        EXPECT_EQ(linear_to_srgb8_table(f), linear_to_srgb8(f)) << f;
    const float values[] = {0.0f, 0.25f, 0.5f, 2.0f};
    EXPECT_EQ(to_srgb8(values, 4), (std::vector<uint8_t>{0, 137, 188, 255}));
}

TEST(ImageIo, PngRoundTripWithin8BitQuantization) {
    TempDir dir;
    ImageData img = gradient(37, 11);
    write_image(dir.path / "g.png", img);
    ImageData back = read_image(dir.path / "g.png");
    ASSERT_EQ(back.width, 37);
    ASSERT_EQ(back.height, 11);
    for (size_t i = 0; i < img.rgb.size(); ++i) {
        float want = std::clamp(img.rgb[i], 0.0f, 1.0f);
        // Exactly the decoded 8-bit value, which is within half a step of the encoded original.
        EXPECT_FLOAT_EQ(back.rgb[i], float(srgb_decode(linear_to_srgb8(img.rgb[i]) / 255.0))) << i;
        EXPECT_LE(std::abs(srgb_encode(back.rgb[i]) - srgb_encode(want)), 0.5 / 255.0 + 1e-6) << i;
    }
}

TEST(ImageIo, ExrRoundTripIsExact) {
    TempDir dir;
    ImageData img = gradient(16, 9);
    img.rgb[5] = 1e-7f;
    img.rgb[6] = 123.456f;
    write_image(dir.path / "g.exr", img);
    ImageData back = read_image(dir.path / "g.exr");
    EXPECT_EQ(back.rgb, img.rgb);
}

TEST(ImageIo, OtherFormats) {
    TempDir dir;
    ImageData img = gradient(20, 10);
    write_image(dir.path / "g.hdr", img); // RGBE: 8-bit mantissas
    ImageData hdr = read_image(dir.path / "g.hdr");
    for (size_t i = 0; i < img.rgb.size(); ++i) {
        size_t p = i / 3 * 3; // RGBE shares one exponent per pixel: error relative to the largest channel
        float largest = std::max({img.rgb[p], img.rgb[p + 1], img.rgb[p + 2]});
        EXPECT_NEAR(hdr.rgb[i], img.rgb[i], 0.01f * largest + 1e-6f) << i;
    }
    write_image(dir.path / "g.TIF", img);
    EXPECT_EQ(read_image(dir.path / "g.TIF").rgb, read_image([&] {
                                                      write_image(dir.path / "g2.png", img);
                                                      return dir.path / "g2.png";
                                                  }())
                                                      .rgb);
    write_image(dir.path / "g.jpg", img);
    EXPECT_EQ(read_image(dir.path / "g.jpg").width, 20);
}

TEST(ImageIo, FailedWritesLeaveNoFile) {
    TempDir dir;
    ImageData img = gradient(4, 4);
    EXPECT_THROW(write_image(dir.path / "x.bmpx", img), ImageError);
    EXPECT_THROW(write_image(dir.path / "noext", img), ImageError);
    EXPECT_THROW(write_image(dir.path / "missing" / "x.png", img), ImageError);
    EXPECT_EQ(dir.entries(), 0u); // no partial or temporary file anywhere
    try {
        write_image(dir.path / "x.gif", img);
    } catch (const ImageError& e) {
        EXPECT_EQ(std::string(e.what()),
                  (dir.path / "x.gif").string() +
                      ": cannot write: unknown image extension '.gif' (expected .png, .jpg, "
                      ".jpeg, .tif, .tiff, .exr or .hdr)");
    }
    // A directory in the way: the write fails at the rename and the temporary file is removed.
    fs::create_directories(dir.path / "taken.png" / "sub");
    EXPECT_THROW(write_image(dir.path / "taken.png", img), ImageError);
    EXPECT_EQ(dir.entries(), 1u);
    // Success leaves exactly the file.
    write_image(dir.path / "ok.exr", img);
    EXPECT_EQ(dir.entries(), 2u);
    EXPECT_THROW(read_image(dir.path / "none.png"), ImageError);
}

// A full disk, simulated by a file-size limit (RLIMIT_FSIZE's soft limit: writes past it fail with
// EFBIG, SIGXFSZ ignored as lobe's main does): every format fails with an ImageError naming the
// file, and leaves nothing behind. Before the encoders wrote to memory, PNG reported success with a
// truncated file and libjpeg exited the process, leaving its temporary. .png is libpng's in-process
// path (png_write.h), the others OIIO's.
TEST(ImageIo, AFullDiskLeavesNoFileInAnyFormat) {
    TempDir dir;
    ImageData img = gradient(256, 256); // noise: every format's file is well over the 4 KiB allowed
    uint32_t bits = 12345;
    for (float& v : img.rgb) v = float((bits = bits * 1664525u + 1013904223u) >> 8) / float(1 << 24);
    rlimit saved{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
    auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = saved;
    small.rlim_cur = 4096;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    for (const char* ext : {".png", ".jpg", ".tif", ".exr", ".hdr"}) {
        const fs::path out = dir.path / (std::string("full") + ext);
        try {
            write_image(out, img);
            ADD_FAILURE() << ext << ": no error";
        } catch (const ImageError& e) {
            const std::string msg = e.what(); // libtiff words its own error
            EXPECT_EQ(msg.rfind(out.string() + ": ", 0), 0u) << msg;
            EXPECT_TRUE(msg.find("File too large") != std::string::npos ||
                        (std::string(ext) == ".tif" && msg.find("Write error") != std::string::npos))
                << msg;
        }
        EXPECT_EQ(dir.entries(), 0u) << ext;
    }
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &saved), 0);
    std::signal(SIGXFSZ, old_handler);
    write_image(dir.path / "fine.png", img); // the same image without the limit
    EXPECT_EQ(read_image(dir.path / "fine.png").width, 256);
}

TEST(Compare, OslThresholds) {
    ImageData a = gradient(200, 100), b = a;
    CompareResult r = compare_images(a, b);
    EXPECT_TRUE(r.pass);
    EXPECT_EQ(r.max_error, 0.0);
    EXPECT_EQ(r.pixels, 20000u);

    for (float& v : b.rgb) v += 0.003f; // everywhere, below the fail threshold
    r = compare_images(a, b);
    EXPECT_TRUE(r.pass) << r.summary();
    EXPECT_EQ(r.fail_count, 0u);

    // 0.02 % of 20000 pixels is 4, but like idiff the limit is computed from the float 0.02f, so it is just
    // under 4: three failed pixels pass, four fail.
    b = a;
    b.rgb[3 * 4321 + 1] += 0.005f;
    b.rgb[3 * 17] += 0.006f;
    b.rgb[3 * 9000 + 2] += 0.005f;
    r = compare_images(a, b);
    EXPECT_TRUE(r.pass) << r.summary();
    EXPECT_EQ(r.fail_count, 3u);
    EXPECT_EQ(r.max_x, 17);
    EXPECT_EQ(r.max_y, 0);
    EXPECT_EQ(r.max_channel, 0);
    EXPECT_NEAR(r.max_error, 0.006, 1e-6);
    b.rgb[3 * 399] += 0.005f;
    r = compare_images(a, b);
    EXPECT_FALSE(r.pass) << r.summary();
    EXPECT_EQ(r.fail_count, 4u);

    b = a;
    b.rgb[3 * 500 + 2] += 0.011f; // a single value over the hard limit
    r = compare_images(a, b);
    EXPECT_FALSE(r.pass) << r.summary();
    EXPECT_EQ(r.fail_count, 1u);
    CompareThresholds loose;
    loose.hardfail = 0.02f;
    EXPECT_TRUE(compare_images(a, b, loose).pass);

    ImageData c = gradient(200, 99);
    r = compare_images(a, c);
    EXPECT_FALSE(r.pass);
    EXPECT_TRUE(r.size_mismatch);
}

TEST(Compare, FilesLikeIdiff) {
    TempDir dir;
    ImageData a = gradient(30, 30);
    write_image(dir.path / "a.png", a);
    write_image(dir.path / "b.png", a);
    EXPECT_TRUE(compare_image_files(dir.path / "a.png", dir.path / "b.png").pass);
    a.rgb[0] = 1.0f; // the first pixel's red goes from 0 to 255: error 1.0 in stored values
    write_image(dir.path / "b.png", a);
    CompareResult r = compare_image_files(dir.path / "a.png", dir.path / "b.png");
    EXPECT_FALSE(r.pass);
    EXPECT_FLOAT_EQ(float(r.max_error), 1.0f);
}

} // namespace
} // namespace lobe
