#include "runtime/gl/shader_program.h"

#include "runtime/gl/context.h"
#include "runtime/gl/gl_api.h"

#include <EGL/egl.h>

#include <chrono>
#include <functional>
#include <utility>

namespace lobe::gl {
namespace {

std::string shader_log(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(length > 0 ? length : 0), '\0');
    if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n' || log.back() == ' ')) log.pop_back();
    return log;
}

std::string program_log(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(length > 0 ? length : 0), '\0');
    if (length > 0) glGetProgramInfoLog(program, length, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n' || log.back() == ' ')) log.pop_back();
    return log;
}

void append_section(std::string& log, const char* title, const std::string& text) {
    if (text.empty()) return;
    if (!log.empty()) log += "\n";
    log += title;
    log += ":\n";
    log += text;
}

// Attaches the two shaders, links, and returns the program name (0 on failure, with `log` filled).
GLuint link(GLuint vertex, GLuint fragment, std::string& log) {
    GLuint program = glCreateProgram();
    glAttachShader(program, vertex);
    glAttachShader(program, fragment);
    glLinkProgram(program);
    GLint linked = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    append_section(log, "link", program_log(program));
    glDetachShader(program, vertex);
    glDetachShader(program, fragment);
    if (!linked) {
        glDeleteProgram(program);
        if (log.empty()) log = "link: failed without a message";
        return 0;
    }
    return program;
}

double elapsed_ms(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

bool ShaderProgram::compiles(ShaderStage stage, std::string_view source, std::string* log) {
    std::string error;
    if (!Context::get(&error)) {
        if (log) *log = error;
        return false;
    }
    const GLuint shader =
        glCreateShader(stage == ShaderStage::Vertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER);
    const GLchar* text = source.data();
    const GLint length = GLint(source.size());
    glShaderSource(shader, 1, &text, &length);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (log) *log = shader_log(shader);
    glDeleteShader(shader);
    return ok == GL_TRUE;
}

// Compiles both stages with `load(shader, stage index)` (source text or SPIR-V), collects their logs
// and links them into `result`.
void ShaderProgram::build(ShaderProgram& result, const std::function<void(unsigned, int)>& load,
                          const char* silent_failure) {
    const auto start = std::chrono::steady_clock::now();
    bool compiled = true;
    GLuint shaders[2] = {glCreateShader(GL_VERTEX_SHADER), glCreateShader(GL_FRAGMENT_SHADER)};
    const char* titles[2] = {"vertex shader", "fragment shader"};
    for (int i = 0; i < 2; ++i) {
        load(shaders[i], i);
        GLint ok = GL_FALSE;
        glGetShaderiv(shaders[i], GL_COMPILE_STATUS, &ok);
        append_section(result.log_, titles[i], shader_log(shaders[i]));
        compiled = compiled && ok;
    }
    if (compiled)
        result.id_ = link(shaders[0], shaders[1], result.log_);
    else if (result.log_.empty())
        result.log_ = silent_failure;
    glDeleteShader(shaders[0]);
    glDeleteShader(shaders[1]);
    result.compile_link_ms_ = elapsed_ms(start);
}

ShaderProgram ShaderProgram::from_source(std::string_view vertex, std::string_view fragment) {
    ShaderProgram result;
    if (!Context::get(&result.log_)) return result;
    const std::string_view sources[2] = {vertex, fragment};
    build(
        result,
        [&](GLuint shader, int i) {
            const GLchar* text = sources[i].data();
            const GLint length = GLint(sources[i].size());
            glShaderSource(shader, 1, &text, &length);
            glCompileShader(shader);
        },
        "compile failed without a message");
    return result;
}

ShaderProgram ShaderProgram::from_spirv(std::span<const uint32_t> vertex,
                                        std::span<const uint32_t> fragment) {
    ShaderProgram result;
    result.spirv_ = true;
    if (!Context::get(&result.log_)) return result;
    // glSpecializeShader is GL 4.6 / ARB_gl_spirv: libOpenGL does not export it, so fetch it.
    static const auto specialize =
        reinterpret_cast<PFNGLSPECIALIZESHADERARBPROC>(eglGetProcAddress("glSpecializeShaderARB"));
    if (!specialize) {
        result.log_ = "GL_ARB_gl_spirv is not available";
        return result;
    }
    const std::span<const uint32_t> modules[2] = {vertex, fragment};
    build(
        result,
        [&](GLuint shader, int i) {
            glShaderBinary(1, &shader, GL_SHADER_BINARY_FORMAT_SPIR_V_ARB, modules[i].data(),
                           GLsizei(modules[i].size_bytes()));
            specialize(shader, "main", 0, nullptr, nullptr);
        },
        "SPIR-V specialization failed without a message");
    return result;
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept
    : id_(std::exchange(other.id_, 0)), log_(std::move(other.log_)), compile_link_ms_(other.compile_link_ms_),
      spirv_(other.spirv_), draws_(other.draws_) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
    if (this != &other) {
        if (id_) glDeleteProgram(id_);
        id_ = std::exchange(other.id_, 0);
        log_ = std::move(other.log_);
        compile_link_ms_ = other.compile_link_ms_;
        spirv_ = other.spirv_;
        draws_ = other.draws_;
    }
    return *this;
}

ShaderProgram::~ShaderProgram() {
    if (id_) glDeleteProgram(id_);
}

} // namespace lobe::gl
