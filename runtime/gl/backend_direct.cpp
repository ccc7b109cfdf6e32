// gl::backend() of lobe_gl_direct: the harness linked in (tests, benchmarks, liblobe_gl_backend.so).
#include "runtime/gl/backend.h"

#include <exception>
#include <sstream>

namespace lobe::gl {

namespace {

bool draw_scene_guarded(const SceneDrawJob& job, SceneDrawResult& out, std::string& error) {
    try {
        out = draw_scene(job);
        return true;
    } catch (const std::exception& e) {
        error = e.what();
    } catch (...) {
        error = "unknown error in the GL harness";
    }
    return false;
}

bool open_context_guarded(ContextInfo& info, std::string& error) {
    try {
        return open_context(info, error);
    } catch (const std::exception& e) {
        error = e.what();
    }
    return false;
}

bool check_bundle_guarded(const std::string& dir, const testgen::CheckOptions& options, int& rc,
                          std::string& output, std::string& error) {
    try {
        std::ostringstream out;
        rc = testgen::check_bundle(dir, options, out, &error);
        output = out.str();
        return true;
    } catch (const std::exception& e) {
        error = e.what();
    }
    return false;
}

const Backend kBackend = [] {
    Backend b;
    b.open_context = open_context_guarded;
    b.draw_scene = draw_scene_guarded;
    b.check_bundle = check_bundle_guarded;
    return b;
}();

} // namespace

const Backend& backend() {
    return kBackend;
}

} // namespace lobe::gl
