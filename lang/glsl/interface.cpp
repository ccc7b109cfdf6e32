#include "lang/glsl/interface.h"

#include <algorithm>

namespace lobe::glsl {
namespace {

struct Member {
    std::string_view type, name;
    bool per_light; // an array of kMaxLights
    std::string_view comment;
};

constexpr Member kLighting[] = {
    {"vec3", "u_ambient", false, "sum of the scene's ambient lights"},
    {"vec3", "u_environment", false, "radiance of the uniform environment light, 0 if none"},
    {"int", "u_light_count", false, "directional, point and spot lights (more than 16 are ignored)"},
    {"int", "u_light_kind", true, "0 directional, 1 point, 2 spot"},
    {"int", "u_light_inverse_square", true, "point and spot: 1 = attenuation 1 / d^2"},
    {"float", "u_light_cos_outer", true, "spot: cosine of the outer cone angle (no light beyond)"},
    {"float", "u_light_cos_inner", true, "spot: cosine of the inner cone angle (full light inside)"},
    {"vec3", "u_light_position", true, "point and spot"},
    {"vec3", "u_light_direction", true, "unit; the way the light travels (directional, spot)"},
    {"vec3", "u_light_radiance", true, "colour x intensity"},
};
constexpr Member kView[] = {
    {"mat4", "u_view_proj", false, "world -> clip space (projection * view)"},
    {"vec3", "u_eye", false, "camera position (perspective)"},
    {"int", "u_ortho", false, "1: orthographic camera, V = u_view_dir everywhere"},
    {"vec3", "u_view_dir", false, "unit vector toward the camera (orthographic)"},
};

template <size_t N>
std::string declare(Target target, std::string_view block, int binding, const Member (&members)[N]) {
    std::string out;
    const bool in_block = target == Target::Glsl450;
    if (in_block)
        out += "layout(std140, binding = " + std::to_string(binding) + ") uniform " + std::string(block) +
               " {\n";
    for (const Member& m : members) {
        std::string line = (in_block ? "    " : "uniform ") + std::string(m.type) + " " + std::string(m.name);
        if (m.per_light) line += "[" + std::to_string(kMaxLights) + "]";
        line += ";";
        line.resize(std::max<size_t>(line.size() + 1, 40), ' ');
        out += line + "// " + std::string(m.comment) + "\n";
    }
    if (in_block) out += "};\n";
    return out;
}

} // namespace

std::string lighting_uniforms(Target target) {
    return declare(target, "LobeLighting", kLightingBinding, kLighting);
}

std::string view_uniforms(Target target) {
    return declare(target, "LobeView", kViewBinding, kView);
}

const std::vector<std::string_view>& interface_names() {
    static const std::vector<std::string_view> names = [] {
        std::vector<std::string_view> out;
        for (const Member& m : kLighting) out.push_back(m.name);
        for (const Member& m : kView) out.push_back(m.name);
        for (std::string_view n : {"LobeLighting", "LobeView", "a_position", "a_normal", "a_uv", "a_tangent",
                                   "v_position", "v_normal", "v_uv", "v_tangent", "v_color", "o_color",
                                   "main", "lobe_li", "lobe_light", "lobe_check_color"})
            out.push_back(n);
        return out;
    }();
    return names;
}

} // namespace lobe::glsl
