// A linked vertex + fragment program on the llvmpipe context.
#pragma once

#include <cstdint>
#include <span>
#include <functional>
#include <string>
#include <string_view>

namespace lobe::gl {

enum class ShaderStage { Vertex, Fragment };

class ShaderProgram {
  public:
    // Compiles one shader with the driver's compiler, without linking (≈ 1 ms); the driver's messages go to
    // *log if given. For checking that emitted GLSL is accepted by Mesa as well as by glslang.
    static bool compiles(ShaderStage stage, std::string_view source, std::string* log = nullptr);

    // Compiles and links GLSL source with the driver's own compiler (Mesa's, not glslang). On failure
    // ok() is false and log() holds the driver's messages, each stage's prefixed with "vertex shader:" /
    // "fragment shader:" / "link:". Needs Context::get() to succeed; its error is the log otherwise.
    static ShaderProgram from_source(std::string_view vertex, std::string_view fragment);

    // Loads SPIR-V modules (ARB_gl_spirv, entry point "main"), e.g. from lobe::glsl::to_spirv. The driver
    // keeps no names for SPIR-V programs: pass uniforms as UniformBuffer bytes to draw().
    static ShaderProgram from_spirv(std::span<const uint32_t> vertex, std::span<const uint32_t> fragment);

    ShaderProgram() = default;
    ShaderProgram(ShaderProgram&& other) noexcept;
    ShaderProgram& operator=(ShaderProgram&& other) noexcept;
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;
    ~ShaderProgram();

    bool ok() const { return id_ != 0; }
    const std::string& log() const { return log_; } // may hold warnings when ok()
    double compile_link_ms() const { return compile_link_ms_; }
    bool is_spirv() const { return spirv_; }
    uint32_t id() const { return id_; } // the GL program name

    // Draws done with this program so far; llvmpipe JIT-compiles at the first one (see DrawTimes).
    int draw_count() const { return draws_; }
    void count_draw() const { ++draws_; } // called by draw()

  private:
    static void build(ShaderProgram& result, const std::function<void(unsigned, int)>& load,
                      const char* silent_failure);
    uint32_t id_ = 0;
    std::string log_;
    double compile_link_ms_ = 0.0;
    bool spirv_ = false;
    mutable int draws_ = 0;
};

} // namespace lobe::gl
