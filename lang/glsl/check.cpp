#include "lang/glsl/check.h"

#include "lang/glsl/validate.h"

#include <cstdio>

namespace lobe::glsl {

std::string with_line_numbers(std::string_view source) {
    std::string out;
    int line = 1;
    for (size_t at = 0; at < source.size(); ++line) {
        size_t end = source.find('\n', at);
        if (end == std::string_view::npos) end = source.size();
        char num[16];
        std::snprintf(num, sizeof num, "%4d | ", line);
        out += num;
        out.append(source.substr(at, end - at));
        out += "\n";
        at = end + 1;
    }
    return out;
}

ShaderCheck check_shader(std::string_view source, Stage stage, Target target, std::string_view file_name) {
    const Validation v = validate(source, stage, target, file_name);
    ShaderCheck c;
    c.ok = v.ok;
    if (!v.ok)
        c.report = "glslang rejected the " + std::string(stage_name(stage)) + " shader " +
                   std::string(file_name) + " (" + std::string(target_name(target)) + "):\n" + v.log + "\n" +
                   with_line_numbers(source);
    return c;
}

} // namespace lobe::glsl
