// One off-screen frame on llvmpipe: meshes + program + uniforms -> linear float RGB, rows top-down.
// The conventions (pixel centres, fill rule, orientation, culling, resolve) are in docs/gl.md and are what
// tests/gl/draw_test.cpp checks.
#pragma once

#include "runtime/gl/shader_program.h"
#include "runtime/gl/uniforms.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lobe::gl {

struct AttribLayout {
    int location = 0;   // layout(location = N) of the vertex shader input
    int components = 3; // 1..4 floats
    int offset = 0;     // in floats from the start of a vertex
};

struct Mesh {
    std::vector<float> attributes; // interleaved vertices, stride_floats each
    int stride_floats = 3;
    std::vector<AttribLayout> layout;
    std::vector<uint32_t> indices; // triangles; empty: draw the vertices in order
};

enum class Blend { None, Add }; // Add: dst += src (ONE, ONE), for counting coverage in tests

struct DrawOptions {
    int width = 0, height = 0; // of the returned image
    // Supersampling: render at k·width × k·height and average each k×k block (the CPU rasterizer's k×k
    // regular grid: sample (sx, sy) of a pixel sits at ((sx + 0.5) / k, (sy + 0.5) / k) inside it).
    int samples_per_axis = 1;
    bool cull_back = false; // front faces are counter-clockwise in NDC (GL default)
    bool depth_test = true; // GL_LESS against a depth buffer cleared to 1.0
    Blend blend = Blend::None;
    glm::vec3 background{0.0f};
    // A driver may report an array uniform's size as the highest element its compiled program reads + 1
    // (llvmpipe does when a loop never passes element 0). Off: more elements than that are an error (a
    // caller's mistake, as a rule). On: the extra elements are dropped. For callers that set arrays at
    // their declared length without knowing what the driver kept (`lobe testgen --check`).
    bool allow_trimmed_arrays = false;
};

// Wall-clock milliseconds of each phase of one draw() call.
struct DrawTimes {
    double upload_ms = 0;   // vertex/index/uniform buffers, render target (re)allocation
    double render_ms = 0;   // clear + draw calls + glFinish: the rasterization and shading
    double readback_ms = 0; // glReadPixels
    double resolve_ms = 0;  // flip + k×k box filter on the CPU
    double total_ms = 0;
    bool first_draw = false; // first draw of this program: render_ms includes llvmpipe's JIT compile
};

struct DrawResult {
    bool ok = false;
    std::string error;
    std::vector<float> rgb; // width × height × 3 linear floats, row 0 = top of the image
    DrawTimes times;
    std::vector<std::string> inactive_uniforms; // names given but not active in the program (not an error)
};

DrawResult draw(const ShaderProgram& program, std::span<const Mesh> meshes, std::span<const Uniform> uniforms,
                const DrawOptions& options, std::span<const UniformBuffer> buffers = {});

// Several programs into one frame (one clear, one depth buffer): a scene whose objects have
// different materials. Passes are drawn in order, as one draw() would draw its meshes.
struct Pass {
    const ShaderProgram* program = nullptr;
    std::span<const Mesh> meshes;
    std::span<const Uniform> uniforms;
    std::span<const UniformBuffer> buffers;
};
DrawResult draw(std::span<const Pass> passes, const DrawOptions& options);

} // namespace lobe::gl
