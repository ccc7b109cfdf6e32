// Shared by the emitter tests: compile lobe source to an -O2 module, run a library-form surface function
// of P on llvmpipe for many points, and evaluate the same module with the reference evaluator.
#pragma once

#include "lang/driver.h"
#include "lang/glsl/emit.h"
#include "lang/ir/eval.h"
#include "lang/ir/verify.h"
#include "runtime/gl/draw.h"
#include "stdlib/stdlib_sources.h"
#include "tests/lang/test_util.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <span>
#include <sstream>
#include <string>
#include <vector>

namespace lobe::test {

// The lowered (not yet optimized) module of material `name` in `source`; sets *error on failure.
inline Module lower_material(const std::string& source, const std::string& name, std::string* error) {
    Compilation comp;
    if (!comp.load({{"test.lobe", source}}, stdlib_inputs())) {
        std::ostringstream diag;
        comp.diagnostics().render(diag, false);
        *error = diag.str();
        return {};
    }
    const MaterialDecl* m = comp.find_material(name);
    if (!m) {
        *error = "no material " + name;
        return {};
    }
    return comp.lower(*m);
}

// A material `name` whose surface colour is (expr, 0, 0), expr over the floats a, b, c = P.x, P.y, P.z.
inline std::string abc_material(const std::string& name, const std::string& expr) {
    return "material " + name + " {\n    color surface() {\n        float a = P.x;\n" +
           "        float b = P.y;\n        float c = P.z;\n        return color(" + expr +
           ", 0.0, 0.0);\n    }\n}\n";
}

// Runs `entry(P)` (a library-form function of P only) on llvmpipe for each point; the points reach the
// shader as uniforms, so no compiler folds them. Returns the rgb of each point, or sets *error.
inline std::vector<glm::vec3> run_on_llvmpipe(const glsl::LibraryShader& lib,
                                              std::span<const glm::vec3> points, std::string* error) {
    constexpr size_t kBatch = 256;
    std::string fs = lib.text + "\nuniform vec3 lobe_test_p[" + std::to_string(kBatch) +
                     "];\nlayout(location = 0) out vec4 lobe_test_out;\nvoid main() {\n"
                     "    vec3 P = lobe_test_p[int(gl_FragCoord.x)];\n"
                     "    lobe_test_out = vec4(" +
                     lib.entry + "(P), 1.0);\n}\n";
    const bool es = lib.text.starts_with("#version 300 es");
    const std::string vs =
        std::string(es ? "#version 300 es\n" : "#version 450 core\n") +
        "layout(location = 0) in vec3 position;\nvoid main() { gl_Position = vec4(position, 1.0); }\n";
    gl::ShaderProgram program = gl::ShaderProgram::from_source(vs, fs);
    if (!program.ok()) {
        *error = program.log() + "\n" + fs;
        return {};
    }
    gl::Mesh mesh;
    mesh.attributes = {-1, -1, 0, 3, -1, 0, -1, 3, 0};
    mesh.layout = {{0, 3, 0}};
    std::vector<glm::vec3> out;
    for (size_t first = 0; first < points.size(); first += kBatch) {
        const size_t n = std::min(kBatch, points.size() - first);
        std::vector<float> values;
        for (size_t k = 0; k < n; ++k)
            values.insert(values.end(), {points[first + k].x, points[first + k].y, points[first + k].z});
        const gl::Uniform u = gl::Uniform::array("lobe_test_p", gl::UniformType::Vec3, values);
        gl::DrawOptions o;
        o.width = static_cast<int>(n);
        o.height = 1;
        gl::DrawResult r = gl::draw(program, {&mesh, 1}, {&u, 1}, o);
        if (!r.ok) {
            *error = r.error;
            return {};
        }
        for (size_t k = 0; k < n; ++k) out.push_back({r.rgb[3 * k], r.rgb[3 * k + 1], r.rgb[3 * k + 2]});
    }
    return out;
}

// The reference evaluator at P (the other globals zero).
inline glm::vec3 evaluate_at(const Module& m, glm::vec3 P) {
    EvalInputs in;
    in.globals[static_cast<int>(GlobalId::P)] = Constant{Type::Vec3, {P.x, P.y, P.z, 0}};
    EvalResult r = evaluate(m, in);
    if (!r.ok) return glm::vec3(std::nanf("1"));
    return {float(r.value.v[0]), float(r.value.v[1]), float(r.value.v[2])};
}

// Distance in units in the last place; +0 and -0 are 0 apart, NaN is far from everything but NaN.
inline int64_t ulp_distance(float a, float b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : INT64_MAX;
    auto ordered = [](float x) {
        const int32_t i = std::bit_cast<int32_t>(x);
        return i < 0 ? -int64_t(i & 0x7FFFFFFF) : int64_t(i);
    };
    return std::llabs(ordered(a) - ordered(b));
}

inline bool same_bits(float a, float b) {
    return (std::isnan(a) && std::isnan(b)) || std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b);
}

} // namespace lobe::test
