// The closed set of value types. `color` is an alias of vec3 (documented in docs/language.md):
// colours are linear RGB triples and every vec3 operation applies to them. bvecN and ivecN (GLSL's
// boolean and integer vectors) come after Error so that the older types keep their numbers.
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

namespace lobe {

// Mat2..Mat4 (square, column-major) exist in sema only: lowering turns a matrix into its column
// vectors (lang/lower_matrix.h), so the IR and every back end see vec2..vec4 values.
enum class Type : uint8_t {
    Void,
    Bool,
    Int,
    Float,
    Vec2,
    Vec3,
    Vec4,
    Error,
    BVec2,
    BVec3,
    BVec4,
    IVec2,
    IVec3,
    IVec4,
    Mat2,
    Mat3,
    Mat4,
    Struct // a user struct (lang/sema_struct.cpp): the declaration is beside the type (`strct`)
};

inline int width(Type t) {
    switch (t) {
    case Type::Bool:
    case Type::Int:
    case Type::Float: return 1;
    case Type::Vec2:
    case Type::BVec2:
    case Type::IVec2: return 2;
    case Type::Vec3:
    case Type::BVec3:
    case Type::IVec3: return 3;
    case Type::Vec4:
    case Type::BVec4:
    case Type::IVec4: return 4;
    default: return 0;
    }
}
inline bool is_float_based(Type t) {
    return t == Type::Float || t == Type::Vec2 || t == Type::Vec3 || t == Type::Vec4;
}
inline bool is_bool_based(Type t) { // bool, bvec2..4
    return t == Type::Bool || t == Type::BVec2 || t == Type::BVec3 || t == Type::BVec4;
}
inline bool is_int_based(Type t) { // int, ivec2..4
    return t == Type::Int || t == Type::IVec2 || t == Type::IVec3 || t == Type::IVec4;
}
// The component type: bool, int or float (Error for void and error).
inline Type scalar_of(Type t) {
    return is_bool_based(t)    ? Type::Bool
           : is_int_based(t)   ? Type::Int
           : is_float_based(t) ? Type::Float
                               : Type::Error;
}
// The type of n components of scalar type s (n = 1: s itself).
inline Type vector_of(Type s, int n) {
    static constexpr Type kB[] = {Type::Bool, Type::BVec2, Type::BVec3, Type::BVec4};
    static constexpr Type kI[] = {Type::Int, Type::IVec2, Type::IVec3, Type::IVec4};
    static constexpr Type kF[] = {Type::Float, Type::Vec2, Type::Vec3, Type::Vec4};
    if (n < 1 || n > 4) return Type::Error;
    return s == Type::Bool    ? kB[n - 1]
           : s == Type::Int   ? kI[n - 1]
           : s == Type::Float ? kF[n - 1]
                              : Type::Error;
}
// Any vector: vecN, bvecN or ivecN (is_vector below is the float vectors only).
inline bool is_any_vector(Type t) {
    return width(t) > 1;
}
inline bool is_vector(Type t) {
    return t == Type::Vec2 || t == Type::Vec3 || t == Type::Vec4;
}
inline bool is_scalar(Type t) {
    return t == Type::Bool || t == Type::Int || t == Type::Float;
}
inline bool is_numeric(Type t) {
    return is_int_based(t) || is_float_based(t);
}
inline bool is_matrix(Type t) {
    return t == Type::Mat2 || t == Type::Mat3 || t == Type::Mat4;
}
// A matN's N (its columns, and each column's components); 0 for other types.
inline int mat_dim(Type t) {
    return t == Type::Mat2 ? 2 : t == Type::Mat3 ? 3 : t == Type::Mat4 ? 4 : 0;
}
inline Type mat_type(int n) {
    return n == 2 ? Type::Mat2 : n == 3 ? Type::Mat3 : n == 4 ? Type::Mat4 : Type::Error;
}
inline Type vec_type(int n) {
    switch (n) {
    case 1: return Type::Float;
    case 2: return Type::Vec2;
    case 3: return Type::Vec3;
    case 4: return Type::Vec4;
    default: return Type::Error;
    }
}
inline std::string_view type_name(Type t) {
    switch (t) {
    case Type::Void: return "void";
    case Type::Bool: return "bool";
    case Type::Int: return "int";
    case Type::Float: return "float";
    case Type::Vec2: return "vec2";
    case Type::Vec3: return "vec3";
    case Type::Vec4: return "vec4";
    case Type::Error: return "<error>";
    case Type::BVec2: return "bvec2";
    case Type::BVec3: return "bvec3";
    case Type::BVec4: return "bvec4";
    case Type::IVec2: return "ivec2";
    case Type::IVec3: return "ivec3";
    case Type::IVec4: return "ivec4";
    case Type::Mat2: return "mat2";
    case Type::Mat3: return "mat3";
    case Type::Mat4: return "mat4";
    case Type::Struct: return "struct";
    }
    return "?";
}
// Accepts the spelling in source: "color" names vec3.
inline std::optional<Type> parse_type_name(std::string_view s) {
    if (s == "void") return Type::Void;
    if (s == "bool") return Type::Bool;
    if (s == "int") return Type::Int;
    if (s == "float") return Type::Float;
    if (s == "vec2") return Type::Vec2;
    if (s == "vec3" || s == "color") return Type::Vec3;
    if (s == "vec4") return Type::Vec4;
    if (s == "bvec2") return Type::BVec2;
    if (s == "bvec3") return Type::BVec3;
    if (s == "bvec4") return Type::BVec4;
    if (s == "ivec2") return Type::IVec2;
    if (s == "ivec3") return Type::IVec3;
    if (s == "ivec4") return Type::IVec4;
    if (s == "mat2") return Type::Mat2;
    if (s == "mat3") return Type::Mat3;
    if (s == "mat4") return Type::Mat4;
    return std::nullopt;
}

} // namespace lobe
