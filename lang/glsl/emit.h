// The GLSL back end: an IR module (after -O2: call-free) as GLSL text for glsl450, glsl330 or essl300.
// Two forms (docs/glsl.md):
//  - library: the material as functions plus its parameters as uniforms and a documented entry point,
//    `vec3 <material>_brdf(vec3 L, vec3 V, vec3 N, ...)` or `vec3 <material>_surface(...)`;
//  - program: a vertex + fragment shader pair that draws a mesh with the CPU renderer's lighting.
// The emitter does not validate; lang/glsl/check.h does (the CLI validates every shader it writes).
#pragma once

#include "lang/glsl/emit_function.h"
#include "lang/glsl/target.h"
#include "lang/ir/ir.h"
#include "lang/passes/reflection.h"

#include <functional>
#include <string>
#include <vector>

namespace lobe::glsl {

struct EmitOptions {
    Target target = Target::Glsl450;
    std::function<std::string(Span)> locate; // "file:line" for `// file:line` comments; empty: none
};

// The material's parameters as uniforms: one name per module parameter, in order.
struct LibraryShader {
    std::string text;                        // starts with the #version line; no main()
    std::string entry;                       // "blinn_phong_brdf"
    std::string signature;                   // "vec3 blinn_phong_brdf(vec3 L, vec3 V, vec3 N)"
    std::vector<std::string> param_uniforms; // uniform (or block member) name of each parameter
    std::string validation_main;             // a fragment main() calling the entry, to append for checking
};

// `m` after -O2 (its entry call-free). A brdf-form module gives <material>_brdf, a surface-form one
// <material>_surface. Throws EmitError for IR it cannot write.
LibraryShader emit_library(const Module& m, const EmitOptions& options);

enum class Shading {
    Phong,   // the material per fragment, normals interpolated (the default)
    Gouraud, // the material per vertex in the vertex shader, colours interpolated
    Flat,    // the material per face in the vertex shader, from a_shade_position/a_shade_normal (the face's
             // centroid and normal, repeated on its 3 vertices of an un-indexed mesh); a `flat` colour
};

struct ProgramShaders {
    std::string vertex, fragment;
    std::vector<std::string> param_uniforms;
};

// `m`: a surface-form module after -O2, for a brdf-form material the output of
// lobe::program_module() or prepare_material() (lang/pipeline.h), as the CPU renderer runs it.
ProgramShaders emit_program(const Module& m, const EmitOptions& options, Shading shading = Shading::Phong);

} // namespace lobe::glsl
