// liblobe_gl_backend.so: the GL harness (lobe_gl, EGL + OpenGL) behind one exported C entry point,
// loaded by the lobe executable for `render --backend gl` (backend_dl.cpp). Everything else is hidden.
#include "runtime/gl/backend.h"

extern "C" __attribute__((visibility("default"))) const lobe::gl::Backend* lobe_gl_module() {
    return &lobe::gl::backend();
}
