// The GLSL program that runs a generated material at a set of shading points on a GL implementation
// (docs/testing.md, "Test bundles"): the material's library shader for a target, wrapped in a main()
// that evaluates the entry at point k = int(gl_FragCoord.x) of uniform arrays (so no compiler folds
// the inputs) and writes vec4(colour, 1.0) to an RGBA32F target, one pixel per point; the vertex
// shader draws one triangle over the viewport. The differential tester's llvmpipe leg and the
// `lobe testgen` bundles use it, so both run the same shader.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "lang/glsl/emit.h"
#include "lang/glsl/target.h"
#include "lang/ir/ir.h"
#include "lang/testgen/points.h"
#include "runtime/gl/draw.h"
#include "runtime/gl/uniforms.h"

namespace lobe::testgen {

inline constexpr int kMaxHarnessPoints = 64; // points per draw (uniform array length)

struct Harness {
    std::string vertex, fragment;
    std::vector<std::string> globals;        // the entry's parameters (P, N, V, uv), in order
    std::vector<std::string> param_uniforms; // the uniform of each module parameter
};

// `lib`: emit_library of the -O2 library module for `target`. Empty *error on success; an entry
// parameter that is not one of the globals a point has is an error.
Harness make_harness(const glsl::LibraryShader& lib, glsl::Target target, int points, std::string* error);

// Every uniform of the harness: the lighting uniforms of test_lights() (no ambient, no environment),
// each parameter at its default (from `m`, the module emitted) and the point arrays.
std::vector<gl::Uniform> harness_uniforms(const Harness& h, const Module& m, std::span<const Point> pts);

// The one triangle (attribute 0: 3 floats) that covers the viewport.
inline gl::Mesh harness_mesh() { // (inline: the bundle checker in the GL module links no lang/ code)
    gl::Mesh mesh;
    mesh.attributes = {-1, -1, 0, 3, -1, 0, -1, 3, 0};
    mesh.layout = {{0, 3, 0}};
    return mesh;
}

} // namespace lobe::testgen
