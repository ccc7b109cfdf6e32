// What the fuzz targets over lobe source share (docs/testing.md, "Fuzzing"): the input as one user
// file analyzed with the embedded stdlib, and a hard failure that libFuzzer reports as a crash.
#pragma once
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "lang/driver.h"
#include "stdlib/stdlib_sources.h"

namespace lobe::fuzz {

// The front end on `data`; null when it reports errors (a correct refusal, not a finding).
inline std::unique_ptr<Compilation> compile(const uint8_t* data, size_t size) {
    static const std::vector<SourceInput> stdlib = [] {
        std::vector<SourceInput> s;
        for (const auto& e : stdlib_sources()) s.push_back({e.name, e.text});
        return s;
    }();
    auto comp = std::make_unique<Compilation>();
    const bool ok =
        comp->load({{"fuzz.lobe", std::string(reinterpret_cast<const char*>(data), size)}}, stdlib);
    std::ostringstream rendered; // the diagnostics as `lobe check` prints them: carets under any bytes
    comp->diagnostics().render(rendered);
    return ok ? std::move(comp) : nullptr;
}

// A broken promise: print what and where, then abort so that libFuzzer keeps the input.
[[noreturn]] inline void finding(const std::string& what) {
    std::fprintf(stderr, "lobe fuzz finding: %s\n", what.c_str());
    std::abort();
}

} // namespace lobe::fuzz
