// BRDF Explorer's loader, re-read from its format description: line 1 `analytic`; every later line
// trimmed, blank lines and lines starting with '#' skipped everywhere; sections `::begin NAME` ...
// `::end NAME` (parameters, shader, isFunc), not nested; parameter lines `float NAME MIN MAX DEFAULT`,
// `bool NAME 0|1`, `color NAME R G B`.
#include "lang/brdf_import.h"

#include <cctype>
#include <cstdlib>

#include "lang/ast.h"

namespace lobe {
namespace {

struct Line {
    uint32_t begin = 0; // offset of the trimmed text in the .brdf
    std::string_view text;
    std::string_view indent; // the whitespace before it (kept in the generated shader code)
};

std::vector<Line> trimmed_lines(std::string_view all) {
    std::vector<Line> out;
    size_t i = 0;
    while (i <= all.size()) {
        size_t e = i;
        while (e < all.size() && all[e] != '\n' && all[e] != '\r') ++e;
        size_t b = i, t = e;
        while (b < t && std::isspace(static_cast<unsigned char>(all[b]))) ++b;
        while (t > b && std::isspace(static_cast<unsigned char>(all[t - 1]))) --t;
        out.push_back({static_cast<uint32_t>(b), all.substr(b, t - b), all.substr(i, b - i)});
        if (e >= all.size()) break;
        i = e + (all[e] == '\r' && e + 1 < all.size() && all[e + 1] == '\n' ? 2 : 1);
    }
    return out;
}

struct Word {
    uint32_t begin = 0;
    std::string_view text;
};

std::vector<Word> words(const Line& l) {
    std::vector<Word> out;
    size_t i = 0;
    while (i < l.text.size()) {
        while (i < l.text.size() && std::isspace(static_cast<unsigned char>(l.text[i]))) ++i;
        size_t b = i;
        while (i < l.text.size() && !std::isspace(static_cast<unsigned char>(l.text[i]))) ++i;
        if (i > b) out.push_back({l.begin + static_cast<uint32_t>(b), l.text.substr(b, i - b)});
    }
    return out;
}

// A decimal number that is also a lobe literal (with an optional sign), so it is copied verbatim:
// [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?. A scan, not std::regex: libstdc++'s
// matcher recurses once per character, and a long enough number overflowed the stack.
bool is_number(std::string_view s) {
    size_t i = 0;
    auto digits = [&] {
        const size_t from = i;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
        return i > from;
    };
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    const bool whole = digits();
    bool fraction = false;
    if (i < s.size() && s[i] == '.') {
        ++i;
        fraction = digits();
    }
    if (!whole && !fraction) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        if (!digits()) return false;
    }
    return i == s.size();
}

bool is_keyword(std::string_view s) {
    static const char* const kKeywords[] = {
#define TOKEN(name, spelling)
#define KEYWORD(name, spelling) spelling,
#include "lang/tokens.def"
    };
    for (const char* k : kKeywords)
        if (s == k) return true;
    return false;
}

// Builds the generated text and its source map.
class Writer {
  public:
    void point(uint32_t orig) { map_.push_back({pos(), pos(), orig, false}); }
    void raw(std::string_view s) { text_ += s; }
    void copy(const Word& w) { // verbatim: every column maps to the .brdf
        map_.push_back({pos(), pos() + static_cast<uint32_t>(w.text.size()), w.begin, true});
        text_ += w.text;
    }
    std::string text_;
    std::vector<SourceSegment> map_;

  private:
    uint32_t pos() const { return static_cast<uint32_t>(text_.size()); }
};

enum class Section { None, Parameters, Shader, IsFunc };

Section section_named(std::string_view n) {
    for (size_t k = 0; k < std::size(kBrdfSections); ++k)
        if (n == kBrdfSections[k]) return Section(k + 1); // Parameters, Shader, IsFunc
    return Section::None;
}

class Importer {
  public:
    Importer(const SourceManager& sm, uint32_t file, Diagnostics& diags)
        : sm_(sm), file_(file), diags_(diags) {}

    std::optional<BrdfImport> run() {
        const SourceFile& f = sm_.file(file_);
        std::vector<Line> lines = trimmed_lines(f.text);
        if (lines.empty() || lines[0].text != "analytic") {
            error(lines.empty() ? Word{} : Word{lines[0].begin, lines[0].text},
                  "a BRDF Explorer file starts with the line 'analytic' (lobe reads analytic BRDFs only)");
            return std::nullopt;
        }
        out_.raw("// Imported by lobe import-brdf from " + base_name(f.name) +
                 ", a BRDF Explorer analytic BRDF (docs/brdf.md).\n"
                 "// X and Y of BRDF(L, V, N, X, Y) are lobe's tangent T and bitangent B.\n");
        out_.point(0);
        out_.raw("material " + brdf_material_name(f.name) + " {\n");
        Section in = Section::None;
        Word opened;
        bool seen[4] = {};
        for (size_t k = 1; k < lines.size() && !diags_.too_many(); ++k) {
            const Line& l = lines[k];
            if (l.text.empty() || l.text[0] == '#') {
                if (in == Section::Shader && !l.text.empty()) {
                    out_.raw("    // dropped, as BRDF Explorer does: ");
                    out_.raw(l.text);
                    out_.raw("\n");
                } else if (in == Section::Shader) {
                    out_.raw("\n");
                }
                continue;
            }
            std::vector<Word> w = words(l);
            if (w[0].text == kBrdfSectionMarkers[0] || w[0].text == kBrdfSectionMarkers[1]) {
                const bool begin = w[0].text == kBrdfSectionMarkers[0];
                if (w.size() != 2) {
                    error(w[0],
                          "expected '" + std::string(w[0].text) + " NAME' (parameters, shader or isFunc)");
                    continue;
                }
                Section s = section_named(w[1].text);
                if (begin) {
                    if (s == Section::None) {
                        error(w[1], "unknown section '" + std::string(w[1].text) +
                                        "' (BRDF Explorer's sections are parameters, shader and isFunc)");
                        continue;
                    }
                    if (in != Section::None) {
                        error(w[0], "'::begin " + std::string(w[1].text) + "' inside section '" +
                                        std::string(opened.text) + "': sections do not nest");
                        continue;
                    }
                    if (seen[int(s)]) {
                        error(w[1], "a second '" + std::string(w[1].text) + "' section");
                        continue;
                    }
                    seen[int(s)] = true;
                    in = s, opened = w[1];
                    if (s == Section::Shader) {
                        shader_begin_ = l.begin;
                        out_.point(l.begin);
                        out_.raw("\n");
                    }
                    if (s == Section::IsFunc)
                        diags_.warning(span(w[1]),
                                       "the isFunc section (BRDF Explorer's importance sampling) is "
                                       "ignored: lobe samples the environment without it");
                } else if (in == Section::None || s != in) {
                    error(w[1], in == Section::None
                                    ? "'::end " + std::string(w[1].text) + "' without '::begin'"
                                    : "'::end " + std::string(w[1].text) + "' closes section '" +
                                          std::string(opened.text) + "'");
                } else {
                    in = Section::None;
                }
                continue;
            }
            switch (in) {
            case Section::Parameters: parameter(l, w); break;
            case Section::Shader:
                out_.raw("    ");
                out_.raw(l.indent);
                out_.copy({l.begin, l.text});
                out_.raw("\n");
                break;
            case Section::IsFunc: break;
            case Section::None:
                error(w[0], "expected '::begin parameters', '::begin shader' or '::begin isFunc', found '" +
                                std::string(w[0].text) + "'");
                break;
            }
        }
        if (in != Section::None)
            error(opened, "section '" + std::string(opened.text) + "' is not closed: expected '::end " +
                              std::string(opened.text) + "'");
        if (!seen[int(Section::Shader)] && !failed_)
            error({lines[0].begin, lines[0].text}, "the file has no '::begin shader' section");
        if (failed_) return std::nullopt;
        out_.point(shader_begin_);
        out_.raw("\n    color brdf(vec3 L, vec3 V, vec3 N) { return BRDF(L, V, N, T, B); }\n}\n");
        return BrdfImport{std::move(out_.text_), std::move(out_.map_), shader_begin_};
    }

  private:
    Span span(const Word& w) const {
        return {file_, w.begin, w.begin + static_cast<uint32_t>(std::max<size_t>(1, w.text.size()))};
    }
    void error(const Word& w, std::string msg) {
        diags_.error(span(w), std::move(msg));
        failed_ = true;
    }

    static std::string base_name(const std::string& path) {
        size_t s = path.find_last_of('/');
        return s == std::string::npos ? path : path.substr(s + 1);
    }

    bool number(const Word& w, double& v) {
        if (!is_number(w.text)) {
            error(w, "expected a number, found '" + std::string(w.text) + "'");
            return false;
        }
        v = std::strtod(std::string(w.text).c_str(), nullptr);
        return true;
    }

    void parameter(const Line& l, const std::vector<Word>& w) {
        const std::string_view kind = w[0].text;
        size_t want = 0;
        for (const BrdfParamKind& k : kBrdfParamKinds)
            if (kind == k.name) want = k.words;
        if (want == 0) {
            error(w[0], "unknown parameter type '" + std::string(kind) +
                            "': BRDF Explorer's are 'float NAME MIN MAX DEFAULT', 'bool NAME 0|1' and "
                            "'color NAME R G B'");
            return;
        }
        if (w.size() != want) {
            const char* form = kind == "float"  ? "float NAME MIN MAX DEFAULT"
                               : kind == "bool" ? "bool NAME 0|1"
                                                : "color NAME R G B";
            error(w.size() > want ? w[want] : w.back(), std::string("expected '") + form + "' (" +
                                                            std::to_string(want) + " words), found " +
                                                            std::to_string(w.size()));
            return;
        }
        double v[3] = {};
        for (size_t k = 2; k < want; ++k)
            if (!number(w[k], v[k - 2])) return;
        if (kind == "float") {
            if (v[0] > v[1])
                return error(w[3], "the maximum " + std::string(w[3].text) + " is below the minimum " +
                                       std::string(w[2].text));
            if (v[2] < v[0] || v[2] > v[1])
                return error(w[4], "the default " + std::string(w[4].text) + " lies outside [" +
                                       std::string(w[2].text) + ", " + std::string(w[3].text) + "]");
        }
        if (kind == "bool" && w[2].text != "0" && w[2].text != "1")
            return error(w[2], "a bool parameter's value is 0 or 1, found '" + std::string(w[2].text) + "'");
        out_.point(l.begin);
        out_.raw("    param " + std::string(kind) + " ");
        out_.copy(w[1]);
        out_.raw(" = ");
        if (kind == "float") {
            out_.copy(w[4]);
            out_.raw(" in [");
            out_.copy(w[2]);
            out_.raw(", ");
            out_.copy(w[3]);
            out_.raw("]");
        } else if (kind == "bool") {
            out_.point(w[2].begin);
            out_.raw(w[2].text == "1" ? "true" : "false");
        } else {
            out_.raw("color(");
            for (size_t k = 2; k < 5; ++k) {
                out_.copy(w[k]);
                out_.raw(k < 4 ? ", " : ")");
            }
        }
        out_.raw(";\n");
    }

    const SourceManager& sm_;
    uint32_t file_;
    Diagnostics& diags_;
    Writer out_;
    uint32_t shader_begin_ = 0;
    bool failed_ = false;
};

} // namespace

bool is_brdf_path(std::string_view path) {
    if (path.size() < 5) return false;
    std::string ext(path.substr(path.size() - 5));
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".brdf";
}

std::string brdf_material_name(std::string_view path) {
    size_t s = path.find_last_of('/');
    std::string_view base = s == std::string_view::npos ? path : path.substr(s + 1);
    size_t dot = base.find_last_of('.');
    if (dot != std::string_view::npos && dot > 0) base = base.substr(0, dot);
    std::string name;
    for (char c : base) name += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) name = "_" + name;
    if (is_keyword(name)) name += "_";
    return name;
}

std::optional<BrdfImport> import_brdf(const SourceManager& sm, uint32_t brdf_file, Diagnostics& diags) {
    return Importer(sm, brdf_file, diags).run();
}

bool check_brdf_entry(const Unit& unit, const SourceManager& sm, uint32_t brdf_file, uint32_t shader_begin,
                      Diagnostics& diags) {
    const std::string want(kBrdfEntry);
    if (unit.materials.empty()) return false; // the parser has reported why
    for (const auto& f : unit.materials[0]->funcs) {
        if (f->name != "BRDF") continue;
        bool ok = f->ret == Type::Vec3 && f->args.size() == 5;
        for (size_t k = 0; ok && k < 5; ++k) ok = f->args[k].type == Type::Vec3;
        if (ok) return true;
        diags.error(f->name_span, std::string("the shader's BRDF must be '") + want + "'");
        return false;
    }
    std::string_view line = sm.file(brdf_file).text;
    size_t end = line.find_first_of("\r\n", shader_begin);
    diags.error(
        {brdf_file, shader_begin, static_cast<uint32_t>(end == std::string_view::npos ? line.size() : end)},
        std::string("the shader section defines no '") + want + "'");
    return false;
}

} // namespace lobe
