// Runs one generated program on lobe's CPU back ends and compares them (docs/testing.md, "Differential
// testing"): in each arithmetic policy the reference evaluator on the -O0 module and on the -O2 module,
// and the batched interpreter on the inlined and on the -O2 module, all bit-identical (NaN = NaN) to
// the evaluator on -O0. llvmpipe is gl_backend.h.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "lang/driver.h"
#include "lang/ir/ir.h"
#include "lang/light_model.h"
#include "lang/testgen/points.h"

namespace lobe::difftest {

using namespace lobe::testgen; // Point, make_points, test_lights, Compiled (lang/testgen/points.h)

// A disagreement: which comparison, in which policy, at which point, with the values.
struct Finding {
    std::string check;  // "eval -O0 vs -O2", "interp inline vs eval", "interp -O2 vs eval", "gl vs eval", ...
    std::string policy; // "exact", "fast", "double"
    int point = -1;
    std::string detail;
};

struct Outcome {
    bool accepted = false;   // sema took the program
    std::string diagnostics; // when it did not
    long long points = 0, comparisons = 0, gl_points = 0, gl_exempt = 0;
    std::map<std::string, long long> gl_exempt_why; // reason -> points
    std::vector<Finding> findings;
};

// Which comparisons to make (the reducer asks for one).
struct Checks {
    unsigned policies = 7; // bit k: MathPolicy(k) (exact, fast, double)
    bool cpu = true;
    bool gl = false;
    bool mask_llvmpipe_bugs =
        true; // lang/testgen/gl_tolerance.h's known llvmpipe bugs: exempt, counted apart
};

Outcome run_program(const std::string& source, std::span<const Point> points, const Checks& checks);

// Bit equality of a float result with the evaluator's value, NaN = NaN.
bool same_value(double a, double b);
bool same_float(float a, double b);

} // namespace lobe::difftest
