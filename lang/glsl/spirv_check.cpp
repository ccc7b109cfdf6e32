#include "lang/glsl/spirv_check.h"

#include <spirv-tools/libspirv.hpp>

#include <string>

namespace lobe::glsl {

Validation validate_spirv(std::span<const uint32_t> words) {
    Validation result;
    spvtools::SpirvTools tools(SPV_ENV_OPENGL_4_5);
    tools.SetMessageConsumer(
        [&](spv_message_level_t, const char*, const spv_position_t& position, const char* message) {
            result.log += "word " + std::to_string(position.index) + ": " + message + "\n";
        });
    result.ok = tools.Validate(words.data(), words.size());
    while (!result.log.empty() && result.log.back() == '\n') result.log.pop_back();
    return result;
}

std::string disassemble_spirv(std::span<const uint32_t> words) {
    spvtools::SpirvTools tools(SPV_ENV_OPENGL_4_5);
    std::string text;
    if (!tools.Disassemble(words.data(), words.size(), &text,
                           SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT))
        return {};
    return text;
}

} // namespace lobe::glsl
