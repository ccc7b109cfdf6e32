// lobe::glsl::to_spirv / validate_spirv, cross-checked with the spirv-val tool from spirv-tools.
#include "lang/glsl/spirv_check.h"
#include "lang/glsl/validate.h"
#include "tests/gl/spirv_words.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace lobe::glsl {
namespace {

constexpr const char* kFragment = R"(#version 450 core
layout(std140, binding = 0) uniform Material {
    vec3 albedo;
    float shininess;
    vec3 light_dir[3];
};
layout(location = 0) in vec3 v_normal;
layout(location = 0) out vec4 frag_color;
void main() {
    vec3 n = normalize(v_normal);
    float sum = 0.0;
    for (int i = 0; i < 3; ++i) sum += pow(max(dot(n, light_dir[i]), 0.0), shininess);
    frag_color = vec4(albedo * sum, 1.0);
}
)";

constexpr const char* kVertex = R"(#version 450 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(std140, binding = 1) uniform Camera { mat4 mvp; };
layout(location = 0) out vec3 v_normal;
void main() {
    v_normal = normal;
    gl_Position = mvp * vec4(position, 1.0);
}
)";

// Runs the spirv-val executable on `words`; returns its exit status (0 = valid) and its output in `output`.
int run_spirv_val(const std::vector<uint32_t>& words, std::string* output) {
    const std::string tool = LOBE_SPIRV_VAL;
    if (tool.empty() || !std::filesystem::exists(tool)) {
        ADD_FAILURE() << "spirv-val not found at configure time (install spirv-tools)";
        return -1;
    }
    const auto path =
        std::filesystem::temp_directory_path() / ("lobe_spirv_test_" + std::to_string(::getpid()) + ".spv");
    {
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(words.data()), std::streamsize(words.size() * 4));
    }
    const std::string command = tool + " --target-env opengl4.5 " + path.string() + " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return -1;
    char buffer[512];
    while (size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) output->append(buffer, n);
    const int status = ::pclose(pipe);
    std::filesystem::remove(path);
    return status;
}

TEST(GlSpirv, FragmentAndVertexProduceValidModules) {
    for (auto [source, stage] : {std::pair{kFragment, Stage::Fragment}, std::pair{kVertex, Stage::Vertex}}) {
        SCOPED_TRACE(std::string(stage_name(stage)));
        SpirvResult result = to_spirv(source, stage, Target::Glsl450, "m.glsl");
        ASSERT_TRUE(result.ok) << result.log;
        ASSERT_GT(result.words.size(), 5u);
        EXPECT_EQ(result.words[0], 0x07230203u); // magic
        EXPECT_EQ(result.words[1], 0x00010000u); // SPIR-V 1.0
        EXPECT_TRUE(validate_spirv(result.words).ok);
        std::string output;
        EXPECT_EQ(run_spirv_val(result.words, &output), 0) << output;
        const std::string text = disassemble_spirv(result.words);
        EXPECT_NE(text.find(stage == Stage::Fragment ? "OpEntryPoint Fragment" : "OpEntryPoint Vertex"),
                  std::string::npos)
            << text;
    }
}

TEST(GlSpirv, CorruptModuleFailsBothValidators) {
    SpirvResult result = to_spirv(kFragment, Stage::Fragment, Target::Glsl450, "m.frag");
    ASSERT_TRUE(result.ok) << result.log;
    std::vector<uint32_t> broken = result.words;
    broken.resize(broken.size() - 3); // cut the last instructions (OpReturn / OpFunctionEnd)
    Validation check = validate_spirv(broken);
    EXPECT_FALSE(check.ok);
    EXPECT_FALSE(check.log.empty());
    std::string output;
    EXPECT_NE(run_spirv_val(broken, &output), 0);
    EXPECT_NE(output.find("error"), std::string::npos) << output;
}

TEST(GlSpirv, OnlyGlsl450IsAccepted) {
    for (Target target : {Target::Glsl330, Target::Essl300}) {
        SpirvResult result = to_spirv(kFragment, Stage::Fragment, target, "m.frag");
        EXPECT_FALSE(result.ok);
        EXPECT_TRUE(result.words.empty());
        EXPECT_NE(result.log.find("glsl450"), std::string::npos) << result.log;
    }
}

TEST(GlSpirv, GlSpirvRulesNeedLocations) {
    // Fine for plain validation, but ARB_gl_spirv needs explicit locations.
    const char* plain_uniform = "#version 450 core\nuniform float k;\nlayout(location = 0) out vec4 c;\n"
                                "void main() { c = vec4(k); }\n";
    EXPECT_TRUE(validate(plain_uniform, Stage::Fragment, Target::Glsl450, "p.frag").ok);
    SpirvResult a = to_spirv(plain_uniform, Stage::Fragment, Target::Glsl450, "p.frag");
    EXPECT_FALSE(a.ok);
    EXPECT_NE(a.log.find("p.frag:2:"), std::string::npos) << a.log;
    EXPECT_NE(a.log.find("location"), std::string::npos) << a.log;

    const char* located = "#version 450 core\nlayout(location = 3) uniform float k;\n"
                          "layout(location = 0) out vec4 c;\nvoid main() { c = vec4(k); }\n";
    EXPECT_TRUE(to_spirv(located, Stage::Fragment, Target::Glsl450, "l.frag").ok);

    const char* unlocated_out = "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
    SpirvResult b = to_spirv(unlocated_out, Stage::Fragment, Target::Glsl450, "o.frag");
    EXPECT_FALSE(b.ok);
    EXPECT_NE(b.log.find("o.frag:2:"), std::string::npos) << b.log;
}

TEST(GlSpirv, FloatLiteralsPrintedWith9DigitsRoundTrip) {
    // The emitter prints floats with %.9g; glslang must turn each literal back into the same bits.
    std::string list;
    std::vector<uint32_t> want;
    uint32_t state = 12345u;
    for (int i = 0; i < 500; ++i) {
        state = state * 1664525u + 1013904223u;
        uint32_t bits = state & 0x7fffffffu;
        if ((bits & 0x7f800000u) == 0x7f800000u) continue; // no inf/NaN literals in GLSL
        char text[32];
        std::snprintf(text, sizeof text, "%.9g", test::bits_to_float(bits));
        std::string literal = text;
        if (literal.find_first_of(".e") == std::string::npos) literal += ".0";
        list += (list.empty() ? "" : ", ") + literal;
        want.push_back(bits);
    }
    const std::string source = "#version 450 core\nlayout(location = 0) out float o;\n"
                               "layout(location = 0) uniform int i;\nconst float k[] = float[](" +
                               list + ");\nvoid main() { o = k[i]; }\n";
    SpirvResult result = to_spirv(source, Stage::Fragment, Target::Glsl450, "lit.frag");
    ASSERT_TRUE(result.ok) << result.log;
    const std::vector<uint32_t> got = test::summarize(result.words).float_constants;
    for (uint32_t bits : want)
        EXPECT_NE(std::find(got.begin(), got.end(), bits), got.end()) << test::bits_to_float(bits);
}

} // namespace
} // namespace lobe::glsl
