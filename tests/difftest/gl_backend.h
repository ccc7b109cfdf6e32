// The llvmpipe leg of the differential test: the program's library form (glsl450, glsl330 and essl300;
// the exact policy) run on
// llvmpipe at every point (the globals reach the shader as uniform arrays, so no compiler folds them),
// compared with the reference evaluator on the same -O2 module within the documented tolerances of
// docs/glsl.md ("Known differences from the CPU renderer"), which lang/testgen/gl_tolerance.cpp keeps in one
// table.
#pragma once
#include <span>

#include "lang/glsl/target.h"
#include "tests/difftest/backends.h"

namespace lobe::difftest {

// Appends "gl TARGET ..." findings to `o` and counts o.gl_points / o.gl_exempt (a point per target), for
// each of the three targets.
void run_gl(const Compiled& c, std::span<const Point> pts, Outcome& o, bool mask_llvmpipe_bugs = true);
void run_gl_target(const Compiled& c, std::span<const Point> pts, Outcome& o, bool mask_llvmpipe_bugs,
                   glsl::Target target);

// False when no llvmpipe context can be made (the caller reports it and skips the GL share).
bool gl_available();

} // namespace lobe::difftest
