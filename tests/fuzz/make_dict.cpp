// Writes the libFuzzer dictionary of the fuzz targets over lobe source (fuzz_source, fuzz_glsl) or
// over BRDF Explorer files (fuzz_brdf), from the closed tables that define those languages: every
// keyword and punctuator (lang/tokens.def), builtin function, shading global, light field and
// builtin constant (lang/builtins.def, lang/matrix_builtins.h, lang/globals.def), preprocessor
// directive and predefined macro (lang/preprocessor.h), and every name the stdlib declares; for
// .brdf, BRDF Explorer's vocabulary (lang/brdf_import.h) too. A mutation can then insert a whole
// name: the lexer and sema look names up in hash tables, which libFuzzer's comparison tracing cannot
// learn words from. docs/testing.md, "Fuzzing". Usage: fuzz_dict lobe|brdf OUTPUT
#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <string_view>

#include "lang/brdf_import.h"
#include "lang/builtins.h"
#include "lang/lexer.h"
#include "lang/matrix_builtins.h"
#include "lang/preprocessor.h"
#include "tests/fuzz/fuzz_front_end.h"

namespace {

// libFuzzer's dictionary syntax: one "quoted" entry per line, \\, \" and \xNN escaped.
std::string quoted(std::string_view w) {
    std::string out = "\"";
    for (unsigned char c : w) {
        if (c == '\\' || c == '"') {
            out += '\\';
            out += char(c);
        } else if (c < 0x20 || c > 0x7e) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02X", c);
            out += hex;
        } else {
            out += char(c);
        }
    }
    return out + "\"";
}

// A token's spelling is a word of the language unless it describes a class ("identifier", "end of file").
bool spelled(std::string_view s) {
    return !s.empty() && s.find(' ') == std::string_view::npos && s != "identifier";
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 3 || (std::string_view(argv[1]) != "lobe" && std::string_view(argv[1]) != "brdf")) {
        std::fprintf(stderr, "usage: fuzz_dict lobe|brdf OUTPUT\n");
        return 2;
    }
    std::set<std::string> words;
#define TOKEN(name, spelling)                                                                                \
    if (spelled(spelling)) words.insert(spelling);
#define KEYWORD(name, spelling) words.insert(spelling);
#include "lang/tokens.def"
#undef TOKEN
#undef KEYWORD
#define GLOBAL(id, name, type, surface_only, doc) words.insert(name);
#define LIGHT_FIELD(id, name, type, doc) words.insert(name);
#define BUILTIN_CONST(id, name, value) words.insert(name);
#include "lang/globals.def"
    for (const std::string& b : lobe::builtin_names()) words.insert(b);
    for (const auto& m : lobe::kMatBuiltins) words.insert(std::string(m.name));
    for (std::string_view d : lobe::kDirectives) words.insert("#" + std::string(d));
    for (std::string_view m : lobe::kPredefinedMacros) words.insert(std::string(m));
    words.insert("defined");
    for (const auto& f : lobe::fuzz::stdlib_files())
        for (const auto& n : f.names) words.insert(n);
    if (std::string_view(argv[1]) == "brdf") {
        for (std::string_view m : lobe::kBrdfSectionMarkers) words.insert(std::string(m));
        for (std::string_view s : lobe::kBrdfSections) words.insert(std::string(s));
        for (const auto& k : lobe::kBrdfParamKinds) words.insert(std::string(k.name));
        words.insert(std::string(lobe::kBrdfEntry));
    }
    const std::string tmp = std::string(argv[2]) + ".tmp";
    {
        std::ofstream out(tmp);
        out << "# Made by fuzz_dict " << argv[1] << " (tests/fuzz/make_dict.cpp) from lobe's tables.\n";
        for (const std::string& w : words) out << quoted(w) << "\n";
        if (!out.flush()) return std::perror(tmp.c_str()), 1;
    }
    if (std::rename(tmp.c_str(), argv[2]) != 0) return std::perror(argv[2]), 1;
    return 0;
}
