#include "runtime/gl/context.h"

#include "runtime/gl/gl_api.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <mutex>

namespace lobe::gl {
namespace {

bool has_word(const char* list, std::string_view word) {
    if (!list) return false;
    std::string_view rest(list);
    while (!rest.empty()) {
        const size_t end = rest.find(' ');
        if (rest.substr(0, end) == word) return true;
        if (end == std::string_view::npos) break;
        rest.remove_prefix(end + 1);
    }
    return false;
}

std::string egl_error(const char* what) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
    return std::string(what) + " failed (EGL error " + code + ")";
}

// Mesa's software device, so that a machine whose GPU vendor also provides EGL still gets llvmpipe.
EGLDisplay software_device_display() {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_word(client, "EGL_EXT_device_enumeration") || !has_word(client, "EGL_EXT_platform_device"))
        return EGL_NO_DISPLAY;
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto query_string =
        reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
    if (!query_devices || !query_string) return EGL_NO_DISPLAY;
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (!query_devices(16, devices, &count)) return EGL_NO_DISPLAY;
    for (EGLint i = 0; i < count; ++i)
        if (has_word(query_string(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software"))
            return eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    return EGL_NO_DISPLAY;
}

} // namespace

Context* Context::get(std::string* error) {
    static std::mutex mutex;
    static Context* instance = nullptr; // never destroyed: tearing down llvmpipe at exit gains nothing
    static std::string failure;
    std::lock_guard lock(mutex);
    if (!instance && failure.empty()) {
        instance = create(&failure);
        if (!instance && failure.empty()) failure = "OpenGL context creation failed";
    }
    if (!instance) {
        if (error) *error = "lobe gl: " + failure;
        return nullptr;
    }
    std::string why;
    if (!instance->make_current(&why)) {
        if (error) *error = "lobe gl: " + why;
        return nullptr;
    }
    return instance;
}

Context* Context::create(std::string* error) {
    // Mesa would otherwise write compiled shaders under ~/.cache and reuse them, which hides JIT cost from
    // benchmarks and leaves files behind in tests. An explicit non-empty setting by the user wins (Mesa
    // reads an empty value as "false", which would turn the cache on).
    const char* cache = std::getenv("MESA_SHADER_CACHE_DISABLE");
    if (!cache || !*cache) ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);

    const auto start = std::chrono::steady_clock::now();
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!client) {
        *error = "EGL has no client extensions (is libEGL / Mesa installed?)";
        return nullptr;
    }
    EGLDisplay display = software_device_display();
    std::string_view platform = "device (software)";
    if (display == EGL_NO_DISPLAY) {
        if (!has_word(client, "EGL_MESA_platform_surfaceless")) {
            *error = "EGL offers neither Mesa's software device nor EGL_MESA_platform_surfaceless "
                     "(install libegl-mesa0 and libgl1-mesa-dri)";
            return nullptr;
        }
        display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        platform = "surfaceless";
    }
    if (display == EGL_NO_DISPLAY) {
        *error = egl_error("eglGetPlatformDisplay");
        return nullptr;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
        *error = egl_error("eglInitialize");
        return nullptr;
    }
    const char* display_extensions = eglQueryString(display, EGL_EXTENSIONS);
    if (!has_word(display_extensions, "EGL_KHR_no_config_context") ||
        !has_word(display_extensions, "EGL_KHR_surfaceless_context")) {
        *error = "the EGL display lacks EGL_KHR_no_config_context / EGL_KHR_surfaceless_context";
        eglTerminate(display);
        return nullptr;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        *error = egl_error("eglBindAPI(EGL_OPENGL_API)");
        eglTerminate(display);
        return nullptr;
    }
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                 4,
                                 EGL_CONTEXT_MINOR_VERSION,
                                 5,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (context == EGL_NO_CONTEXT) {
        *error = egl_error("eglCreateContext(OpenGL 4.5 core)");
        eglTerminate(display);
        return nullptr;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        *error = egl_error("eglMakeCurrent");
        eglDestroyContext(display, context);
        eglTerminate(display);
        return nullptr;
    }
    const auto text = [](GLenum name) {
        const GLubyte* s = glGetString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
    };
    const std::string renderer = text(GL_RENDERER);
    if (renderer.find("llvmpipe") == std::string::npos) {
        *error = "renderer is '" + renderer + "', not llvmpipe";
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, context);
        eglTerminate(display);
        return nullptr;
    }
    auto* result = new Context;
    result->display_ = display;
    result->context_ = context;
    result->renderer_ = renderer;
    result->version_ = text(GL_VERSION);
    result->glsl_version_ = text(GL_SHADING_LANGUAGE_VERSION);
    result->platform_ = platform;
    result->creation_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
}

bool Context::make_current(std::string* error) {
    if (eglGetCurrentContext() == context_) return true;
    if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) return true;
    *error = egl_error("eglMakeCurrent (is the context current on another thread?)");
    return false;
}

bool Context::has_extension(std::string_view name) const {
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i)
        if (name == reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)))) return true;
    return false;
}

} // namespace lobe::gl
