// `lobe check --accuracy`: the per-op local error report (lang/analysis/local_error.h,
// docs/local_error.md), as a ranked table or JSON.
#pragma once
#include <cstdint>
#include <string>

#include "lang/driver.h"

namespace CLI {
class App;
}

namespace lobe {

struct AccuracyOptions {
    bool enabled = false;
    int samples = 4096;
    uint64_t seed = 1;
    int top = 10; // 0: every op
    bool json = false;
    std::string material; // empty: every material of the file
};

// Adds --accuracy, --samples, --seed, --top, --json and --material to `lobe check`.
void add_accuracy_options(CLI::App& check, AccuracyOptions& o);

// Prints the report of every selected material of `comp` (loaded from `file`) on stdout. Returns an
// exit code: 0 for a report (it is not a verdict), 1 for an unknown material, 3 for a compiler bug.
int run_accuracy(const Compilation& comp, const std::string& file, const AccuracyOptions& o);

} // namespace lobe
