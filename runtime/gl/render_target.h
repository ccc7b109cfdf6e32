// Internal: the off-screen framebuffer draw() renders into: GL_RGBA32F colour (no sRGB, no clamping, no
// dithering, no MSAA) and GL_DEPTH_COMPONENT32F depth. One per process, reused while the size is the same.
#pragma once

#include "runtime/gl/gl_api.h"

#include <string>

namespace lobe::gl::detail {

class RenderTarget {
  public:
    // Allocates (or keeps) storage of width × height and binds it as the draw and read framebuffer.
    bool bind(int width, int height, std::string& error);

  private:
    Framebuffer framebuffer_;
    Renderbuffer color_, depth_;
    int width_ = 0, height_ = 0;
};

RenderTarget& shared_render_target();

} // namespace lobe::gl::detail
