// The GL harness behind `lobe render --backend gl` (runtime/render/gl_render.cpp) and `lobe testgen
// --check` (runtime/testgen/bundle.h), as a table of
// functions that throw nothing: each returns false with the message in `error`.
//
// Two definitions of gl_backend(), one per library (runtime/gl/CMakeLists.txt): lobe_gl_direct
// calls the harness linked in (the tests, the benchmarks, and the module itself); lobe_gl_dl loads
// liblobe_gl_backend.so on first use (the lobe executable, which so never links EGL/GL).
#pragma once

#include "runtime/gl/scene_draw.h"
#include "runtime/testgen/bundle.h"

#include <string>

namespace lobe::gl {

struct Backend {
    static constexpr int kAbi = 2; // bump when the table or a type it passes changes
    int abi = kAbi;
    int size = sizeof(Backend);
    bool (*open_context)(ContextInfo& info, std::string& error);
    bool (*draw_scene)(const SceneDrawJob& job, SceneDrawResult& out, std::string& error);
    // `lobe testgen --check`: testgen::check_bundle's exit code in `rc`, its report in `output`.
    bool (*check_bundle)(const std::string& dir, const testgen::CheckOptions& options, int& rc,
                         std::string& output, std::string& error);
};

// The table; lobe_gl_dl's loads the module the first time and throws modules::ModuleError (a
// std::runtime_error) naming it when it cannot be loaded.
const Backend& backend();

} // namespace lobe::gl
