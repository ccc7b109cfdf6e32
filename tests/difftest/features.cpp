#include "tests/difftest/features.h"

#include <cctype>

namespace lobe::difftest {
namespace {

bool has(const std::string& s, const char* what) {
    return s.find(what) != std::string::npos;
}

// arrN[(int(...: an array read or written at a run-time index
bool array_dynamic_index(const std::string& s) {
    for (size_t at = s.find("arr"); at != std::string::npos; at = s.find("arr", at + 3)) {
        size_t k = at + 3;
        while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
        if (k > at + 3 && s.compare(k, 6, "[(int(") == 0) return true;
    }
    return false;
}

} // namespace

// The generator's spellings (lang/testgen/generator_glsl.cpp): arrays are named arrN, run-time
// indices are (int(GLOBAL) + ...).
const std::vector<Feature>& features() {
    static const std::vector<Feature> all = {
        {"matN", [](const std::string& s) { return has(s, "mat2") || has(s, "mat3") || has(s, "mat4"); }},
        {"inverse", [](const std::string& s) { return has(s, "inverse("); }},
        {"singular inverse",
         [](const std::string& s) {
             return has(s, "inverse(outerProduct(") || has(s, "inverse(mat2(0.0))") ||
                    has(s, "inverse(mat3(0.0))") || has(s, "inverse(mat4(0.0))");
         }},
        {"determinant", [](const std::string& s) { return has(s, "determinant("); }},
        {"bvecN", [](const std::string& s) { return has(s, "bvec"); }},
        {"ivecN", [](const std::string& s) { return has(s, "ivec"); }},
        {"out/inout parameters", [](const std::string& s) { return has(s, "out "); }},
        {"modf", [](const std::string& s) { return has(s, "modf("); }},
        {"frexp", [](const std::string& s) { return has(s, "frexp("); }},
        {"arrays", [](const std::string& s) { return has(s, " arr"); }},
        {"array, run-time index", array_dynamic_index},
        {".length()", [](const std::string& s) { return has(s, ".length()"); }},
    };
    return all;
}

} // namespace lobe::difftest
