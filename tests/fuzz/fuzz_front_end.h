// What the fuzz targets over lobe source share (docs/testing.md, "Fuzzing"): the input as one user
// file analyzed with the embedded stdlib, and a hard failure that libFuzzer reports as a crash.
#pragma once
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "lang/driver.h"
#include "stdlib/stdlib_sources.h"

namespace lobe::fuzz {

// Calls `f` on every identifier-like word of `text` (comments and strings included).
template <class F> void for_each_word(std::string_view text, F&& f) {
    auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    for (size_t i = 0; i < text.size();) {
        if (!word_char(text[i])) {
            ++i;
            continue;
        }
        size_t j = i;
        while (j < text.size() && word_char(text[j])) ++j;
        f(text.substr(i, j - i));
        i = j;
    }
}

// One stdlib file, the names it declares (functions, constants, materials) and the other stdlib
// files its text names something of (the files it needs, directly).
struct StdlibFile {
    SourceInput input;
    std::set<std::string, std::less<>> names;
    std::vector<size_t> needs;
};

inline const std::vector<StdlibFile>& stdlib_files() {
    static const std::vector<StdlibFile> files = [] {
        std::vector<StdlibFile> out;
        std::vector<SourceInput> all;
        for (const auto& e : stdlib_sources()) {
            out.push_back({{e.name, e.text}, {}, {}});
            all.push_back({e.name, e.text});
        }
        Compilation c;
        if (!c.load({}, all)) std::abort(); // the embedded stdlib compiles
        for (const Unit& u : c.program().units) {
            const std::string& name = c.sources().file(u.file).name;
            for (StdlibFile& f : out) {
                if (f.input.name != name) continue;
                for (const auto& fn : u.funcs) f.names.insert(fn->name);
                for (const auto& k : u.consts) f.names.insert(k->var.name);
                for (const auto& m : u.materials) f.names.insert(m->name);
            }
        }
        for (size_t i = 0; i < out.size(); ++i)
            for_each_word(out[i].input.text, [&](std::string_view w) {
                for (size_t j = 0; j < out.size(); ++j)
                    if (j != i && out[j].names.count(w) &&
                        std::find(out[i].needs.begin(), out[i].needs.end(), j) == out[i].needs.end())
                        out[i].needs.push_back(j);
            });
        return out;
    }();
    return files;
}

// Each name the stdlib declares -> the files declaring it (built once: a hash look-up per word of
// an input, not a set look-up per word and file).
inline const std::unordered_map<std::string_view, std::vector<size_t>>& stdlib_declarers() {
    static const auto index = [] {
        std::unordered_map<std::string_view, std::vector<size_t>> out;
        const std::vector<StdlibFile>& files = stdlib_files();
        for (size_t j = 0; j < files.size(); ++j)
            for (const std::string& name : files[j].names) out[name].push_back(j);
        return out;
    }();
    return index;
}

// The stdlib files that can change whether or how `text` compiles: those declaring a word of the
// text, and the files they need, in the stdlib's order. A file that declares nothing the text or
// those files name cannot change it (only the "did you mean" suggestions of its diagnostics), so
// it is left out: under ASan parsing and analyzing the whole stdlib (42 KB) costs about 5 ms per
// input, 20 times the rest of a small one.
inline std::vector<SourceInput> stdlib_for(std::string_view text) {
    const std::vector<StdlibFile>& files = stdlib_files();
    const auto& declarers = stdlib_declarers();
    std::vector<bool> take(files.size(), false);
    std::vector<size_t> todo;
    for_each_word(text, [&](std::string_view w) {
        const auto it = declarers.find(w);
        if (it == declarers.end()) return;
        for (size_t j : it->second)
            if (!take[j]) take[j] = true, todo.push_back(j);
    });
    while (!todo.empty()) {
        const size_t j = todo.back();
        todo.pop_back();
        for (size_t n : files[j].needs)
            if (!take[n]) take[n] = true, todo.push_back(n);
    }
    std::vector<SourceInput> out;
    for (size_t j = 0; j < files.size(); ++j)
        if (take[j]) out.push_back(files[j].input);
    return out;
}

// The front end on `data` as the file `name` (a .brdf name reads it as BRDF Explorer's format); null
// when it reports errors (a correct refusal, not a finding).
inline std::unique_ptr<Compilation> compile(const uint8_t* data, size_t size,
                                            const char* name = "fuzz.lobe") {
    const std::string text(reinterpret_cast<const char*>(data), size);
    auto comp = std::make_unique<Compilation>();
    const bool ok = comp->load({{name, text}}, stdlib_for(text));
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
