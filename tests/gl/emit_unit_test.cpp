// Pieces of the emitter: float literals (exact through glslang and Mesa), helpers (each one valid in
// every target, emitted only when used), name mangling (reserved words, gl_, __), the validation report.
#include "lang/pipeline.h"
#include "lang/glsl/check.h"
#include "lang/glsl/emit.h"
#include "lang/glsl/helpers.h"
#include "lang/glsl/interface.h"
#include "lang/glsl/literal.h"
#include "lang/glsl/names.h"
#include "lang/glsl/reserved.h"
#include "lang/glsl/validate.h"
#include "runtime/gl/shader_program.h"
#include "tests/gl/emit_util.h"
#include "tests/gl/gl_test_util.h"

#include <gtest/gtest.h>

#include <cctype>

#include <limits>
#include <random>
#include <set>

namespace lobe::test {
namespace {

using glsl::Stage;
using glsl::Target;
constexpr Target kTargets[] = {Target::Glsl450, Target::Glsl330, Target::Essl300};

std::vector<float> literal_values() {
    std::vector<float> v = {0.0f,
                            -0.0f,
                            1.0f,
                            -1.0f,
                            0.1f,
                            1e-45f,
                            -1e-45f,
                            1e-40f,
                            1.17549435e-38f,
                            3.40282347e38f,
                            -3.40282347e38f,
                            0.99999994f,
                            16777217.0f,
                            1e30f,
                            123456.789f,
                            std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity()};
    std::mt19937 rng(7);
    while (v.size() < 1024) {
        const float x = std::bit_cast<float>(uint32_t(rng()));
        if (std::isfinite(x)) v.push_back(x);
    }
    return v;
}

TEST(GlEmitLiterals, FormatIsAFloatLiteralEveryTargetAccepts) {
    EXPECT_EQ(glsl::float_literal(1.0f), "1.0");
    EXPECT_EQ(glsl::float_literal(0.1f), "0.1");
    EXPECT_EQ(glsl::float_literal(-0.0f), "-0.0");
    EXPECT_EQ(glsl::float_literal(1e30f), "1e+30");
    EXPECT_EQ(glsl::float_literal(std::numeric_limits<float>::infinity()), "uintBitsToFloat(0x7F800000u)");
    EXPECT_EQ(glsl::float_literal(-std::numeric_limits<float>::infinity()), "uintBitsToFloat(0xFF800000u)");
    EXPECT_EQ(glsl::int_literal(std::numeric_limits<int32_t>::min()), "(-2147483647 - 1)");
    EXPECT_EQ(glsl::constant_text(Constant{Type::Vec3, {0.5, 0.5, 0.5, 0}}), "vec3(0.5)");
    EXPECT_EQ(glsl::constant_text(Constant{Type::Vec2, {0.5, -2.0, 0, 0}}), "vec2(0.5, -2.0)");
}

// Every literal reads back to the same bits in glslang (the constants of the SPIR-V module) and in
// Mesa (drawn: a plain copy keeps even denormals).
TEST(GlEmitLiterals, RoundTripExactlyThroughGlslangAndMesa) {
    ASSERT_TRUE(gl::test::require_context());
    const std::vector<float> values = literal_values();
    constexpr size_t kBatch = 256;
    for (size_t first = 0; first < values.size(); first += kBatch) {
        const size_t n = std::min(kBatch, values.size() - first);
        std::string list;
        for (size_t k = 0; k < n; ++k) list += (k ? ",\n    " : "") + glsl::float_literal(values[first + k]);
        for (Target t : {Target::Glsl450, Target::Essl300}) {
            const std::string fs = std::string(glsl::version_directive(t)) + "\n" +
                                   (t == Target::Essl300 ? "precision highp float;\n" : "") +
                                   "layout(location = 0) out vec4 o;\nvoid main() {\n"
                                   // a local: uintBitsToFloat(...) is no constant expression for glslang
                                   "    float k[" +
                                   std::to_string(n) + "] = float[" + std::to_string(n) + "](\n    " + list +
                                   ");\n    o = vec4(k[int(gl_FragCoord.x)], 0.0, 0.0, 1.0);\n}\n";
            const glsl::ShaderCheck check = glsl::check_shader(fs, Stage::Fragment, t, "k.frag");
            ASSERT_TRUE(check.ok) << check.report.substr(0, 2000);
            if (t == Target::Glsl450) {
                const glsl::SpirvResult spv = glsl::to_spirv(fs, Stage::Fragment, t, "k.frag");
                ASSERT_TRUE(spv.ok) << spv.log;
                std::set<uint32_t> constants; // operands of every OpConstant (opcode 43) with one value word
                for (size_t at = 5; at < spv.words.size();) {
                    const uint32_t count = spv.words[at] >> 16, opcode = spv.words[at] & 0xFFFF;
                    if (opcode == 43 && count == 4) constants.insert(spv.words[at + 3]);
                    at += count ? count : 1;
                }
                for (size_t k = 0; k < n; ++k)
                    EXPECT_TRUE(constants.count(std::bit_cast<uint32_t>(values[first + k])))
                        << glsl::float_literal(values[first + k])
                        << " is not a constant of the SPIR-V module";
            }
            const std::string vs =
                std::string(glsl::version_directive(t)) +
                "\nlayout(location = 0) in vec3 p;\nvoid main() { gl_Position = vec4(p, 1.0); }\n";
            const gl::ShaderProgram program = gl::ShaderProgram::from_source(vs, fs);
            ASSERT_TRUE(program.ok()) << program.log();
            const gl::Mesh mesh = gl::test::fullscreen_triangle();
            gl::DrawOptions o;
            o.width = int(n);
            o.height = 1;
            const gl::DrawResult r = gl::draw(program, {&mesh, 1}, {}, o);
            ASSERT_TRUE(r.ok) << r.error;
            for (size_t k = 0; k < n; ++k)
                EXPECT_TRUE(same_bits(r.rgb[3 * k], values[first + k]))
                    << glsl::float_literal(values[first + k]) << " came back as " << r.rgb[3 * k];
        }
    }
}

// Each helper at each width it exists in, alone: glslang and Mesa accept it in every target.
TEST(GlEmitHelpers, EveryHelperIsValidGlslInEveryTarget) {
    ASSERT_TRUE(gl::test::require_context());
    glsl::HelperSet all;
    for (std::string_view name : glsl::helper_names())
        for (int w = 1; w <= 4; ++w) all.use(name, w);
    const std::string defs = all.definitions();
    for (std::string_view name : glsl::helper_names()) EXPECT_NE(defs.find(name), std::string::npos) << name;
    for (Target t : kTargets) {
        const std::string fs =
            std::string(glsl::version_directive(t)) + "\n" +
            (t == Target::Essl300 ? "precision highp float;\nprecision highp int;\n" : "") +
            glsl::lighting_uniforms(t) + defs +
            "\nlayout(location = 0) out vec4 o;\nvoid main() {\n"
            "    o = vec4(lobe_pow(gl_FragCoord.xyz, gl_FragCoord.zyx), 1.0);\n}\n";
        const glsl::ShaderCheck c = glsl::check_shader(fs, Stage::Fragment, t, "helpers.frag");
        EXPECT_TRUE(c.ok) << c.report;
        std::string log;
        EXPECT_TRUE(gl::ShaderProgram::compiles(gl::ShaderStage::Fragment, fs, &log)) << log;
    }
}

glsl::LibraryShader library_of(const std::string& source, const std::string& name,
                               Target t = Target::Glsl450) {
    std::string error;
    const Module m = library_module(lower_material(source, name, &error), &error);
    EXPECT_TRUE(error.empty()) << error;
    return glsl::emit_library(m, {t, {}});
}

TEST(GlEmitHelpers, OnlyTheHelpersInUseAreEmitted) {
    const std::string lambert = library_of("", "lambert").text;
    EXPECT_EQ(lambert.find("lobe_pow"), std::string::npos);
    EXPECT_EQ(lambert.find("lobe_normalize"), std::string::npos);
    EXPECT_NE(lambert.find("vec3 lobe_div(vec3 a, vec3 b)"), std::string::npos) << lambert;
    const std::string blinn = library_of("", "blinn_phong").text;
    EXPECT_NE(blinn.find("float lobe_pow(float x, float y)"), std::string::npos);
    EXPECT_EQ(blinn.find("vec3 lobe_pow("), std::string::npos);
    EXPECT_EQ(blinn.find("lobe_sample_light"), std::string::npos);
    const std::string vec =
        library_of("material v { color surface() { return pow(P, N) + min(P.xy, N.xy).xxy; } }", "v").text;
    EXPECT_NE(vec.find("vec3 lobe_pow(vec3 a, vec3 b)"), std::string::npos) << vec;
    EXPECT_NE(vec.find("vec2 lobe_min(vec2 a, vec2 b)"), std::string::npos) << vec;
    // dependencies come first
    EXPECT_LT(vec.find("float lobe_pow("), vec.find("vec3 lobe_pow("));
}

// The fast policy hands the driver the built-ins whose helpers only fix the order of evaluation, and
// keeps every helper that defines a hard case.
TEST(GlEmitHelpers, TheFastPolicyUsesTheDriversBuiltInsWhereNoHardCaseIsAtStake) {
    const std::string src = "material v { color surface() { vec3 d = normalize(P - N); "
                            "return mix(N, P, 0.25) * dot(d, N) / length(P) + cross(P, N) + reflect(P, N) "
                            "+ pow(P, N); } }";
    std::string error;
    Module m = library_module(lower_material(src, "v", &error), &error);
    ASSERT_TRUE(error.empty()) << error;
    const std::string exact = glsl::emit_library(m, {Target::Glsl450, {}}).text;
    m.math = MathPolicy::Fast;
    const std::string fast = glsl::emit_library(m, {Target::Glsl450, {}}).text;
    // a call of the built-in itself in the material's function (not lobe_<op>, not in a comment)
    auto calls_builtin = [](const std::string& text, const std::string& op) {
        const std::string body =
            text.substr(text.rfind("vec3 v_surface(")); // the definition, after the helpers
        for (size_t at = body.find(op + "("); at != std::string::npos; at = body.find(op + "(", at + 1))
            if (at == 0 || !(std::isalnum(static_cast<unsigned char>(body[at - 1])) || body[at - 1] == '_'))
                return true;
        return false;
    };
    for (const char* op : {"dot", "length", "mix", "cross", "reflect"}) {
        EXPECT_NE(exact.find("lobe_" + std::string(op) + "("), std::string::npos) << op;
        EXPECT_FALSE(calls_builtin(exact, op)) << op << "\n" << exact;
        EXPECT_TRUE(calls_builtin(fast, op)) << op << "\n" << fast;
    }
    // hard cases stay lobe's: normalize(0) = 0, division by 0, pow's edge cases
    for (const char* helper : {"lobe_normalize(", "lobe_div(", "lobe_pow("}) {
        EXPECT_NE(exact.find(helper), std::string::npos) << helper;
        EXPECT_NE(fast.find(helper), std::string::npos) << helper;
    }
    EXPECT_NE(fast, exact);
}

// Parameters and locals named like GLSL keywords, reserved words, built-ins, gl_ and __ names.
constexpr const char* kReservedNames = R"(
material input {
    param color texture = color(0.5);
    param float sample = 2.0;
    param float output = 0.25;
    param float filter = 1.0;
    param float packed = 0.5;
    param int common = 2;
    param float gl_FragColor = 1.0;
    param float a__b = 3.0;
    param float brdf = 1.0;
    param float lobe_pow = 2.0;
    param float u_ambient = 1.0;
    color brdf(vec3 L, vec3 V, vec3 N) {
        float precise = dot(N, L) * sample;
        float row_major = output * precise + float(common);
        vec3 shared = texture * filter;
        float gl_Position = packed + a__b;
        float t1 = gl_FragColor + brdf + lobe_pow + u_ambient;
        for (int uint = 0; uint < 3; uint++) {
            if (row_major > t1) break;
            row_major += 1.0;
        }
        return shared * row_major + color(gl_Position) + color(t1);
    }
}
)";

TEST(GlEmitNames, ReservedNamesAreMangled) {
    ASSERT_TRUE(gl::test::require_context());
    std::string error;
    const Module lowered = lower_material(kReservedNames, "input", &error);
    ASSERT_TRUE(error.empty()) << error;
    for (Target t : kTargets) {
        SCOPED_TRACE(std::string(glsl::target_name(t)));
        const glsl::LibraryShader lib = glsl::emit_library(library_module(lowered, &error), {t, {}});
        EXPECT_EQ(lib.entry, "input_brdf");
        std::set<std::string> unique(lib.param_uniforms.begin(), lib.param_uniforms.end());
        EXPECT_EQ(unique.size(), lib.param_uniforms.size());
        for (const std::string& u : lib.param_uniforms) {
            EXPECT_FALSE(glsl::is_reserved_identifier(u, t)) << u;
            EXPECT_EQ(u.find("__"), std::string::npos) << u;
            EXPECT_FALSE(u.starts_with("gl_")) << u;
            EXPECT_NE(u, "input_brdf");
            EXPECT_FALSE(glsl::is_helper(u)) << u;
        }
        EXPECT_NE(std::find(lib.param_uniforms.begin(), lib.param_uniforms.end(), "input_texture"),
                  lib.param_uniforms.end());
        const std::string src = lib.text + lib.validation_main;
        const glsl::ShaderCheck c = glsl::check_shader(src, Stage::Fragment, t, "input.glsl");
        EXPECT_TRUE(c.ok) << c.report;
        std::string log;
        EXPECT_TRUE(gl::ShaderProgram::compiles(gl::ShaderStage::Fragment, src, &log)) << log << src;
        EXPECT_EQ(log.find("__"), std::string::npos) << log; // no "identifier containing __" warning
        const glsl::ProgramShaders p =
            glsl::emit_program(program_module(lowered, {true, true, 4}, &error), {t, {}});
        EXPECT_TRUE(glsl::check_shader(p.fragment, Stage::Fragment, t, "input.frag").ok);
        const gl::ShaderProgram program = gl::ShaderProgram::from_source(p.vertex, p.fragment);
        EXPECT_TRUE(program.ok()) << program.log();
    }
}

TEST(GlEmitNames, NameTableAvoidsReservedAndTakenNames) {
    glsl::NameTable names(Target::Glsl450);
    EXPECT_EQ(names.unique("input"), "input1");
    EXPECT_EQ(names.unique("gl_x"), "xgl_x");
    EXPECT_EQ(names.unique("a__b"), "a_b");
    EXPECT_EQ(names.unique("a_b"), "a_b1");
    EXPECT_EQ(names.unique("x$"), "x_");
    EXPECT_EQ(names.unique("x$"), "x_1");
    EXPECT_EQ(names.unique("9lives"), "n9lives");
    EXPECT_FALSE(names.claim("a_b"));
    EXPECT_EQ(glsl::NameTable(Target::Glsl330).unique("sample"), "sample");
    EXPECT_EQ(glsl::NameTable(Target::Essl300).unique("sample"), "sample1");
}

TEST(GlEmitCheck, ARejectionReportsTheLogAndTheNumberedSource) {
    const std::string bad =
        "#version 450 core\nlayout(location = 0) out vec4 o;\nvoid main() { o = vec4(y); }\n";
    const glsl::ShaderCheck c = glsl::check_shader(bad, Stage::Fragment, Target::Glsl450, "m.frag");
    EXPECT_FALSE(c.ok);
    EXPECT_NE(c.report.find("ERROR: m.frag:3: 'y' : undeclared identifier"), std::string::npos) << c.report;
    EXPECT_NE(c.report.find("   3 | void main() { o = vec4(y); }"), std::string::npos) << c.report;
    EXPECT_TRUE(
        glsl::check_shader("#version 450 core\nvoid main() {}\n", Stage::Fragment, Target::Glsl450, "ok.frag")
            .ok);
}

} // namespace
} // namespace lobe::test
