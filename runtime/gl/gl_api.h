// Internal: the OpenGL 4.5 core API. libOpenGL (GLVND) exports every core entry point up to 4.5, so the
// prototypes are linked directly; no loader is needed. Include only from runtime/gl/*.cpp.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <utility>

namespace lobe::gl::detail {

// Owns one GL object name; `Delete` is a function like glDeleteBuffers(n, names).
template <void (*Delete)(GLsizei, const GLuint*)> class Handle {
  public:
    Handle() = default;
    explicit Handle(GLuint name) : name_(name) {}
    Handle(Handle&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
    Handle& operator=(Handle&& other) noexcept {
        if (this != &other) {
            reset();
            name_ = std::exchange(other.name_, 0);
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { reset(); }

    GLuint get() const { return name_; }
    void reset() {
        if (name_) Delete(1, &name_);
        name_ = 0;
    }

  private:
    GLuint name_ = 0;
};

// glDeleteBuffers etc. are declared with GLAPI calling conventions; wrap them as plain functions.
inline void delete_buffers(GLsizei n, const GLuint* names) {
    glDeleteBuffers(n, names);
}
inline void delete_vertex_arrays(GLsizei n, const GLuint* names) {
    glDeleteVertexArrays(n, names);
}
inline void delete_framebuffers(GLsizei n, const GLuint* names) {
    glDeleteFramebuffers(n, names);
}
inline void delete_renderbuffers(GLsizei n, const GLuint* names) {
    glDeleteRenderbuffers(n, names);
}

using Buffer = Handle<delete_buffers>;
using VertexArray = Handle<delete_vertex_arrays>;
using Framebuffer = Handle<delete_framebuffers>;
using Renderbuffer = Handle<delete_renderbuffers>;

// Human-readable name of a glGetError code.
const char* error_name(GLenum error);

} // namespace lobe::gl::detail
