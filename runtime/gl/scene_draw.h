// A whole `--backend gl` frame as one call: programs from GLSL source, one pass per object, drawn
// (and redrawn for timing) into one frame. The data is plain (no GL types), so lobe can build it
// without loading EGL/GL and hand it to liblobe_gl_backend.so (backend.h).
#pragma once

#include "runtime/gl/draw.h"
#include "runtime/gl/uniforms.h"

#include <string>
#include <vector>

namespace lobe::gl {

struct SceneProgram {
    std::string material; // named in the error when the driver refuses the program
    std::string vertex, fragment;
};

struct ScenePass {
    int program = 0; // index into SceneDrawJob::programs
    Mesh mesh;
    std::vector<Uniform> uniforms;
};

struct SceneDrawJob {
    std::vector<SceneProgram> programs;
    std::vector<ScenePass> passes; // drawn in order into one frame
    DrawOptions options;
    int redraws = 0; // extra draws of the same frame, for steady-state timing
};

struct SceneDrawResult {
    double compile_ms = 0;         // compile + link of every program
    double first_draw_ms = 0;      // includes llvmpipe's JIT of the shaders
    double draw_ms = 0;            // the last draw
    std::vector<double> redraw_ms; // every redraw
    std::vector<float> rgb;        // options.width x options.height x 3, row 0 at the top
};

struct ContextInfo {
    std::string renderer;
    double creation_ms = 0;
};

// Context::get(): false with its error (or a default message) when OpenGL is unavailable.
bool open_context(ContextInfo& info, std::string& error);

// Throws std::runtime_error when OpenGL is unavailable, a program does not compile ("internal
// error: the emitted GLSL of material 'M' does not compile:" and the driver's log) or a draw fails.
SceneDrawResult draw_scene(const SceneDrawJob& job);

} // namespace lobe::gl
