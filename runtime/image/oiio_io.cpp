#include "runtime/image/oiio.h"

#include "runtime/image/image_path.h"
#include "runtime/image/srgb.h"
#include "runtime/io/atomic_write.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <system_error>
#include <unistd.h>

namespace lobe::oiio {

namespace fs = std::filesystem;

namespace {

// Encodes the image with OIIO into `file`, or into memory when `memory` is given (a proxy).
void encode_with_oiio(const fs::path& file, const fs::path& shown, int width, int height, Encoding enc,
                      const float* rgb, OIIO::Filesystem::IOProxy* memory) {
    auto fail = [&](const std::string& why) { return ImageError(shown.string() + ": cannot write: " + why); };
    auto out = OIIO::ImageOutput::create(file.string());
    if (!out) throw fail(OIIO::geterror());
    if (memory && !out->set_ioproxy(memory)) throw fail(out->geterror());
    size_t n = size_t(width) * size_t(height) * 3;
    bool ok;
    if (enc == Encoding::Srgb8) {
        const std::vector<uint8_t> bytes = to_srgb8(rgb, n);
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

// TIFF through a file: OIIO 2.4's TIFF writer into a memory proxy produces a file without its
// ImageLength field. libtiff reports write errors itself; the file is fsync'd before the rename.
void write_through_file(const fs::path& path, int width, int height, Encoding enc, const float* rgb) {
    const fs::path tmp = temporary_path(path);
    try {
        encode_with_oiio(tmp, path, width, height, enc, rgb, nullptr);
        const int fd = ::open(tmp.c_str(), O_RDONLY);
        const bool synced = fd >= 0 && ::fsync(fd) == 0;
        const int err = errno;
        if (fd >= 0) ::close(fd);
        if (!synced) throw ImageError(path.string() + ": write failed: " + std::strerror(err));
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

} // namespace

void write_image(const fs::path& path, int width, int height, const float* rgb_linear) {
    Encoding enc = encoding_for(path);
    const std::string ext = lower_extension(path);
    if (ext == ".tif" || ext == ".tiff") return write_through_file(path, width, height, enc, rgb_linear);
    // the other formats are encoded in memory, so the encoder never meets a full disk (PNG's
    // reported success with a truncated file; libjpeg exited the process), then written by
    // write_bytes_atomic's checked, fsync'd writes
    OIIO::Filesystem::IOVecOutput memory;
    encode_with_oiio(path, path, width, height, enc, rgb_linear, &memory);
    std::string error;
    if (!write_bytes_atomic(path.string(), memory.buffer(), &error)) throw ImageError(error);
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

} // namespace lobe::oiio
