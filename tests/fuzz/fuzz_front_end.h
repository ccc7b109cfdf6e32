// What the fuzz targets over lobe source share (docs/testing.md, "Fuzzing"): the input as one user
// file analyzed with the embedded stdlib, and a hard failure that libFuzzer reports as a crash.
#pragma once
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "lang/driver.h"
#include "stdlib/stdlib_sources.h"

namespace lobe::fuzz {

// The names the stdlib declares (functions, constants, materials).
inline const std::set<std::string, std::less<>>& stdlib_names() {
    static const std::set<std::string, std::less<>> names = [] {
        std::vector<SourceInput> stdlib;
        for (const auto& e : stdlib_sources()) stdlib.push_back({e.name, e.text});
        Compilation c;
        c.load({}, stdlib);
        std::set<std::string, std::less<>> out;
        for (const Unit& u : c.program().units) {
            for (const auto& f : u.funcs) out.insert(f->name);
            for (const auto& k : u.consts) out.insert(k->var.name);
            for (const auto& m : u.materials) out.insert(m->name);
        }
        return out;
    }();
    return names;
}

// Whether the text has an identifier-like word (comments and strings included) that the stdlib
// declares. Without one, the stdlib cannot change whether or how the text compiles (only the
// "did you mean" suggestions of its diagnostics), so it is left out: under ASan parsing and
// analyzing the stdlib costs about 5 ms per input, 20 times the rest of a small one.
inline bool mentions_stdlib(std::string_view text) {
    auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    for (size_t i = 0; i < text.size();) {
        if (!word_char(text[i])) {
            ++i;
            continue;
        }
        size_t j = i;
        while (j < text.size() && word_char(text[j])) ++j;
        if (stdlib_names().count(text.substr(i, j - i))) return true;
        i = j;
    }
    return false;
}

// The front end on `data` as the file `name` (a .brdf name reads it as BRDF Explorer's format); null
// when it reports errors (a correct refusal, not a finding).
inline std::unique_ptr<Compilation> compile(const uint8_t* data, size_t size,
                                            const char* name = "fuzz.lobe") {
    static const std::vector<SourceInput> stdlib = [] {
        std::vector<SourceInput> s;
        for (const auto& e : stdlib_sources()) s.push_back({e.name, e.text});
        return s;
    }();
    const std::string text(reinterpret_cast<const char*>(data), size);
    auto comp = std::make_unique<Compilation>();
    const bool ok = comp->load({{name, text}}, mentions_stdlib(text) ? stdlib : std::vector<SourceInput>{});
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
