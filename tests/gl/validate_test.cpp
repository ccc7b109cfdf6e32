// lobe::glsl::validate: per-target glslang settings, version checks, ES-only rules, log format.
#include "lang/glsl/validate.h"

#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

namespace lobe::glsl {
namespace {

// A body that is valid GLSL in every target once the right header is in front of it.
constexpr const char* kFragmentBody = R"(
uniform vec3 albedo;
in vec3 v_normal;
out vec4 frag_color;
void main() {
    float d = max(dot(normalize(v_normal), vec3(0.0, 0.0, 1.0)), 0.0);
    frag_color = vec4(albedo * d, 1.0);
}
)";

constexpr const char* kVertexBody = R"(
in vec3 position;
in vec3 normal;
uniform mat4 mvp;
out vec3 v_normal;
void main() {
    v_normal = normal;
    gl_Position = mvp * vec4(position, 1.0);
}
)";

std::string with_header(Target target, std::string_view body, bool precision = true) {
    std::string source(version_directive(target));
    source += "\n";
    if (target == Target::Essl300 && precision) source += "precision highp float;\n";
    source += body;
    return source;
}

constexpr Target kTargets[] = {Target::Glsl450, Target::Glsl330, Target::Essl300};

TEST(GlValidate, ValidShadersPassInEveryTarget) {
    for (Target target : kTargets) {
        SCOPED_TRACE(std::string(target_name(target)));
        Validation fs = validate(with_header(target, kFragmentBody), Stage::Fragment, target, "ok.frag");
        EXPECT_TRUE(fs.ok) << fs.log;
        Validation vs = validate(with_header(target, kVertexBody), Stage::Vertex, target, "ok.vert");
        EXPECT_TRUE(vs.ok) << vs.log;
    }
}

TEST(GlValidate, ErrorNamesFileAndLine) {
    for (Target target : kTargets) {
        SCOPED_TRACE(std::string(target_name(target)));
        // Line 1 #version, line 2 precision (ES only), so the bad line is 4 or 5.
        std::string source = with_header(target, "out vec4 c;\nvoid main() {\n    c = vec4(missing);\n}\n");
        const int bad_line = target == Target::Essl300 ? 5 : 4;
        Validation result = validate(source, Stage::Fragment, target, "bad.frag");
        EXPECT_FALSE(result.ok);
        EXPECT_NE(result.log.find("ERROR: bad.frag:" + std::to_string(bad_line) + ": 'missing' : undeclared"),
                  std::string::npos)
            << result.log;
    }
}

TEST(GlValidate, LogHasNoTrailingSpaces) {
    Validation result =
        validate("#version 450 core\nvoid main() { x = 1; }\n", Stage::Fragment, Target::Glsl450, "t.frag");
    ASSERT_FALSE(result.ok);
    ASSERT_FALSE(result.log.empty());
    EXPECT_NE(result.log.back(), '\n');
    size_t start = 0;
    while (start < result.log.size()) {
        size_t end = result.log.find('\n', start);
        if (end == std::string::npos) end = result.log.size();
        if (end > start) {
            EXPECT_NE(result.log[end - 1], ' ') << result.log.substr(start, end - start);
        }
        start = end + 1;
    }
}

TEST(GlValidate, VersionLineMustMatchTarget) {
    // No #version at all: glslang would default to 110; reported as a mismatch.
    Validation none =
        validate("out vec4 c;\nvoid main() { c = vec4(1.0); }\n", Stage::Fragment, Target::Glsl450, "a.frag");
    EXPECT_FALSE(none.ok);
    EXPECT_NE(none.log.find("#version 450 core"), std::string::npos) << none.log;

    std::string body = "out vec4 c;\nvoid main() { c = vec4(1.0); }\n";
    EXPECT_FALSE(validate("#version 330 core\n" + body, Stage::Fragment, Target::Glsl450, "b.frag").ok);
    EXPECT_FALSE(validate("#version 450 core\n" + body, Stage::Fragment, Target::Glsl330, "c.frag").ok);
    EXPECT_FALSE(validate("#version 450 compatibility\n" + body, Stage::Fragment, Target::Glsl450, "d").ok);
    EXPECT_FALSE(validate("#version 300 es\nprecision highp float;\n" + body, Stage::Fragment,
                          Target::Glsl330, "e.frag")
                     .ok);
    EXPECT_TRUE(validate("#version 450\n" + body, Stage::Fragment, Target::Glsl450, "f.frag").ok);
}

TEST(GlValidate, MissingMainFailsAtLink) {
    Validation result = validate("#version 450 core\nfloat f() { return 1.0; }\n", Stage::Fragment,
                                 Target::Glsl450, "m.frag");
    EXPECT_FALSE(result.ok);
    EXPECT_NE(result.log.find("entry point"), std::string::npos) << result.log;
}

// Rules that only OpenGL ES enforces: each snippet passes on desktop and fails in essl300.
struct EsRule {
    const char* what;
    const char* body;
    bool precision; // emit "precision highp float;"
};

TEST(GlValidate, EsOnlyRulesFailOnlyInEssl300) {
    const EsRule rules[] = {
        {"missing default float precision", "out vec4 c;\nvoid main() { c = vec4(1.0); }\n", false},
        {"implicit int to float", "out vec4 c;\nvoid main() { float x = 1; c = vec4(x); }\n", true},
        {"int argument to a float built-in", "out vec4 c;\nvoid main() { c = vec4(sqrt(4)); }\n", true},
        {"uniform initializer", "uniform float k = 2.0;\nout vec4 c;\nvoid main() { c = vec4(k); }\n", true},
        {"redefining a built-in function",
         "float dot(vec3 a, vec3 b) { return 0.0; }\nout vec4 c;\nvoid main() { c = vec4(dot(vec3(1), "
         "vec3(1))); }\n",
         true},
        {"global named like a built-in",
         "float texture = 1.0;\nout vec4 c;\nvoid main() { c = vec4(texture); }\n", true},
        {"int times float", "out vec4 c;\nvoid main() { float x = 2 * 1.5; c = vec4(x); }\n", true},
    };
    for (const EsRule& rule : rules) {
        SCOPED_TRACE(rule.what);
        for (Target desktop : {Target::Glsl450, Target::Glsl330}) {
            Validation ok = validate(with_header(desktop, rule.body), Stage::Fragment, desktop, "r.frag");
            EXPECT_TRUE(ok.ok) << target_name(desktop) << ": " << ok.log;
        }
        Validation es = validate(with_header(Target::Essl300, rule.body, rule.precision), Stage::Fragment,
                                 Target::Essl300, "r.frag");
        EXPECT_FALSE(es.ok);
        EXPECT_NE(es.log.find("ERROR: r.frag:"), std::string::npos) << es.log;
    }
}

TEST(GlValidate, DesktopIsCheckedForwardCompatible) {
    // Deprecated features are errors, not warnings, as in a forward-compatible core context.
    const char* varying = "varying vec3 n;\nout vec4 c;\nvoid main() { c = vec4(n, 1.0); }\n";
    Validation v330 = validate(with_header(Target::Glsl330, varying), Stage::Fragment, Target::Glsl330, "fc");
    EXPECT_FALSE(v330.ok);
    EXPECT_NE(v330.log.find("deprecated"), std::string::npos) << v330.log;
    const char* frag_color = "void main() { gl_FragColor = vec4(1.0); }\n";
    EXPECT_FALSE(
        validate(with_header(Target::Glsl450, frag_color), Stage::Fragment, Target::Glsl450, "fc").ok);
}

TEST(GlValidate, PlainUniformsAndStd140BlocksPassGlsl450) {
    const char* block = R"(#version 450 core
layout(std140, binding = 0) uniform Material {
    vec3 albedo;
    float roughness;
};
uniform float plain;
layout(location = 0) out vec4 c;
void main() { c = vec4(albedo * roughness * plain, 1.0); }
)";
    Validation result = validate(block, Stage::Fragment, Target::Glsl450, "b.frag");
    EXPECT_TRUE(result.ok) << result.log;
    // layout(binding) on a block needs 420: glsl330 must reject it.
    std::string as330 =
        "#version 330 core" + std::string(block).substr(std::string_view("#version 450 core").size());
    EXPECT_FALSE(validate(as330, Stage::Fragment, Target::Glsl330, "b.frag").ok);
}

TEST(GlValidate, WarningsDoNotFail) {
    // "__" is reserved for the implementation: glslang warns but accepts.
    Validation result =
        validate("#version 450 core\nout vec4 c;\nvoid main() { float a__b = 1.0; c = vec4(a__b); }\n",
                 Stage::Fragment, Target::Glsl450, "w.frag");
    EXPECT_TRUE(result.ok) << result.log;
    EXPECT_NE(result.log.find("WARNING"), std::string::npos) << result.log;
}

TEST(GlValidate, ConcurrentValidationAgrees) {
    const std::string good = with_header(Target::Glsl450, kFragmentBody);
    const std::string bad = "#version 450 core\nvoid main() { y = 1.0; }\n";
    std::vector<int> results(8, -1);
    std::vector<std::thread> threads;
    for (int i = 0; i < 8; ++i)
        threads.emplace_back([&, i] {
            bool all = true;
            for (int k = 0; k < 5; ++k) {
                all = all && validate(good, Stage::Fragment, Target::Glsl450, "g").ok;
                all = all && !validate(bad, Stage::Fragment, Target::Glsl450, "b").ok;
            }
            results[i] = all ? 1 : 0;
        });
    for (std::thread& t : threads) t.join();
    for (int r : results) EXPECT_EQ(r, 1);
}

} // namespace
} // namespace lobe::glsl
