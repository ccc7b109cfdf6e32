#include "runtime/image/oiio.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

namespace lobe::oiio {

namespace {

CompareResult compare_bufs(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, const CompareThresholds& t) {
    CompareResult r;
    const OIIO::ImageSpec &sa = a.spec(), &sb = b.spec();
    if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels) {
        r.size_mismatch = true;
        return r;
    }
    OIIO::ImageBufAlgo::CompareResults c = OIIO::ImageBufAlgo::compare(a, b, t.fail, t.fail);
    // OIIO 2.4 also sets `error` (with no message) when values exceed failthresh: only a message is an error.
    if (c.error) {
        std::string msg = OIIO::geterror();
        if (!msg.empty()) throw ImageError("compare_images: " + msg);
    }
    r.max_error = c.maxerror;
    r.mean_error = c.meanerror;
    r.rms_error = c.rms_error;
    r.psnr = c.PSNR;
    r.max_x = c.maxx;
    r.max_y = c.maxy;
    r.max_channel = c.maxc;
    r.fail_count = c.nfail;
    r.pixels = uint64_t(sa.width) * uint64_t(sa.height);
    // idiff: nfail > failpercent / 100.0 * npels, with failpercent a float (0.02f is just below 0.02).
    double allowed = t.failpercent / 100.0 * double(r.pixels == 0 ? 1 : r.pixels);
    r.pass = !(double(c.nfail) > allowed || c.maxerror > t.hardfail); // idiff's rule
    return r;
}

OIIO::ImageBuf to_buf(const ImageData& img) {
    if (img.rgb.size() != size_t(img.width) * size_t(img.height) * 3)
        throw ImageError("compare_images: pixel count does not match the size");
    OIIO::ImageBuf buf(OIIO::ImageSpec(img.width, img.height, 3, OIIO::TypeDesc::FLOAT));
    buf.set_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, img.rgb.data());
    return buf;
}

} // namespace

CompareResult compare_images(const ImageData& a, const ImageData& b, const CompareThresholds& t) {
    return compare_bufs(to_buf(a), to_buf(b), t);
}

CompareResult compare_image_files(const std::filesystem::path& a, const std::filesystem::path& b,
                                  const CompareThresholds& t) {
    OIIO::ImageBuf ba(a.string()), bb(b.string());
    // Read as float, as idiff does.
    if (!ba.read(0, 0, true, OIIO::TypeDesc::FLOAT))
        throw ImageError(a.string() + ": cannot read: " + ba.geterror());
    if (!bb.read(0, 0, true, OIIO::TypeDesc::FLOAT))
        throw ImageError(b.string() + ": cannot read: " + bb.geterror());
    return compare_bufs(ba, bb, t);
}

} // namespace lobe::oiio
