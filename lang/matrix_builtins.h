// The matrix builtins of lang/matrix_builtins.def, as a table sema checks calls against.
#pragma once
#include <string_view>

namespace lobe {

enum class MatBuiltin {
#define MAT_BUILTIN(id, name, arity, result, operands, doc) id,
#include "lang/matrix_builtins.def"
};

struct MatBuiltinInfo {
    MatBuiltin id;
    std::string_view name;
    int arity;
    char result;   // 'M' the operands' matrix type, 'F' float
    char operands; // 'M' one matrix type for all, 'C' one vector type for all
    std::string_view doc;
};

inline constexpr MatBuiltinInfo kMatBuiltins[] = {
#define MAT_BUILTIN(id, name, arity, result, operands, doc)                                                  \
    {MatBuiltin::id, name, arity, #result[0], #operands[0], doc},
#include "lang/matrix_builtins.def"
};

inline const MatBuiltinInfo* find_matrix_builtin(std::string_view name) {
    for (const auto& b : kMatBuiltins)
        if (b.name == name) return &b;
    return nullptr;
}

} // namespace lobe
