#include "lang/glsl/reserved.h"

#include <algorithm>
#include <span>

namespace lobe::glsl {
namespace {

// Each list holds the words that glslang 12 or Mesa 22.3 (llvmpipe) rejects as a local variable name in the
// named targets; the compiler that rejects is noted where only one does. Checked by reserved_test.cpp
// (glslang) and mesa_glsl_test.cpp (both).

// Rejected by every target. glslang accepts "packed" everywhere, and "dmat*" in glsl330 and the
// "*image2DMS*" / "*imageCubeArray" types outside glsl450, but Mesa rejects them.
constexpr std::string_view kAll[] = {
    "active",
    "asm",
    "attribute",
    "bool",
    "break",
    "bvec2",
    "bvec3",
    "bvec4",
    "case",
    "cast",
    "centroid",
    "class",
    "common",
    "const",
    "continue",
    "default",
    "discard",
    "dmat2",
    "dmat2x2",
    "dmat2x3",
    "dmat2x4",
    "dmat3",
    "dmat3x2",
    "dmat3x3",
    "dmat3x4",
    "dmat4",
    "dmat4x2",
    "dmat4x3",
    "dmat4x4",
    "do",
    "double",
    "dvec2",
    "dvec3",
    "dvec4",
    "else",
    "enum",
    "extern",
    "external",
    "false",
    "filter",
    "fixed",
    "flat",
    "float",
    "for",
    "fvec2",
    "fvec3",
    "fvec4",
    "goto",
    "half",
    "highp",
    "hvec2",
    "hvec3",
    "hvec4",
    "if",
    "iimage1D",
    "iimage1DArray",
    "iimage2D",
    "iimage2DArray",
    "iimage2DMS",
    "iimage2DMSArray",
    "iimage2DRect",
    "iimage3D",
    "iimageBuffer",
    "iimageCube",
    "iimageCubeArray",
    "image1D",
    "image1DArray",
    "image2D",
    "image2DArray",
    "image2DMS",
    "image2DMSArray",
    "image2DRect",
    "image3D",
    "imageBuffer",
    "imageCube",
    "imageCubeArray",
    "in",
    "inline",
    "inout",
    "input",
    "int",
    "interface",
    "invariant",
    "isampler1D",
    "isampler1DArray",
    "isampler2D",
    "isampler2DArray",
    "isampler2DMS",
    "isampler2DMSArray",
    "isampler2DRect",
    "isampler3D",
    "isamplerBuffer",
    "isamplerCube",
    "isamplerCubeArray",
    "ivec2",
    "ivec3",
    "ivec4",
    "layout",
    "long",
    "lowp",
    "mat2",
    "mat2x2",
    "mat2x3",
    "mat2x4",
    "mat3",
    "mat3x2",
    "mat3x3",
    "mat3x4",
    "mat4",
    "mat4x2",
    "mat4x3",
    "mat4x4",
    "mediump",
    "namespace",
    "noinline",
    "noperspective",
    "out",
    "output",
    "packed",
    "partition",
    "precision",
    "public",
    "return",
    "sampler1D",
    "sampler1DArray",
    "sampler1DArrayShadow",
    "sampler1DShadow",
    "sampler2D",
    "sampler2DArray",
    "sampler2DArrayShadow",
    "sampler2DMS",
    "sampler2DMSArray",
    "sampler2DRect",
    "sampler2DRectShadow",
    "sampler2DShadow",
    "sampler3D",
    "sampler3DRect",
    "samplerBuffer",
    "samplerCube",
    "samplerCubeArray",
    "samplerCubeArrayShadow",
    "samplerCubeShadow",
    "shared",
    "short",
    "sizeof",
    "smooth",
    "static",
    "struct",
    "superp",
    "switch",
    "template",
    "this",
    "true",
    "typedef",
    "uimage1D",
    "uimage1DArray",
    "uimage2D",
    "uimage2DArray",
    "uimage2DMS",
    "uimage2DMSArray",
    "uimage2DRect",
    "uimage3D",
    "uimageBuffer",
    "uimageCube",
    "uimageCubeArray",
    "uint",
    "uniform",
    "union",
    "unsigned",
    "usampler1D",
    "usampler1DArray",
    "usampler2D",
    "usampler2DArray",
    "usampler2DMS",
    "usampler2DMSArray",
    "usampler2DRect",
    "usampler3D",
    "usamplerBuffer",
    "usamplerCube",
    "usamplerCubeArray",
    "using",
    "uvec2",
    "uvec3",
    "uvec4",
    "varying",
    "vec2",
    "vec3",
    "vec4",
    "void",
    "volatile",
    "while",
};

// Rejected by glsl450 and glsl330: Mesa reserves "row_major" on desktop (glslang and essl300 accept it).
constexpr std::string_view kDesktop[] = {
    "row_major",
};

// Rejected by glsl450 and essl300 (glslang; glsl330 accepts them with a "future keyword" warning). Mesa
// accepts the "*coherent" and "nonprivate" words everywhere.
constexpr std::string_view kNot330[] = {
    "atomic_uint",         "coherent",         "devicecoherent", "nonprivate",        "patch",
    "queuefamilycoherent", "readonly",         "resource",       "restrict",          "sample",
    "shadercallcoherent",  "subgroupcoherent", "subroutine",     "workgroupcoherent", "writeonly",
};

// Rejected by glsl450 only (glslang; Mesa accepts "pervertexEXT" and "pervertexNV").
constexpr std::string_view k450Only[] = {
    "buffer",
    "pervertexEXT",
    "pervertexNV",
    "precise",
};

bool contains(std::span<const std::string_view> words, std::string_view name) {
    return std::find(words.begin(), words.end(), name) != words.end();
}

} // namespace

bool is_reserved_identifier(std::string_view name, Target target) {
    if (name.starts_with("gl_") || name.find("__") != std::string_view::npos) return true;
    if (contains(kAll, name)) return true;
    if (target != Target::Essl300 && contains(kDesktop, name)) return true;
    if (target != Target::Glsl330 && contains(kNot330, name)) return true;
    return target == Target::Glsl450 && contains(k450Only, name);
}

std::vector<std::string_view> reserved_words(Target target) {
    std::vector<std::string_view> words(std::begin(kAll), std::end(kAll));
    if (target != Target::Essl300) words.insert(words.end(), std::begin(kDesktop), std::end(kDesktop));
    if (target != Target::Glsl330) words.insert(words.end(), std::begin(kNot330), std::end(kNot330));
    if (target == Target::Glsl450) words.insert(words.end(), std::begin(k450Only), std::end(k450Only));
    std::sort(words.begin(), words.end());
    return words;
}

} // namespace lobe::glsl
