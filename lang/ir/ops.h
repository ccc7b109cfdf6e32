// IR op enumeration and the per-op facts from ir/ops.def.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace lobe {

enum class Op : uint8_t {
#define OP(name, text, arity, rule, flags) name,
#include "lang/ir/ops.def"
};

enum class TypeRule : uint8_t {
    SameF,
    SameN,
    SameI,
    Cmp,
    Eq,
    Logic,
    Select,
    Dot,
    Length,
    Cross,
    Refract,
    Ldexp,
    Pred,
    Reduce,
    Special
};

enum OpFlags : uint32_t { PURE = 1, CW = 2, COMM = 4, TERM = 8, REGIONS = 16 };

struct OpInfo {
    std::string_view text;
    int arity; // -1: variadic
    TypeRule rule;
    uint32_t flags;
};

const OpInfo& op_info(Op op);
inline std::string_view op_name(Op op) {
    return op_info(op).text;
}
inline bool op_is_pure(Op op) {
    return op_info(op).flags & PURE;
}
std::optional<Op> op_from_name(std::string_view text);
constexpr int kOpCount = 0
#define OP(name, text, arity, rule, flags) +1
#include "lang/ir/ops.def"
    ;

enum class GlobalId : uint8_t {
#define GLOBAL(id, name, type, surface_only, doc) id,
#include "lang/globals.def"
};
enum class LightFieldId : uint8_t {
#define LIGHT_FIELD(id, name, type, doc) id,
#include "lang/globals.def"
};

// Swizzle codes: bits 0-2 = component count (1-4), then 2 bits per selected component.
// Insert uses the same code to name the components it replaces.
inline int swizzle_count(int code) {
    return code & 7;
}
inline int swizzle_comp(int code, int k) {
    return (code >> (3 + 2 * k)) & 3;
}
inline int make_swizzle(const int* comps, int n) {
    int code = n;
    for (int k = 0; k < n; ++k) code |= comps[k] << (3 + 2 * k);
    return code;
}
std::string swizzle_text(int code); // "xzy"

} // namespace lobe
