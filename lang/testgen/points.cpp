#include "lang/testgen/points.h"

#include "lang/eval_light.h"
#include "lang/testgen/generator.h"
#include "stdlib/stdlib_sources.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace lobe::testgen {

std::vector<Point> make_points(uint64_t seed, int count) {
    Rng r(seed * 0x2545F4914F6CDD1Dull + 17);
    const float inf = std::numeric_limits<float>::infinity();
    const std::vector<float> hard = {0.0f,        -0.0f,       1.0f,   -1.0f,    0.5f, 2.5f,    -2.5f,
                                     1e30f,       -1e-30f,     1e-45f, 3.0f,     inf,  -inf,    1e-7f,
                                     1.00000012f, 0.99999994f, -1e30f, 65536.5f, 0.1f, -3.4e38f};
    auto normal = [&] { // Box-Muller on the generator's own uniforms
        const double u1 = 1.0 - r.unit(), u2 = r.unit();
        return float(std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2));
    };
    auto unit = [&](float* v) {
        float x = normal(), y = normal(), z = normal();
        const float l = std::sqrt(x * x + y * y + z * z);
        v[0] = x / l, v[1] = y / l, v[2] = z / l;
    };
    std::vector<Point> pts(static_cast<size_t>(count));
    for (int k = 0; k < count; ++k) {
        Point& p = pts[size_t(k)];
        if (k % 2 == 0) {
            for (float& c : p.P) c = float(r.unit() * 4.0 - 2.0);
            unit(p.N);
            unit(p.V);
            for (float& c : p.uv) c = float(r.unit());
        } else {
            for (float* c : {&p.P[0], &p.P[1], &p.P[2], &p.N[0], &p.N[1], &p.N[2], &p.V[0], &p.V[1], &p.V[2],
                             &p.uv[0], &p.uv[1]})
                *c = r.chance(0.7) ? r.pick(hard) : float(r.unit() * 8.0 - 4.0);
        }
    }
    return pts;
}

const std::vector<LightDesc>& test_lights() {
    static const std::vector<LightDesc> lights = [] {
        std::vector<LightDesc> ls(4);
        ls[0].type = LightType::Directional;
        ls[0].direction = glm::normalize(glm::vec3(-1, -1, -1));
        ls[0].radiance = glm::vec3(1.0f, 0.9f, 0.8f);
        ls[1].type = LightType::Point;
        ls[1].position = glm::vec3(0.5f, 1.5f, 2.0f);
        ls[1].radiance = glm::vec3(20.0f);
        ls[2].type = LightType::Spot;
        ls[2].position = glm::vec3(0, 4, 0);
        ls[2].direction = glm::vec3(0, -1, 0);
        ls[2].radiance = glm::vec3(10.0f, 5.0f, 2.0f);
        ls[2].cos_outer = std::cos(glm::radians(30.0f));
        ls[2].cos_inner = std::cos(glm::radians(25.0f));
        ls[3].type = LightType::Point;
        ls[3].inverse_square = false;
        ls[3].position = glm::vec3(-2.0f, 0.0f, 0.5f);
        ls[3].radiance = glm::vec3(0.2f, 0.2f, 0.3f);
        return ls;
    }();
    return lights;
}

EvalInputs inputs_at(const Point& p, MathPolicy policy) {
    EvalInputs in;
    in.globals[static_cast<int>(GlobalId::P)] = {Type::Vec3, {p.P[0], p.P[1], p.P[2], 0}};
    in.globals[static_cast<int>(GlobalId::N)] = {Type::Vec3, {p.N[0], p.N[1], p.N[2], 0}};
    in.globals[static_cast<int>(GlobalId::V)] = {Type::Vec3, {p.V[0], p.V[1], p.V[2], 0}};
    in.globals[static_cast<int>(GlobalId::UV)] = {Type::Vec2, {p.uv[0], p.uv[1], 0, 0}};
    for (const LightDesc& l : test_lights()) in.lights.push_back(eval_light_at(l, p.P, policy));
    return in;
}

std::string describe(const Point& p) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "P=(%.9g, %.9g, %.9g) N=(%.9g, %.9g, %.9g) V=(%.9g, %.9g, %.9g) uv=(%.9g, %.9g)", p.P[0],
                  p.P[1], p.P[2], p.N[0], p.N[1], p.N[2], p.V[0], p.V[1], p.V[2], p.uv[0], p.uv[1]);
    return buf;
}

const float* global_of(const Point& p, const std::string& g) {
    if (g == "P") return p.P;
    if (g == "N") return p.N;
    if (g == "V") return p.V;
    if (g == "uv") return p.uv;
    return nullptr;
}

int global_width(const std::string& g) {
    return g == "uv" ? 2 : 3;
}

Compiled compile_source(const std::string& source, std::string* diagnostics) {
    Compiled c;
    c.comp = std::make_unique<Compilation>();
    std::vector<SourceInput> stdlib;
    for (const auto& s : stdlib_sources()) stdlib.push_back({s.name, s.text});
    if (!c.comp->load({{"difftest.lobe", source}}, stdlib)) {
        if (diagnostics) *diagnostics = c.comp->diagnostics().render_to_string();
        return c;
    }
    c.material = c.comp->find_material("g");
    if (!c.material && diagnostics) *diagnostics = "no material g";
    return c;
}

} // namespace lobe::testgen
