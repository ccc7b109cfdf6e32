#include "lang/ir/ops.h"

#include <array>

namespace lobe {

static constexpr std::array<OpInfo, kOpCount> kOps = {{
#define OP(name, text, arity, rule, flags) {text, arity, TypeRule::rule, flags},
#include "lang/ir/ops.def"
}};

const OpInfo& op_info(Op op) {
    return kOps[static_cast<size_t>(op)];
}

std::optional<Op> op_from_name(std::string_view text) {
    for (size_t i = 0; i < kOps.size(); ++i)
        if (kOps[i].text == text) return static_cast<Op>(i);
    return std::nullopt;
}

std::string swizzle_text(int code) {
    std::string s;
    for (int k = 0; k < swizzle_count(code); ++k) s += "xyzw"[swizzle_comp(code, k)];
    return s;
}

} // namespace lobe
