#include "runtime/gl/render_target.h"

namespace lobe::gl::detail {

bool RenderTarget::bind(int width, int height, std::string& error) {
    if (width != width_ || height != height_ || !framebuffer_.get()) {
        GLint max_size = 0;
        glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
        if (width < 1 || height < 1 || width > max_size || height > max_size) {
            error = "render target " + std::to_string(width) + "x" + std::to_string(height) +
                    " is outside 1.." + std::to_string(max_size);
            return false;
        }
        GLuint names[3] = {};
        glCreateFramebuffers(1, &names[0]);
        glCreateRenderbuffers(2, &names[1]);
        framebuffer_ = Framebuffer(names[0]);
        color_ = Renderbuffer(names[1]);
        depth_ = Renderbuffer(names[2]);
        glNamedRenderbufferStorage(color_.get(), GL_RGBA32F, width, height);
        glNamedRenderbufferStorage(depth_.get(), GL_DEPTH_COMPONENT32F, width, height);
        glNamedFramebufferRenderbuffer(framebuffer_.get(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                       color_.get());
        glNamedFramebufferRenderbuffer(framebuffer_.get(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                       depth_.get());
        const GLenum status = glCheckNamedFramebufferStatus(framebuffer_.get(), GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            error = "framebuffer incomplete (status " + std::to_string(status) + ")";
            framebuffer_.reset();
            return false;
        }
        width_ = width;
        height_ = height;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
    glNamedFramebufferDrawBuffer(framebuffer_.get(), GL_COLOR_ATTACHMENT0);
    glNamedFramebufferReadBuffer(framebuffer_.get(), GL_COLOR_ATTACHMENT0);
    return true;
}

RenderTarget& shared_render_target() {
    static RenderTarget* target = new RenderTarget; // lives as long as the context (never destroyed)
    return *target;
}

} // namespace lobe::gl::detail
