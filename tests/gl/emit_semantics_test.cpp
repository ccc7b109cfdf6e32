// What emitted shaders compute, next to the reference evaluator (lang/ir/eval.h):
//  - control flow (loops with break/continue and their latch, while and do-while, nested loops,
//    if/else), ints, bools,
//    vector inserts and run-time indexing, in library form: bit-exact;
//  - the program form on a quad: shading globals (P, N two-sided, Ng from derivatives, V, uv, T/B from a
//    mesh tangent and from the orthonormal basis), the three light kinds through lobe_sample_light,
//    ambient and environment (brdf materials wrapped in the reflection equation), for every stdlib and
//    example material: within 2e-5 relative (llvmpipe's transcendentals, interpolated attributes).
#include "lang/pipeline.h"
#include "lang/glsl/interface.h"
#include "lang/glsl/validate.h"
#include "lang/ir/semantics.h"
#include "lang/light_model.h"
#include "runtime/gl/light_uniforms.h"
#include "runtime/gl/shader_program.h"
#include "runtime/render/tangent_frame.h"
#include "tests/gl/emit_util.h"
#include "tests/gl/gl_test_util.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

namespace lobe::test {
namespace {

using glsl::Target;

constexpr const char* kControlFlow = R"(
material loops {
    color surface() {
        float s = 0.0;
        int n = 0;
        for (int i = 0; i < 12; i++) {
            if (float(i) > P.x * 4.0) break;
            if (i % 3 == 1) continue;
            s += float(i) * P.y - float(n);
            n++;
        }
        float t = 0.0;
        for (int j = 4; j > 0; j -= 1) {
            for (int k = 0; k < 5; k++) {
                if (k == j) continue;
                if (float(k) > P.z + 2.0) break;
                t += float(j * 10 + k);
            }
            if (t > 200.0 * P.y) break;
        }
        return color(s, float(n), t);
    }
}
material whiles {
    color surface() {
        float s = 0.0;
        int i = 0;
        while (i < 12) {
            i++;
            if (float(i) > P.x * 4.0) break;
            if (i % 3 == 1) continue;
            s += float(i) + P.y; // no multiply-add: llvmpipe may fuse it
        }
        float t = 0.0;
        float x = 4.0;
        do {
            x -= 0.5;
            if (x < P.z) continue;
            t += x - P.y;
            if (t > 10.0) break;
        } while (x > 0.0);
        return color(s, t, float(i) + x);
    }
}
material vectors {
    color surface() {
        vec3 v = P;
        v.y = P.x * 2.0;
        v.zx = vec2(P.y, -P.z);
        int i = int(P.z * 2.0);
        vec4 w = vec4(P, 1.0);
        w[i] = 7.5;
        float picked = v[i - 1] + w[i + 1];
        vec2 q = P.yx;
        q *= vec2(3.0, 0.5);
        return color(picked, q.x + w.w, v.z - q.y) + v.zyx * 0.25;
    }
}
material ints {
    color surface() {
        int a = int(P.x * 100.0);
        int b = int(P.y * 7.0);
        int q = a / b;
        int r = a % b;
        int w = a * 65537 * 65537;       // wraps
        bool odd = r % 2 != 0;
        bool both = odd && q > 0;
        bool either = odd ^^ (w < 0);
        float f = both ? 1.0 : (either ? 2.0 : 3.0);
        return color(float(q) + float(r) * 0.001, float(w) * 1e-9, f + float(!odd));
    }
}
material branches {
    color surface() {
        color c = color(0.0);
        if (P.x > 0.0) {
            if (P.y > P.z) {
                c = color(1.0, P.y, 0.0);
            } else {
                c.g = P.z;
                return c * 2.0;
            }
        } else if (P.x < -1.0) {
            c = color(P.x);
        }
        return c + color(0.5);
    }
}
)";

std::vector<glm::vec3> test_points() {
    std::vector<glm::vec3> pts;
    uint32_t seed = 12345;
    auto next = [&] {
        seed = seed * 1664525u + 1013904223u;
        return float(int(seed >> 8) % 2001 - 1000) / 250.0f; // [-4, 4] in steps of 1/250
    };
    for (int k = 0; k < 500; ++k) pts.push_back({next(), next(), next()});
    for (float a : {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 2.5f})
        for (float b : {0.0f, 1.0f, -2.0f, 0.25f}) pts.push_back({a, b, a - b});
    return pts;
}

TEST(GlEmitSemantics, ControlFlowIntsAndVectorsAreExact) {
    ASSERT_TRUE(gl::test::require_context());
    const std::vector<glm::vec3> pts = test_points();
    for (const char* name : {"loops", "whiles", "vectors", "ints", "branches"}) {
        for (Target t : {Target::Glsl450, Target::Glsl330, Target::Essl300}) {
            SCOPED_TRACE(std::string(name) + " for " + std::string(glsl::target_name(t)));
            std::string error;
            const Module m = library_module(lower_material(kControlFlow, name, &error), &error);
            ASSERT_TRUE(error.empty()) << error;
            const glsl::LibraryShader lib = glsl::emit_library(m, {t, {}});
            const std::vector<glm::vec3> got = run_on_llvmpipe(lib, pts, &error);
            ASSERT_TRUE(error.empty()) << error;
            int wrong = 0;
            for (size_t k = 0; k < pts.size(); ++k) {
                const glm::vec3 want = evaluate_at(m, pts[k]);
                for (int c = 0; c < 3; ++c)
                    if (!same_bits(want[c], got[k][c]) && ++wrong <= 5)
                        ADD_FAILURE()
                            << "P = (" << pts[k].x << ", " << pts[k].y << ", " << pts[k].z << ") component "
                            << c << ": lobe " << want[c] << ", llvmpipe " << got[k][c] << "\n"
                            << lib.text;
            }
            EXPECT_EQ(wrong, 0);
        }
    }
}

// ---- the program form on a quad ----

struct Scene {
    glm::vec3 ambient{0.05f, 0.04f, 0.03f}, environment{0.2f, 0.3f, 0.4f};
    glm::vec3 view_dir{0.0f, 0.0f, 1.0f};
    std::vector<LightDesc> lights;
};

Scene test_scene() {
    Scene s;
    LightDesc d;
    d.type = LightType::Directional;
    d.direction = glm::normalize(glm::vec3(-0.3f, -0.5f, -0.8f));
    d.radiance = {1.0f, 0.9f, 0.8f};
    LightDesc p;
    p.type = LightType::Point;
    p.position = {0.5f, 0.8f, 1.5f};
    p.radiance = {3.0f, 2.0f, 1.0f};
    LightDesc q = p;
    q.inverse_square = false;
    q.position = {-2.0f, 0.0f, 0.5f};
    q.radiance = {0.2f, 0.2f, 0.3f};
    LightDesc sp;
    sp.type = LightType::Spot;
    sp.position = {-0.5f, 0.2f, 2.0f};
    sp.direction = glm::normalize(glm::vec3(0.2f, -0.1f, -1.0f));
    sp.radiance = {4.0f, 4.0f, 4.0f};
    sp.cos_outer = std::cos(0.5f);
    sp.cos_inner = std::cos(0.3f);
    s.lights = {d, p, q, sp};
    return s;
}

std::vector<gl::Uniform> scene_uniforms(const Scene& s, const Module& m, const glsl::ProgramShaders& p) {
    std::vector<gl::Uniform> u = {gl::Uniform::of("u_view_proj", glm::mat4(1.0f)),
                                  gl::Uniform::of("u_eye", glm::vec3(0.0f, 0.0f, 5.0f)),
                                  gl::Uniform::of("u_ortho", 1), gl::Uniform::of("u_view_dir", s.view_dir)};
    const std::vector<gl::Uniform> lu = gl::light_uniforms(s.lights, s.ambient, s.environment);
    u.insert(u.end(), lu.begin(), lu.end());
    for (size_t k = 0; k < m.params.size(); ++k) {
        const Constant& d = m.params[k].def;
        const std::string& name = p.param_uniforms[k];
        switch (d.type) {
        case Type::Bool: u.push_back(gl::Uniform::of(name, d.v[0] != 0)); break;
        case Type::Int: u.push_back(gl::Uniform::of(name, int32_t(d.v[0]))); break;
        case Type::Float: u.push_back(gl::Uniform::of(name, float(d.v[0]))); break;
        case Type::Vec2: u.push_back(gl::Uniform::of(name, glm::vec2(d.v[0], d.v[1]))); break;
        case Type::Vec3: u.push_back(gl::Uniform::of(name, glm::vec3(d.v[0], d.v[1], d.v[2]))); break;
        default: u.push_back(gl::Uniform::of(name, glm::vec4(d.v[0], d.v[1], d.v[2], d.v[3]))); break;
        }
    }
    return u;
}

Constant vec(glm::vec3 v) {
    return {Type::Vec3, {v.x, v.y, v.z, 0}};
}

// The quad [-1, 1]^2 at z = 0 (NDC = world with an identity view_proj), counter-clockwise (front-facing)
// or clockwise, with one normal and one tangent for all vertices (so interpolation keeps them exact).
gl::Mesh quad(bool front, glm::vec3 n, glm::vec4 t) {
    gl::Mesh mesh;
    mesh.stride_floats = 12;
    mesh.layout = {{0, 3, 0}, {1, 3, 3}, {2, 2, 6}, {3, 4, 8}};
    auto vertex = [&](float x, float y) {
        mesh.attributes.insert(mesh.attributes.end(), {x, y, 0.0f, n.x, n.y, n.z, 0.5f * x + 0.5f,
                                                       0.5f * y + 0.5f, t.x, t.y, t.z, t.w});
    };
    const float tri[2][6] = {{-1, -1, 1, -1, 1, 1}, {-1, -1, 1, 1, -1, 1}};
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 3; ++j) {
            const int v = front ? j : 2 - j;
            vertex(tri[k][2 * v], tri[k][2 * v + 1]);
        }
    return mesh;
}

constexpr const char* kGlobalsProbe = R"(
material globals_probe {
    color surface() {
        return 0.25 * Ng + 0.5 * vec3(uv, 1.0) + 0.125 * T + 0.0625 * B + 0.03125 * P + N * 0.375 + V * 0.75;
    }
}
)";

TEST(GlEmitProgram, QuadMatchesTheEvaluator) {
    ASSERT_TRUE(gl::test::require_context());
    struct Source {
        std::string name, text;
    };
    std::vector<Source> sources = {{"globals_probe", kGlobalsProbe}};
    for (const char* dir : {"stdlib", "examples/materials"})
        for (const auto& e :
             std::filesystem::directory_iterator(std::filesystem::path(LOBE_SOURCE_DIR) / dir)) {
            // common and microfacet hold only functions (every other file is named after its material)
            if (e.path().extension() != ".lobe" || e.path().stem() == "common" ||
                e.path().stem() == "microfacet")
                continue;
            std::ifstream in(e.path());
            sources.push_back({e.path().stem().string(), {std::istreambuf_iterator<char>(in), {}}});
        }
    std::sort(sources.begin(), sources.end(), [](auto& a, auto& b) { return a.name < b.name; });
    const Scene scene = test_scene();
    const glm::vec3 normal = glm::normalize(glm::vec3(0.3f, -0.2f, 1.0f));
    constexpr int W = 16;
    double worst = 0;
    std::string worst_where;
    for (const Source& src : sources) {
        for (Target t : {Target::Glsl450, Target::Essl300}) {
            for (bool front : {true, false}) {
                SCOPED_TRACE(src.name + " for " + std::string(glsl::target_name(t)) +
                             (front ? ", front" : ", back"));
                std::string error;
                const Module m =
                    program_module(lower_material(src.text, src.name, &error), {true, true, 8}, &error);
                ASSERT_TRUE(error.empty()) << error;
                const glsl::ProgramShaders p = glsl::emit_program(m, {t, {}});
                const gl::ShaderProgram program = gl::ShaderProgram::from_source(p.vertex, p.fragment);
                ASSERT_TRUE(program.ok()) << program.log();
                // front: a mesh tangent (Gram-Schmidt, left-handed); back: none (the orthonormal basis)
                const glm::vec4 tangent = front ? glm::vec4(0.8f, 0.1f, 0.3f, -1.0f) : glm::vec4(0.0f);
                const gl::Mesh mesh = quad(front, normal, tangent);
                const std::vector<gl::Uniform> uniforms = scene_uniforms(scene, m, p);
                gl::DrawOptions o;
                o.width = o.height = W;
                const gl::DrawResult r = gl::draw(program, {&mesh, 1}, uniforms, o);
                ASSERT_TRUE(r.ok) << r.error;
                int bad = 0;
                for (int row = 0; row < W; ++row)
                    for (int col = 0; col < W; ++col) {
                        const glm::vec3 P((col + 0.5f) * (2.0f / W) - 1.0f, 1.0f - (row + 0.5f) * (2.0f / W),
                                          0.0f);
                        float raw[3] = {normal.x, normal.y, normal.z}, n[3];
                        sem::normalize(raw, n, 3);
                        if (!front)
                            for (float& c : n) c = -c;
                        float tan4[4] = {tangent.x, tangent.y, tangent.z, tangent.w}, T[3], B[3];
                        tangent_frame(n, tan4, T, B);
                        EvalInputs in;
                        auto g = [&](GlobalId id) -> Constant& { return in.globals[static_cast<int>(id)]; };
                        g(GlobalId::P) = vec(P);
                        g(GlobalId::N) = vec({n[0], n[1], n[2]});
                        g(GlobalId::Ng) = vec({0.0f, 0.0f, 1.0f});
                        g(GlobalId::V) = vec(scene.view_dir);
                        g(GlobalId::UV) = {Type::Vec2, {0.5f * P.x + 0.5f, 0.5f * P.y + 0.5f, 0, 0}};
                        g(GlobalId::T) = vec({T[0], T[1], T[2]});
                        g(GlobalId::B) = vec({B[0], B[1], B[2]});
                        g(GlobalId::Ambient) = vec(scene.ambient);
                        g(GlobalId::Environment) = vec(scene.environment);
                        for (const LightDesc& l : scene.lights) {
                            const LightSample s = sample_light(l, P.x, P.y, P.z);
                            in.lights.push_back({vec(s.L), vec(s.color), Constant::f(s.distance)});
                        }
                        const EvalResult want = evaluate(m, in);
                        ASSERT_TRUE(want.ok) << want.error;
                        const glm::vec3 have = gl::test::pixel(r, W, col, row);
                        for (int c = 0; c < 3; ++c) {
                            const double w = want.value.v[c], h = have[c];
                            const double rel = std::fabs(w - h) / std::max(1.0, std::fabs(w));
                            if (rel > worst) {
                                worst = rel;
                                worst_where =
                                    src.name + " pixel " + std::to_string(col) + "," + std::to_string(row);
                            }
                            if (!(rel <= 2e-5) && ++bad <= 3)
                                ADD_FAILURE() << "pixel (" << col << ", " << row << ") channel " << c
                                              << ": lobe " << w << ", llvmpipe " << h;
                        }
                    }
            }
        }
    }
    std::printf("program form vs evaluator: largest relative difference %.3g (%s)\n", worst,
                worst_where.c_str());
}

// std140, as docs/glsl.md lays the blocks out for hosts that load the SPIR-V (no names there).
struct Std140 {
    std::vector<std::byte> bytes;
    size_t at = 0;
    void put(size_t align, const void* p, size_t n) {
        at = (at + align - 1) / align * align;
        if (bytes.size() < at + n) bytes.resize(at + n);
        std::memcpy(bytes.data() + at, p, n);
        at += n;
    }
    void f(float x) { put(4, &x, 4); }
    void i(int32_t x) { put(4, &x, 4); }
    void v(const float* x, int n) { put(n == 2 ? 8 : 16, x, size_t(n) * 4); }
    void v3(glm::vec3 x) { v(&x.x, 3); }
    template <class T> void array(const std::vector<T>& xs, int count) { // scalars: a stride of 16
        for (int k = 0; k < count; ++k) {
            T x = k < int(xs.size()) ? xs[size_t(k)] : T(0);
            put(16, &x, 4);
        }
    }
    void array3(const std::vector<glm::vec3>& xs, int count) {
        for (int k = 0; k < count; ++k) v3(k < int(xs.size()) ? xs[size_t(k)] : glm::vec3(0.0f));
    }
    void end() { bytes.resize((at + 15) / 16 * 16); }
};

// The glsl450 program as SPIR-V, its uniforms given as raw std140 bytes at the documented offsets, draws
// what the GLSL source with named uniforms draws.
TEST(GlEmitProgram, SpirvWithDocumentedBlockLayoutsDrawsTheSame) {
    ASSERT_TRUE(gl::test::require_context());
    for (const char* name : {"blinn_phong", "phong_classic"}) {
        SCOPED_TRACE(name);
        std::string error;
        const Module m = program_module(lower_material("", name, &error), {true, true, 4}, &error);
        const glsl::ProgramShaders p = glsl::emit_program(m, {Target::Glsl450, {}});
        const glsl::SpirvResult vs = glsl::to_spirv(p.vertex, glsl::Stage::Vertex, Target::Glsl450, "v");
        const glsl::SpirvResult fs = glsl::to_spirv(p.fragment, glsl::Stage::Fragment, Target::Glsl450, "f");
        ASSERT_TRUE(vs.ok && fs.ok) << vs.log << fs.log;
        const gl::ShaderProgram spirv = gl::ShaderProgram::from_spirv(vs.words, fs.words);
        const gl::ShaderProgram source = gl::ShaderProgram::from_source(p.vertex, p.fragment);
        ASSERT_TRUE(spirv.ok() && source.ok()) << spirv.log() << source.log();

        const Scene scene = test_scene();
        Std140 params, lighting, view;
        for (const IrParam& prm : m.params) {
            float x[4] = {float(prm.def.v[0]), float(prm.def.v[1]), float(prm.def.v[2]), float(prm.def.v[3])};
            if (prm.type == Type::Int || prm.type == Type::Bool)
                params.i(int32_t(prm.def.v[0]));
            else if (prm.type == Type::Float)
                params.f(x[0]);
            else
                params.v(x, width(prm.type));
        }
        params.end();
        std::vector<int32_t> kind, inv;
        std::vector<float> co, ci;
        std::vector<glm::vec3> pos, dir, rad;
        for (const LightDesc& l : scene.lights) {
            kind.push_back(int(l.type)), inv.push_back(l.inverse_square), co.push_back(l.cos_outer),
                ci.push_back(l.cos_inner);
            pos.push_back(l.position), dir.push_back(l.direction), rad.push_back(l.radiance);
        }
        lighting.v3(scene.ambient);
        lighting.v3(scene.environment);
        lighting.i(int32_t(scene.lights.size()));
        EXPECT_EQ(lighting.at, 32u);
        lighting.array(kind, glsl::kMaxLights);
        lighting.array(inv, glsl::kMaxLights);
        lighting.array(co, glsl::kMaxLights);
        lighting.array(ci, glsl::kMaxLights);
        EXPECT_EQ((lighting.at + 15) / 16 * 16, 1056u); // where u_light_position starts
        lighting.array3(pos, glsl::kMaxLights);
        lighting.array3(dir, glsl::kMaxLights);
        lighting.array3(rad, glsl::kMaxLights);
        lighting.end();
        EXPECT_EQ(lighting.bytes.size(), 1824u);
        const glm::mat4 identity(1.0f);
        for (int c = 0; c < 4; ++c) view.v(&identity[c][0], 4);
        view.v3({0.0f, 0.0f, 5.0f});
        view.i(1);
        view.v3(scene.view_dir);
        view.end();
        EXPECT_EQ(view.bytes.size(), 96u);
        const std::vector<gl::UniformBuffer> buffers = {{glsl::kParamsBinding, params.bytes},
                                                        {glsl::kLightingBinding, lighting.bytes},
                                                        {glsl::kViewBinding, view.bytes}};
        const gl::Mesh mesh = quad(true, glm::normalize(glm::vec3(0.3f, -0.2f, 1.0f)), glm::vec4(0.0f));
        gl::DrawOptions o;
        o.width = o.height = 16;
        const gl::DrawResult a = gl::draw(spirv, {&mesh, 1}, {}, o, buffers);
        const std::vector<gl::Uniform> named = scene_uniforms(scene, m, p);
        const gl::DrawResult b = gl::draw(source, {&mesh, 1}, named, o);
        ASSERT_TRUE(a.ok && b.ok) << a.error << b.error;
        float largest = 0.0f;
        for (size_t k = 0; k < a.rgb.size(); ++k) {
            EXPECT_NEAR(a.rgb[k], b.rgb[k], 1e-5f * std::max(1.0f, std::fabs(b.rgb[k]))) << k;
            largest = std::max(largest, std::fabs(b.rgb[k]));
        }
        EXPECT_GT(largest, 0.01f); // something was lit
    }
}

} // namespace
} // namespace lobe::test
