#include "runtime/image/oiio.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

namespace lobe::oiio {

bool draw_text(int width, int height, float* rgb, const std::vector<TextLabel>& labels,
               const std::string& font, const float colour[3]) {
    using AX = OIIO::ImageBufAlgo::TextAlignX;
    // wraps the caller's pixels: render_text draws into them
    OIIO::ImageBuf buf(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT), rgb);
    for (const TextLabel& t : labels) {
        const AX align = t.align == TextAlign::Center  ? AX::Center
                         : t.align == TextAlign::Right ? AX::Right
                                                       : AX::Left;
        if (!OIIO::ImageBufAlgo::render_text(buf, t.x, t.y, t.text, t.size, font,
                                             OIIO::cspan<float>(colour, 3), align)) {
            OIIO::geterror(); // a font OIIO cannot open: leave the rest unlabelled
            return false;
        }
    }
    return true;
}

} // namespace lobe::oiio
