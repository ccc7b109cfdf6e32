// Test bundles for GL compiler test suites (docs/testing.md, "Test bundles"): `lobe testgen` writes,
// per generated program, its lobe source, the harness GLSL for each target, the inputs and the
// expected outputs of the double-policy reference evaluator with per-output tolerances (case.json,
// format "lobe-testgen/1"), plus DIR/manifest.json and DIR/run.sh; `lobe testgen --check DIR` runs
// a bundle on the system's GL and compares.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "lang/glsl/target.h"

namespace lobe::testgen {

inline constexpr const char* kBundleFormat = "lobe-testgen/1";
inline constexpr int kMaxBundleCases = 10000; // case folders are named 0000..9999

struct BundleOptions {
    uint64_t seed = 1;
    int count = 20;
    int points = 16; // per case, 1..kMaxHarnessPoints
    std::vector<glsl::Target> targets = {glsl::Target::Glsl450, glsl::Target::Glsl330, glsl::Target::Essl300};
};

enum class BundleStatus { Ok, BadOutput, Internal };

// Writes the bundle into a temporary sibling folder of `dir` and renames it to `dir` at the end, so
// `dir` is either the whole bundle or untouched. `dir` must not exist or be an empty folder.
// *error: "DIR: why" (BadOutput) or what went wrong inside (Internal, e.g. glslang rejected a shader).
BundleStatus write_bundle(const std::string& dir, const BundleOptions& options, std::string* error,
                          std::string* summary);

struct CheckOptions {
    std::vector<std::string> targets; // empty: every target of the bundle
    bool strict = false;              // a failure in a case with a known issue counts as a failure
};

// Runs every case of the bundle at `dir` on the GL context (EGL) and prints a line per failing output and
// a summary to `out`. Returns 0 when every checked output is within its tolerance, 1 on a failure or an
// unreadable bundle (*error), 2 for a target the bundle does not have.
int check_bundle(const std::string& dir, const CheckOptions& options, std::ostream& out, std::string* error);

} // namespace lobe::testgen
