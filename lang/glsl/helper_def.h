// The shape of one lobe_* helper function's definition: shared by helpers.cpp (the op table and most
// helpers) and helpers_hyperbolic_rounding.cpp (the helpers of the hyperbolic, rounding, fma, ldexp and
// classification builtins), which together make the one helper table.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace lobe::glsl {

enum class HelperShape {
    Componentwise, // `text` defines the float version; vecN versions apply it per component
    PerWidth,      // `generate(width)` defines the version for float (1) .. vec4 (4)
    Fixed,         // `text` is the whole definition (int helpers, lights, tangent frame)
};

struct Dep {
    std::string_view name;
    int width; // 0: the width of the user
};

struct HelperDef {
    std::string_view name;
    HelperShape shape;
    int arity;
    std::string_view text;
    std::string (*generate)(int width);
    std::vector<Dep> deps;
};

// The helpers of helpers_hyperbolic_rounding.cpp, appended to helpers.cpp's table.
std::vector<HelperDef> hyperbolic_rounding_helpers();

} // namespace lobe::glsl
