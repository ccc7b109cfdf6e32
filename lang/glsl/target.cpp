#include "lang/glsl/target.h"

namespace lobe::glsl {

std::string_view target_name(Target target) {
    switch (target) {
    case Target::Glsl450: return "glsl450";
    case Target::Glsl330: return "glsl330";
    case Target::Essl300: return "essl300";
    }
    return "?";
}

std::optional<Target> parse_target(std::string_view name) {
    for (Target t : {Target::Glsl450, Target::Glsl330, Target::Essl300})
        if (target_name(t) == name) return t;
    return std::nullopt;
}

std::string_view version_directive(Target target) {
    switch (target) {
    case Target::Glsl450: return "#version 450 core";
    case Target::Glsl330: return "#version 330 core";
    case Target::Essl300: return "#version 300 es";
    }
    return "";
}

std::string_view stage_name(Stage stage) {
    return stage == Stage::Vertex ? "vertex" : "fragment";
}

} // namespace lobe::glsl
