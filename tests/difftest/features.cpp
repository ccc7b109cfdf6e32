#include "tests/difftest/features.h"

namespace lobe::difftest {
namespace {

bool has(const std::string& s, const char* what) {
    return s.find(what) != std::string::npos;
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
        {"frexp on vectors", [](const std::string& s) { return has(s, "= frexp(vec"); }},
        {"arrays", [](const std::string& s) { return has(s, " arr"); }},
        {"array, run-time index", [](const std::string& s) { return has(s, "[(int("); }},
        {".length()", [](const std::string& s) { return has(s, ".length()"); }},
    };
    return all;
}

} // namespace lobe::difftest
