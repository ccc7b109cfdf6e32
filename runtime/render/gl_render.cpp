#include "runtime/render/gl_render.h"

#include "runtime/gl/light_uniforms.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>
#include <stdexcept>

#include "lang/glsl/emit.h"
#include "lang/glsl/interface.h"
#include "runtime/gl/backend.h"
#include "runtime/render/face.h"

namespace lobe {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

gl::Uniform param_uniform(const std::string& name, const Constant& c) {
    switch (c.type) {
    case Type::Bool: return gl::Uniform::of(name, c.v[0] != 0);
    case Type::Int: return gl::Uniform::of(name, static_cast<int32_t>(c.v[0]));
    case Type::Float: return gl::Uniform::of(name, static_cast<float>(c.v[0]));
    case Type::Vec2: return gl::Uniform::of(name, glm::vec2(c.v[0], c.v[1]));
    case Type::Vec3: return gl::Uniform::of(name, glm::vec3(c.v[0], c.v[1], c.v[2]));
    default: return gl::Uniform::of(name, glm::vec4(c.v[0], c.v[1], c.v[2], c.v[3]));
    }
}

// The lighting and view uniforms of docs/glsl.md, for the scene.
std::vector<gl::Uniform> scene_uniforms(const Scene& scene, const glm::mat4& vp) {
    std::vector<gl::Uniform> u;
    u.push_back(gl::Uniform::of("u_view_proj", vp));
    u.push_back(gl::Uniform::of("u_eye", scene.camera.eye));
    u.push_back(
        gl::Uniform::of("u_ortho", static_cast<int32_t>(scene.camera.type == Projection::Orthographic)));
    u.push_back(gl::Uniform::of("u_view_dir", -scene.camera.forward()));
    glm::vec3 ambient(0.0f), env(0.0f);
    std::vector<LightDesc> lights;
    for (const Light& l : scene.lights) {
        if (l.type == LightType::Ambient) {
            ambient += l.radiance();
            continue;
        }
        if (l.type == LightType::Environment) {
            env += l.radiance();
            continue;
        }
        if (lights.size() == static_cast<size_t>(glsl::kMaxLights))
            throw std::runtime_error("--backend gl draws at most " + std::to_string(glsl::kMaxLights) +
                                     " direct lights");
        lights.push_back(l.desc());
    }
    const std::vector<gl::Uniform> lu = gl::light_uniforms(lights, ambient, env);
    u.insert(u.end(), lu.begin(), lu.end());
    return u;
}

// Flat shading: an un-indexed mesh whose three vertices of a face all carry the face's shading
// inputs (centroid, normal, centroid uv, first vertex's tangent: face_inputs(), as the CPU renderer).
gl::Mesh gl_flat_mesh(const Mesh& m) {
    gl::Mesh g;
    g.stride_floats = 18;
    g.layout = {{glsl::kPositionLocation, 3, 0},
                {glsl::kNormalLocation, 3, 3},
                {glsl::kUvLocation, 2, 6},
                {glsl::kTangentLocation, 4, 8},
                {glsl::kShadePositionLocation, 3, 12},
                {glsl::kShadeNormalLocation, 3, 15}};
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        const FaceInputs f = face_inputs(m, t);
        const glm::vec3 &c = f.P, &fn = f.Ng;
        const glm::vec2& uv = f.uv;
        const glm::vec4& tan = f.tangent;
        for (uint32_t i : {m.indices[3 * t], m.indices[3 * t + 1], m.indices[3 * t + 2]}) {
            const glm::vec3 &p = m.positions[i], &n = m.normals[i];
            for (float x : {p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y, tan.x, tan.y, tan.z, tan.w, c.x, c.y,
                            c.z, fn.x, fn.y, fn.z})
                g.attributes.push_back(x);
        }
    }
    return g; // no indices: drawn in order
}

// a_position, a_normal, a_uv, a_tangent interleaved (docs/glsl.md).
gl::Mesh gl_mesh(const Mesh& m) {
    gl::Mesh g;
    g.stride_floats = 12;
    g.layout = {{glsl::kPositionLocation, 3, 0},
                {glsl::kNormalLocation, 3, 3},
                {glsl::kUvLocation, 2, 6},
                {glsl::kTangentLocation, 4, 8}};
    g.attributes.reserve(m.vertex_count() * 12);
    for (size_t v = 0; v < m.vertex_count(); ++v) {
        const glm::vec3 &p = m.positions[v], &n = m.normals[v];
        glm::vec2 uv = m.uvs.empty() ? glm::vec2(0.0f) : m.uvs[v];
        glm::vec4 t = m.tangents.empty() ? glm::vec4(0.0f) : m.tangents[v];
        for (float x : {p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y, t.x, t.y, t.z, t.w})
            g.attributes.push_back(x);
    }
    g.indices = m.indices;
    return g;
}

} // namespace

GlRenderResult render_scene_gl(const Scene& scene, const std::string& scene_name, const RenderOptions& opts,
                               std::ostream& diag, int redraws) {
    auto t0 = Clock::now();
    GlRenderResult res;
    // the GL harness (liblobe_gl_backend.so in the lobe executable: runtime/gl/backend.h)
    const gl::Backend& gl = gl::backend();
    std::string err;
    gl::ContextInfo ctx;
    if (!gl.open_context(ctx, err)) throw std::runtime_error(err);
    res.gl.context_ms = ctx.creation_ms;
    res.gl.renderer = ctx.renderer;

    const int width = opts.width.value_or(scene.image.width);
    const int height = opts.height.value_or(scene.image.height);
    const int samples = opts.samples.value_or(scene.image.samples);
    const int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(samples))));
    if (k * k != samples)
        throw SceneError(scene_name + ": error: /image/samples: " + std::to_string(samples) +
                         " is not a perfect square");

    // the light limit before any material is compiled (specializing to 1000 lights takes minutes)
    const auto direct = std::count_if(scene.lights.begin(), scene.lights.end(), [](const Light& l) {
        return l.type != LightType::Ambient && l.type != LightType::Environment;
    });
    if (direct > glsl::kMaxLights)
        throw std::runtime_error("--backend gl draws at most " + std::to_string(glsl::kMaxLights) +
                                 " direct lights; the scene has " + std::to_string(direct));

    MaterialOptions mo;
    mo.env_samples = opts.env_samples.value_or(scene.quality.env_samples);
    mo.env_scheme = scene.quality.env_scheme;
    mo.math = opts.math.value_or(scene.quality.math);
    if (mo.math == MathPolicy::Double)
        throw std::runtime_error("--backend gl has no double policy (math: exact or fast)");
    mo.specialize = opts.specialize;
    std::map<std::string, CompiledMaterial> mats = compile_scene_materials(scene, scene_name, mo, diag);
    // one program per (material, rate)
    auto temit = Clock::now();
    gl::SceneDrawJob job;
    std::map<std::pair<std::string, int>, int> programs;
    std::map<std::pair<std::string, int>, std::vector<std::string>> param_names;
    for (const auto& obj : scene.objects) {
        Shading s = opts.shading.value_or(scene.shading_of(obj));
        auto key = std::make_pair(obj.material, static_cast<int>(s));
        if (programs.count(key)) continue;
        glsl::EmitOptions eo;
        eo.target = glsl::Target::Glsl450;
        glsl::ProgramShaders sh = glsl::emit_program(mats.at(obj.material).module, eo,
                                                     s == Shading::Gouraud ? glsl::Shading::Gouraud
                                                     : s == Shading::Flat  ? glsl::Shading::Flat
                                                                           : glsl::Shading::Phong);
        programs.emplace(key, static_cast<int>(job.programs.size()));
        job.programs.push_back({obj.material, std::move(sh.vertex), std::move(sh.fragment)});
        param_names[key] = sh.param_uniforms;
    }
    const double emit_ms = ms_since(temit);

    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const glm::mat4 vp = scene.camera.projection(aspect) * scene.camera.view();
    const std::vector<gl::Uniform> common = scene_uniforms(scene, vp);
    for (const Object& obj : scene.objects) {
        Mesh mesh = build_mesh(obj, scene);
        res.stats.triangles += mesh.triangle_count();
        const Shading s = opts.shading.value_or(scene.shading_of(obj));
        const auto key = std::make_pair(obj.material, static_cast<int>(s));
        gl::ScenePass pass;
        pass.program = programs.at(key);
        pass.mesh = s == Shading::Flat ? gl_flat_mesh(mesh) : gl_mesh(mesh);
        pass.uniforms = common;
        const CompiledMaterial& cm = mats.at(obj.material);
        const auto& names = param_names.at(key);
        for (size_t p = 0; p < names.size() && p < cm.params.size(); ++p)
            pass.uniforms.push_back(param_uniform(names[p], cm.params[p]));
        job.passes.push_back(std::move(pass));
    }
    job.options.width = width;
    job.options.height = height;
    job.options.samples_per_axis = k;
    job.options.cull_back = opts.cull_back;
    job.options.background = scene.image.background;
    job.redraws = redraws;
    gl::SceneDrawResult r;
    if (!gl.draw_scene(job, r, err)) throw std::runtime_error(err);
    res.gl.compile_ms = emit_ms + r.compile_ms; // emitting the GLSL, then the driver's compile + link
    res.gl.first_draw_ms = r.first_draw_ms;
    res.gl.draw_ms = r.draw_ms;
    res.gl.redraw_ms = std::move(r.redraw_ms);
    res.image.width = width;
    res.image.height = height;
    res.image.rgb.assign(r.rgb.begin(), r.rgb.end());
    for (const auto& [key, m] : mats)
        res.stats.explain.insert(res.stats.explain.end(), m.explain.begin(), m.explain.end());
    res.stats.total_ms = ms_since(t0);
    return res;
}

} // namespace lobe
