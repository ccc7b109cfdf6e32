#include "runtime/image/image_io.h"

#include "runtime/image/srgb.h"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <atomic>
#include <cctype>
#include <system_error>
#include <unistd.h>

namespace lobe {

namespace fs = std::filesystem;

namespace {

enum class Encoding { Srgb8, Float };

std::string lower_extension(const fs::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return e;
}

Encoding encoding_for(const fs::path& path) {
    std::string e = lower_extension(path);
    if (e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".tif" || e == ".tiff") return Encoding::Srgb8;
    if (e == ".exr" || e == ".hdr") return Encoding::Float;
    throw ImageError(path.string() + ": cannot write: unknown image extension '" + e +
                     "' (expected .png, .jpg, .jpeg, .tif, .tiff, .exr or .hdr)");
}

// ".name.tmp-<pid>-<n>.ext" beside the target: same folder (so rename is atomic), same extension (so OIIO
// picks the same format), hidden and unique per process and call.
fs::path temporary_path(const fs::path& path) {
    static std::atomic<unsigned> counter{0};
    std::string name(1, '.'); // appended piecewise: `"." + string` trips a GCC 12 -Wrestrict false positive
    name += path.stem().string();
    name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    name += path.extension().string();
    return path.parent_path() / name;
}

void write_with_oiio(const fs::path& file, const fs::path& shown, int width, int height, Encoding enc,
                     const float* rgb) {
    auto fail = [&](const std::string& why) { return ImageError(shown.string() + ": cannot write: " + why); };
    auto out = OIIO::ImageOutput::create(file.string());
    if (!out) throw fail(OIIO::geterror());
    size_t n = size_t(width) * size_t(height) * 3;
    bool ok;
    if (enc == Encoding::Srgb8) {
        std::vector<uint8_t> bytes(n);
        for (size_t i = 0; i < n; ++i) bytes[i] = linear_to_srgb8(rgb[i]);
        OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
        spec.attribute("oiio:ColorSpace", "sRGB");
        ok = out->open(file.string(), spec) && out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
    } else {
        OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::FLOAT);
        spec.attribute("oiio:ColorSpace", "Linear");
        ok = out->open(file.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, rgb);
    }
    ok = out->close() && ok;
    if (!ok) {
        std::string why = out->geterror();
        throw fail(why.empty() ? OIIO::geterror() : why);
    }
}

} // namespace

void check_output_path(const fs::path& path) {
    encoding_for(path);
    fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw ImageError(path.string() + ": cannot write: no folder '" + dir.string() + "'");
}

void write_image(const fs::path& path, int width, int height, const float* rgb_linear) {
    Encoding enc = encoding_for(path);
    if (width <= 0 || height <= 0 || !rgb_linear)
        throw ImageError(path.string() + ": cannot write: empty image");
    fs::path tmp = temporary_path(path);
    try {
        write_with_oiio(tmp, path, width, height, enc, rgb_linear);
        fs::rename(tmp, path);
    } catch (const fs::filesystem_error& e) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw ImageError(path.string() + ": cannot write: " + e.code().message());
    } catch (...) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    }
}

void write_image(const fs::path& path, const ImageData& image) {
    if (image.rgb.size() != size_t(image.width) * size_t(image.height) * 3)
        throw ImageError(path.string() + ": cannot write: pixel count does not match the size");
    write_image(path, image.width, image.height, image.rgb.data());
}

ImageData read_image(const fs::path& path) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) throw ImageError(path.string() + ": cannot read: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    int nch = spec.nchannels;
    ImageData img;
    img.width = spec.width;
    img.height = spec.height;
    size_t npix = size_t(spec.width) * size_t(spec.height);
    std::vector<float> px(npix * size_t(nch));
    if (!in->read_image(0, 0, 0, nch, OIIO::TypeDesc::FLOAT, px.data()))
        throw ImageError(path.string() + ": cannot read: " + in->geterror());
    bool srgb = !spec.format.is_floating_point();
    img.rgb.resize(npix * 3);
    for (size_t i = 0; i < npix; ++i)
        for (int c = 0; c < 3; ++c) {
            float v = px[i * size_t(nch) + size_t(nch >= 3 ? c : 0)];
            img.rgb[i * 3 + size_t(c)] = srgb ? float(srgb_decode(v)) : v;
        }
    return img;
}

} // namespace lobe
