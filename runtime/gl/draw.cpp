#include "runtime/gl/draw.h"

#include "runtime/gl/context.h"
#include "runtime/gl/gl_api.h"
#include "runtime/gl/render_target.h"
#include "runtime/gl/resolve.h"
#include "runtime/gl/uniform_binding.h"

#include <chrono>

namespace lobe::gl {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point& mark) {
    const Clock::time_point now = Clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - mark).count();
    mark = now;
    return ms;
}

// Checks a mesh before GL sees it: an out-of-range index or attribute is the caller's bug, not a GL error.
std::string check_mesh(const Mesh& mesh, size_t which) {
    const std::string name = "mesh " + std::to_string(which) + ": ";
    if (mesh.stride_floats < 1) return name + "stride_floats must be positive";
    if (mesh.attributes.size() % size_t(mesh.stride_floats) != 0)
        return name + "attributes are not a whole number of vertices";
    if (mesh.layout.empty()) return name + "no attribute layout";
    for (const AttribLayout& a : mesh.layout) {
        if (a.components < 1 || a.components > 4) return name + "attribute components must be 1..4";
        if (a.location < 0 || a.location >= 16) return name + "attribute location must be 0..15";
        if (a.offset < 0 || a.offset + a.components > mesh.stride_floats)
            return name + "attribute at location " + std::to_string(a.location) + " leaves the vertex";
    }
    const size_t vertices = mesh.attributes.size() / size_t(mesh.stride_floats);
    for (uint32_t index : mesh.indices)
        if (index >= vertices) return name + "index " + std::to_string(index) + " is out of range";
    return {};
}

struct GpuMesh {
    detail::VertexArray vao;
    detail::Buffer vertices, indices;
    GLsizei count = 0;
    bool indexed = false;
};

GpuMesh upload(const Mesh& mesh) {
    GpuMesh gpu;
    GLuint names[3] = {};
    glCreateVertexArrays(1, &names[0]);
    glCreateBuffers(2, &names[1]);
    gpu.vao = detail::VertexArray(names[0]);
    gpu.vertices = detail::Buffer(names[1]);
    gpu.indices = detail::Buffer(names[2]);
    glNamedBufferData(gpu.vertices.get(), GLsizeiptr(mesh.attributes.size() * sizeof(float)),
                      mesh.attributes.data(), GL_STREAM_DRAW);
    glVertexArrayVertexBuffer(gpu.vao.get(), 0, gpu.vertices.get(), 0, GLsizei(mesh.stride_floats * 4));
    for (const AttribLayout& a : mesh.layout) {
        const GLuint location = GLuint(a.location);
        glEnableVertexArrayAttrib(gpu.vao.get(), location);
        glVertexArrayAttribFormat(gpu.vao.get(), location, a.components, GL_FLOAT, GL_FALSE,
                                  GLuint(a.offset * 4));
        glVertexArrayAttribBinding(gpu.vao.get(), location, 0);
    }
    gpu.indexed = !mesh.indices.empty();
    if (gpu.indexed) {
        glNamedBufferData(gpu.indices.get(), GLsizeiptr(mesh.indices.size() * sizeof(uint32_t)),
                          mesh.indices.data(), GL_STREAM_DRAW);
        glVertexArrayElementBuffer(gpu.vao.get(), gpu.indices.get());
        gpu.count = GLsizei(mesh.indices.size());
    } else {
        gpu.count = GLsizei(mesh.attributes.size() / size_t(mesh.stride_floats));
    }
    return gpu;
}

// Fixed-function state for one draw; everything draw() depends on is set here, nothing is inherited.
void set_state(const DrawOptions& options, int width, int height) {
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DITHER);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_MULTISAMPLE);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_RASTERIZER_DISCARD);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDepthRange(0.0, 1.0);
    glClearDepth(1.0);
    glClearColor(options.background.r, options.background.g, options.background.b, 1.0f);
    if (options.depth_test) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
    } else {
        glDisable(GL_DEPTH_TEST);
    }
    glFrontFace(GL_CCW);
    if (options.cull_back) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    } else {
        glDisable(GL_CULL_FACE);
    }
    if (options.blend == Blend::Add) {
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_ONE, GL_ONE);
    } else {
        glDisable(GL_BLEND);
    }
}

} // namespace

DrawResult draw(const ShaderProgram& program, std::span<const Mesh> meshes, std::span<const Uniform> uniforms,
                const DrawOptions& options, std::span<const UniformBuffer> buffers) {
    const Pass pass{&program, meshes, uniforms, buffers};
    return draw(std::span<const Pass>(&pass, 1), options);
}

DrawResult draw(std::span<const Pass> passes, const DrawOptions& options) {
    DrawResult result;
    const Clock::time_point start = Clock::now();
    Clock::time_point mark = start;
    if (!Context::get(&result.error)) return result;
    for (const Pass& p : passes)
        if (!p.program || !p.program->ok()) {
            result.error =
                "program did not compile: " + (p.program ? p.program->log() : std::string("(none)"));
            return result;
        }
    const int k = options.samples_per_axis;
    if (options.width < 1 || options.height < 1 || k < 1) {
        result.error = "width, height and samples_per_axis must be positive";
        return result;
    }
    for (const Pass& p : passes)
        for (size_t i = 0; i < p.meshes.size(); ++i) {
            result.error = check_mesh(p.meshes[i], i);
            if (!result.error.empty()) return result;
        }
    while (glGetError() != GL_NO_ERROR) {
    } // errors left by earlier callers are not ours

    const int width = options.width * k, height = options.height * k;
    if (!detail::shared_render_target().bind(width, height, result.error)) return result;
    std::vector<std::vector<GpuMesh>> gpu(passes.size());
    for (size_t p = 0; p < passes.size(); ++p)
        for (const Mesh& mesh : passes[p].meshes) gpu[p].push_back(upload(mesh));
    result.times.upload_ms = ms_since(mark);

    set_state(options, width, height);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    bool first = false;
    for (size_t p = 0; p < passes.size(); ++p) {
        const ShaderProgram& program = *passes[p].program;
        glUseProgram(program.id());
        detail::BoundUniforms bound;
        if (!detail::bind_uniforms(program.id(), passes[p].uniforms, passes[p].buffers,
                                   options.allow_trimmed_arrays, bound, result.error))
            return result;
        for (auto& name : bound.inactive) result.inactive_uniforms.push_back(std::move(name));
        for (const GpuMesh& m : gpu[p]) {
            glBindVertexArray(m.vao.get());
            if (m.indexed)
                glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
            else
                glDrawArrays(GL_TRIANGLES, 0, m.count);
        }
        first = first || program.draw_count() == 0;
        program.count_draw();
    }
    glBindVertexArray(0);
    glUseProgram(0);
    glFinish();
    result.times.first_draw = first;
    result.times.render_ms = ms_since(mark);

    // Reused between calls: allocating and faulting in 33 MB per 1080p frame would cost more than the copy.
    static std::vector<float> rgba;
    rgba.resize(size_t(width) * size_t(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba.data());
    result.times.readback_ms = ms_since(mark);
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        result.error = std::string("OpenGL error ") + detail::error_name(error) + " during draw";
        return result;
    }

    result.rgb = resolve_rgba(rgba, options.width, options.height, k);
    result.times.resolve_ms = ms_since(mark);
    result.times.total_ms = std::chrono::duration<double, std::milli>(mark - start).count();
    result.ok = true;
    return result;
}

} // namespace lobe::gl
