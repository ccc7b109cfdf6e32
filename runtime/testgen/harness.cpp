#include "runtime/testgen/harness.h"

#include "runtime/gl/light_uniforms.h"

#include <sstream>

namespace lobe::testgen {
namespace {

// The entry's parameter names from "vec3 g_surface(vec3 P, vec3 N)".
std::vector<std::string> parameters(const std::string& sig) {
    std::vector<std::string> out;
    const size_t open = sig.find('('), close = sig.rfind(')');
    std::stringstream args(sig.substr(open + 1, close - open - 1));
    for (std::string a; std::getline(args, a, ',');) {
        while (!a.empty() && a.back() == ' ') a.pop_back();
        if (!a.empty()) out.push_back(a.substr(a.rfind(' ') + 1));
    }
    return out;
}

gl::Uniform param_uniform(const std::string& name, const Constant& d) {
    switch (d.type) {
    case Type::Bool: return gl::Uniform::of(name, d.v[0] != 0);
    case Type::Int: return gl::Uniform::of(name, int32_t(d.v[0]));
    case Type::Float: return gl::Uniform::of(name, float(d.v[0]));
    case Type::Vec2: return gl::Uniform::of(name, glm::vec2(d.v[0], d.v[1]));
    case Type::Vec3: return gl::Uniform::of(name, glm::vec3(d.v[0], d.v[1], d.v[2]));
    default: return gl::Uniform::of(name, glm::vec4(d.v[0], d.v[1], d.v[2], d.v[3]));
    }
}

} // namespace

Harness make_harness(const glsl::LibraryShader& lib, glsl::Target target, int points, std::string* error) {
    Harness h;
    h.globals = parameters(lib.signature);
    h.param_uniforms = lib.param_uniforms;
    const std::string n = std::to_string(points);
    std::string fs = lib.text, call = lib.entry + "(";
    for (size_t k = 0; k < h.globals.size(); ++k) {
        const std::string& g = h.globals[k];
        if (!global_of(Point{}, g)) {
            *error = "unexpected global '" + g + "' in " + lib.signature;
            return h;
        }
        fs += "\nuniform " + std::string(global_width(g) == 2 ? "vec2" : "vec3") + " lobe_tg_" + g + "[" + n +
              "];";
        call += std::string(k ? ", " : "") + "lobe_tg_" + g + "[int(gl_FragCoord.x)]";
    }
    h.fragment = fs + "\nlayout(location = 0) out vec4 lobe_tg_out;\nvoid main() { lobe_tg_out = vec4(" +
                 call + "), 1.0); }\n";
    h.vertex =
        std::string(glsl::version_directive(target)) +
        "\nlayout(location = 0) in vec3 position;\nvoid main() { gl_Position = vec4(position, 1.0); }\n";
    error->clear();
    return h;
}

std::vector<gl::Uniform> harness_uniforms(const Harness& h, const Module& m, std::span<const Point> pts) {
    std::vector<gl::Uniform> u = gl::light_uniforms(test_lights(), glm::vec3(0.0f), glm::vec3(0.0f));
    for (size_t k = 0; k < m.params.size() && k < h.param_uniforms.size(); ++k)
        u.push_back(param_uniform(h.param_uniforms[k], m.params[k].def));
    for (const std::string& g : h.globals) {
        const int w = global_width(g);
        std::vector<float> values;
        for (const Point& p : pts) values.insert(values.end(), global_of(p, g), global_of(p, g) + w);
        u.push_back(gl::Uniform::array("lobe_tg_" + g, w == 2 ? gl::UniformType::Vec2 : gl::UniformType::Vec3,
                                       values));
    }
    return u;
}

} // namespace lobe::testgen
