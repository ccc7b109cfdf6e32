// gl::backend() of lobe_gl_dl: liblobe_gl_backend.so loaded on first use (the lobe executable).
#include "runtime/gl/backend.h"
#include "runtime/modules/loader.h"

namespace lobe::gl {

const Backend& backend() {
    // a failed load throws, and is tried again (with the same message) at the next call
    static const Backend* table = modules::load_table<Backend>("liblobe_gl_backend.so", "lobe_gl_module",
                                                               "OpenGL (EGL, Mesa llvmpipe)");
    return *table;
}

} // namespace lobe::gl
