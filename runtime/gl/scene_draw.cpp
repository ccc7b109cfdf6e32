#include "runtime/gl/scene_draw.h"

#include "runtime/gl/context.h"
#include "runtime/gl/shader_program.h"

#include <chrono>
#include <stdexcept>

namespace lobe::gl {

bool open_context(ContextInfo& info, std::string& error) {
    Context* ctx = Context::get(&error);
    if (!ctx) {
        if (error.empty()) error = "OpenGL (EGL + Mesa llvmpipe) is not available";
        return false;
    }
    info.renderer = ctx->renderer();
    info.creation_ms = ctx->creation_ms();
    return true;
}

SceneDrawResult draw_scene(const SceneDrawJob& job) {
    using Clock = std::chrono::steady_clock;
    ContextInfo info;
    std::string err;
    if (!open_context(info, err)) throw std::runtime_error(err);
    SceneDrawResult res;
    const auto t0 = Clock::now();
    std::vector<ShaderProgram> programs;
    for (const SceneProgram& p : job.programs) {
        programs.push_back(ShaderProgram::from_source(p.vertex, p.fragment));
        if (!programs.back().ok())
            throw std::runtime_error("internal error: the emitted GLSL of material '" + p.material +
                                     "' does not compile:\n" + programs.back().log());
    }
    res.compile_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    std::vector<Pass> passes;
    for (const ScenePass& p : job.passes)
        passes.push_back({&programs.at(static_cast<size_t>(p.program)),
                          std::span<const Mesh>(&p.mesh, 1),
                          p.uniforms,
                          {}});
    DrawResult r = draw(passes, job.options);
    if (!r.ok) throw std::runtime_error("OpenGL draw failed: " + r.error);
    res.first_draw_ms = res.draw_ms = r.times.render_ms;
    for (int i = 0; i < job.redraws; ++i) {
        DrawResult again = draw(passes, job.options);
        if (!again.ok) throw std::runtime_error("OpenGL draw failed: " + again.error);
        res.draw_ms = again.times.render_ms;
        res.redraw_ms.push_back(again.times.render_ms);
    }
    res.rgb = std::move(r.rgb);
    return res;
}

} // namespace lobe::gl
