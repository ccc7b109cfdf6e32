// The checks the fuzz targets over lobe source run on each material the front end accepts
// (docs/testing.md, "Fuzzing"): fuzz_source and fuzz_brdf the pipeline and the evaluator
// (check_pipeline), fuzz_glsl and fuzz_brdf the GLSL through glslang (check_glsl).
#pragma once
#include <cmath>
#include <cstring>
#include <stdexcept>
#include "lang/analysis/numerics.h"
#include "lang/glsl/check.h"
#include "lang/glsl/emit.h"
#include "lang/ir/eval.h"
#include "lang/pipeline.h"
#include "lang/testgen/points.h"
#include "tests/fuzz/fuzz_front_end.h"

namespace lobe::fuzz {

// Ordinary, grazing, back-facing and degenerate points (docs/hard_cases.md), lit by the lights of the
// differential tester (lang/testgen/points.h).
inline const testgen::Point kPoints[] = {
    {{0.1f, 0.2f, 0.3f}, {0, 0, 1}, {0.6f, 0, 0.8f}},
    {{1, -1, 2}, {0, 1, 0}, {1, 1e-7f, 0}},
    {{0, 0, 0}, {0, 0, -1}, {0, 0, 1}},
    {{1e30f, 0, -1e30f}, {0, 0, 0}, {0, 0, 0}},
};

inline bool same_bits(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, 8) == 0;
}

// Prepares at -O0 and -O2 and evaluates both at a few points: any difference is a finding.
inline void check_pipeline(const Compilation& comp, const MaterialDecl& mat, MathPolicy policy,
                           int env_samples) {
    Module lowered = comp.lower(mat, policy);
    lowered.math = policy;
    PipelineOptions opts;
    opts.math = policy;
    opts.reflection.env_samples = env_samples;
    PreparedModule m0, m2;
    try {
        opts.opt_level = 0;
        m0 = prepare_material(lowered, opts);
        opts.opt_level = 2;
        m2 = prepare_material(lowered, opts);
    } catch (const std::exception& e) {
        finding(std::string("prepare_material: ") + e.what());
    }
    try {
        check_loop_budget(m2.module, mat.name);
    } catch (const std::runtime_error&) {
        return; // refused before it runs, on both back ends (docs/limits.md)
    }
    NumericsAssumptions a;
    (void)analyze_numerics(m2.module, a);
    for (const testgen::Point& p : kPoints) {
        const EvalInputs in = testgen::inputs_at(p, policy);
        EvalResult r0 = evaluate(m0.module, in, policy), r2 = evaluate(m2.module, in, policy);
        if (!r0.ok || !r2.ok) finding("evaluator: " + (r0.ok ? r2.error : r0.error));
        for (int c = 0; c < 4; ++c)
            if (!same_bits(r0.value.v[size_t(c)], r2.value.v[size_t(c)]))
                finding("-O0 and -O2 disagree in material '" + mat.name + "' (" +
                        std::string(policy_name(policy)) + "): " + std::to_string(r0.value.v[size_t(c)]) +
                        " vs " + std::to_string(r2.value.v[size_t(c)]));
    }
}

inline void check_shader_text(const std::string& text, glsl::Stage stage, glsl::Target target,
                              const std::string& what) {
    glsl::ShaderCheck c = glsl::check_shader(text, stage, target, what);
    if (!c.ok) finding("glslang rejects the " + what + ":\n" + c.report);
}

// The library and program GLSL for one target (by `size`), each through glslang.
inline void check_glsl(const Compilation& comp, const MaterialDecl& mat, size_t size) {
    const Module lowered = comp.lower(mat);
    std::string err;
    const Module lib = library_module(lowered, &err);
    if (!err.empty()) finding("library_module: " + err);
    const Module prog = program_module(lowered, ReflectionOptions{}, &err);
    if (!err.empty()) finding("program_module: " + err);
    try {
        check_loop_budget(prog, mat.name);
    } catch (const std::runtime_error&) {
        return; // `lobe compile` refuses it with this error
    }
    // one target per input, by its size (glslang is most of the time an input takes)
    const glsl::Target targets[] = {glsl::Target::Glsl450, glsl::Target::Glsl330, glsl::Target::Essl300};
    for (glsl::Target target : {targets[size % 3]}) {
        glsl::EmitOptions opts;
        opts.target = target;
        const std::string t(glsl::target_name(target));
        try {
            glsl::LibraryShader l = glsl::emit_library(lib, opts);
            check_shader_text(l.text + l.validation_main, glsl::Stage::Fragment, target,
                              t + " library of '" + mat.name + "'");
            glsl::ProgramShaders p = glsl::emit_program(prog, opts);
            check_shader_text(p.vertex, glsl::Stage::Vertex, target,
                              t + " vertex shader of '" + mat.name + "'");
            check_shader_text(p.fragment, glsl::Stage::Fragment, target,
                              t + " fragment shader of '" + mat.name + "'");
        } catch (const glsl::EmitError& e) {
            finding("cannot emit " + t + " for '" + mat.name + "': " + e.what());
        }
    }
}

} // namespace lobe::fuzz
