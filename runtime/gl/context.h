// The process's one headless OpenGL 4.5 core context, on Mesa llvmpipe through EGL (no X, no GPU).
#pragma once

#include <string>
#include <string_view>

namespace lobe::gl {

class Context {
  public:
    // Creates the context the first time (≈ 100-200 ms) and makes it current on the calling thread.
    // Returns nullptr and sets *error (if given) when EGL, the surfaceless/software platform or llvmpipe is
    // unavailable; a failure is remembered, later calls fail the same way. Use lobe::gl from one thread.
    static Context* get(std::string* error = nullptr);

    std::string renderer() const { return renderer_; } // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version() const { return version_; }   // GL_VERSION
    std::string glsl_version() const { return glsl_version_; }
    std::string_view platform() const { return platform_; } // "device (software)" or "surfaceless"
    double creation_ms() const { return creation_ms_; }     // eglInitialize .. first eglMakeCurrent
    bool has_extension(std::string_view name) const;

    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

  private:
    Context() = default;
    static Context* create(std::string* error);
    bool make_current(std::string* error);

    void* display_ = nullptr; // EGLDisplay
    void* context_ = nullptr; // EGLContext
    std::string renderer_, version_, glsl_version_;
    std::string_view platform_;
    double creation_ms_ = 0.0;
};

} // namespace lobe::gl
