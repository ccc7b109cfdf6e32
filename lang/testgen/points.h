// The inputs every generated program is run on (docs/testing.md, "Differential testing" and "Test
// bundles"): seeded shading points and a fixed set of lights, and the front end of a generated
// program. Shared by the differential tester and `lobe testgen`.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lang/driver.h"
#include "lang/ir/eval.h"
#include "lang/ir/policy.h"
#include "lang/light_model.h"

namespace lobe::testgen {

// A shading point: the globals a generated program reads (the others are 0).
struct Point {
    float P[3] = {}, N[3] = {}, V[3] = {}, uv[2] = {};
};

// `count` points from `seed`: half ordinary (unit N and V, P in [-2, 2]^3, uv in [0, 1]^2), half built
// from hard-case values (0, -0, denormal, tiny, huge, inf, 1 ± ulp, negative) component by component.
std::vector<Point> make_points(uint64_t seed, int count);
// The lights of every run: directional, point (at P of no point), spot, and a point without 1/d².
const std::vector<LightDesc>& test_lights();
std::string describe(const Point& p); // "P=(..) N=(..) V=(..) uv=(..)", %.9g
// The reference evaluator's inputs at the point: its globals and test_lights() seen from P, computed in
// the policy's arithmetic (lang/eval_light.h).
EvalInputs inputs_at(const Point& p, MathPolicy policy);
// The point's value of a global the generated programs read ("P", "N", "V", "uv"), nullptr for others.
const float* global_of(const Point& p, const std::string& global);
int global_width(const std::string& global); // 2 for uv, 3 for P, N, V

// The program compiled once (the front end, with the stdlib), for the back ends to lower per policy.
struct Compiled {
    std::unique_ptr<Compilation> comp;
    const MaterialDecl* material = nullptr; // the material "g"; null when the source was rejected
};
Compiled compile_source(const std::string& source, std::string* diagnostics);

} // namespace lobe::testgen
