#include "lang/glsl/validate.h"

#include "lang/glsl/glslang_process.h"
#include "lang/glsl/spirv_check.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <string>

namespace lobe::glsl {
namespace {

struct Dialect {
    int version;
    EProfile profile;
};

Dialect dialect(Target target) {
    switch (target) {
    case Target::Glsl450: return {450, ECoreProfile};
    case Target::Glsl330: return {330, ECoreProfile};
    case Target::Essl300: return {300, EEsProfile};
    }
    return {0, ENoProfile};
}

EShLanguage language(Stage stage) {
    return stage == Stage::Vertex ? EShLangVertex : EShLangFragment;
}

// Appends `text` with trailing whitespace removed from every line.
void append_trimmed(std::string& out, std::string_view text) {
    while (!text.empty()) {
        size_t end = text.find('\n');
        std::string_view line = text.substr(0, end);
        while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r'))
            line.remove_suffix(1);
        out.append(line);
        out.push_back('\n');
        if (end == std::string_view::npos) break;
        text.remove_prefix(end + 1);
    }
}

std::string finish_log(std::string log) {
    while (!log.empty() && (log.back() == '\n' || log.back() == ' ')) log.pop_back();
    return log;
}

// How a shader is compiled: plain OpenGL validation, or the ARB_gl_spirv dialect for SPIR-V output.
enum class Mode { Validate, Spirv };

// Parses and links one stage into `program`; `shader` must outlive `program`. Returns false with the
// log in `log` on any error, including a #version line that does not match `target`.
bool compile(glslang::TShader& shader, glslang::TProgram& program, std::string_view source, Stage stage,
             Target target, std::string_view file_name, Mode mode, std::string& log) {
    ensure_glslang_initialized();
    const char* text = source.data();
    const int length = static_cast<int>(source.size());
    const std::string name(file_name);
    const char* names[] = {name.c_str()};
    shader.setStringsWithLengthsAndNames(&text, &length, names, 1);

    const EShLanguage lang = language(stage);
    EShMessages messages = EShMsgDefault;
    if (mode == Mode::Spirv) {
        shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientOpenGL, 100);
        shader.setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
        shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
        messages = EShMsgSpvRules;
    } else {
        shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientNone, 0);
        shader.setEnvClient(glslang::EShClientNone, glslang::EShTargetClientVersion(0));
        shader.setEnvTarget(glslang::EShTargetNone, glslang::EShTargetLanguageVersion(0));
    }
    // Default version 110 (the spec's default without #version) so that a missing #version line shows up
    // as a version mismatch below. Desktop targets are checked forward-compatible: deprecated features are
    // rejected, as a macOS-style forward-compatible core context would.
    const Dialect want = dialect(target);
    const bool forward_compatible = want.profile != EEsProfile;
    const bool parsed =
        shader.parse(GetDefaultResources(), 110, ENoProfile, false, forward_compatible, messages);
    // The version is known even when parsing failed; a wrong one is the likelier root cause, so say it first.
    const glslang::TIntermediate& ir = *shader.getIntermediate();
    const bool right_version = ir.getVersion() == want.version && ir.getProfile() == want.profile;
    if (!right_version)
        log += "ERROR: " + name + ": target " + std::string(target_name(target)) + " needs '" +
               std::string(version_directive(target)) + "' as the first line\n";
    append_trimmed(log, shader.getInfoLog());
    append_trimmed(log, shader.getInfoDebugLog());
    if (!parsed || !right_version) return false;

    program.addShader(&shader);
    const bool linked = program.link(messages);
    append_trimmed(log, program.getInfoLog());
    append_trimmed(log, program.getInfoDebugLog());
    return linked;
}

} // namespace

Validation validate(std::string_view source, Stage stage, Target target, std::string_view file_name) {
    glslang::TShader shader(language(stage));
    glslang::TProgram program;
    Validation result;
    result.ok = compile(shader, program, source, stage, target, file_name, Mode::Validate, result.log);
    result.log = finish_log(std::move(result.log));
    return result;
}

SpirvResult to_spirv(std::string_view source, Stage stage, Target target, std::string_view file_name) {
    SpirvResult result;
    if (target != Target::Glsl450) {
        result.log = "ERROR: SPIR-V output needs target glsl450, not " + std::string(target_name(target));
        return result;
    }
    glslang::TShader shader(language(stage));
    glslang::TProgram program;
    std::string log;
    if (!compile(shader, program, source, stage, target, file_name, Mode::Spirv, log)) {
        result.log = finish_log(std::move(log));
        return result;
    }

    glslang::SpvOptions options;
    options.disableOptimizer = true; // keep the module a direct image of the GLSL; drivers optimise anyway
    spv::SpvBuildLogger logger;
    std::vector<unsigned int> words;
    glslang::GlslangToSpv(*program.getIntermediate(language(stage)), words, &logger, &options);
    append_trimmed(log, logger.getAllMessages());

    const Validation check = validate_spirv(words);
    if (!check.ok) {
        log += "ERROR: generated SPIR-V does not validate:\n" + check.log + "\n";
    } else {
        result.ok = true;
        result.words.assign(words.begin(), words.end());
    }
    result.log = finish_log(std::move(log));
    return result;
}

} // namespace lobe::glsl
