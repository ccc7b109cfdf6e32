// The closed set of value types. `color` is an alias of vec3 (documented in docs/language.md):
// colours are linear RGB triples and every vec3 operation applies to them.
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

namespace lobe {

// Mat2..Mat4 (square, column-major) exist in sema only: lowering turns a matrix into its column
// vectors (lang/lower_matrix.h), so the IR and every back end see vec2..vec4 values.
enum class Type : uint8_t { Void, Bool, Int, Float, Vec2, Vec3, Vec4, Error, Mat2, Mat3, Mat4 };

inline int width(Type t) {
    switch (t) {
    case Type::Bool:
    case Type::Int:
    case Type::Float: return 1;
    case Type::Vec2: return 2;
    case Type::Vec3: return 3;
    case Type::Vec4: return 4;
    default: return 0;
    }
}
inline bool is_float_based(Type t) {
    return t == Type::Float || t == Type::Vec2 || t == Type::Vec3 || t == Type::Vec4;
}
inline bool is_vector(Type t) {
    return t == Type::Vec2 || t == Type::Vec3 || t == Type::Vec4;
}
inline bool is_scalar(Type t) {
    return t == Type::Bool || t == Type::Int || t == Type::Float;
}
inline bool is_numeric(Type t) {
    return t == Type::Int || is_float_based(t);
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
    case Type::Mat2: return "mat2";
    case Type::Mat3: return "mat3";
    case Type::Mat4: return "mat4";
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
    if (s == "mat2") return Type::Mat2;
    if (s == "mat3") return Type::Mat3;
    if (s == "mat4") return Type::Mat4;
    return std::nullopt;
}

} // namespace lobe
