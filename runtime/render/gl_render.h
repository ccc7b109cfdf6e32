// `lobe render --backend gl`: the same scene drawn by OpenGL (Mesa llvmpipe, headless) with the
// emitted `program` shaders of the very modules the CPU renderer interprets (material_setup.h),
// the same meshes, camera, pixel conventions and supersampling grid.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include "runtime/render/scene_renderer.h"

namespace lobe {

struct GlRenderStats {
    double context_ms = 0;         // EGL context creation (once per process)
    double compile_ms = 0;         // GLSL compile + link of every material
    double first_draw_ms = 0;      // includes llvmpipe's JIT of the shaders
    double draw_ms = 0;            // steady state: the frame drawn again (the last redraw)
    std::vector<double> redraw_ms; // every redraw
    std::string renderer;
};

struct GlRenderResult {
    raster::Framebuffer image;
    RenderStats stats;
    GlRenderStats gl;
};

// Throws SceneError for bad scenes and std::runtime_error when OpenGL is unavailable or a shader
// fails (with the driver's log). `redraws`: extra draws of the same frame for steady-state timing.
GlRenderResult render_scene_gl(const Scene& scene, const std::string& scene_name, const RenderOptions& opts,
                               std::ostream& diag, int redraws = 0);

} // namespace lobe
