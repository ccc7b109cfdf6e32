// lobe::glsl::is_reserved_identifier / reserved_words, checked against glslang itself.
#include "lang/glsl/reserved.h"
#include "lang/glsl/validate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

namespace lobe::glsl {
namespace {

constexpr Target kTargets[] = {Target::Glsl450, Target::Glsl330, Target::Essl300};

// `name` used as a local variable, a global and a function, in a fragment shader.
std::string as_local(Target target, std::string_view name) {
    std::string n(name);
    return std::string(version_directive(target)) + "\n" +
           (target == Target::Essl300 ? "precision highp float;\n" : "") +
           "out vec4 o;\nvoid main() { float " + n + " = 1.0; o = vec4(" + n + "); }\n";
}

bool accepted(Target target, std::string_view name) {
    return validate(as_local(target, name), Stage::Fragment, target, "id.frag").ok;
}

// Listed only because Mesa rejects them (see mesa_glsl_test.cpp); glslang accepts them in these targets.
bool mesa_only(std::string_view word, Target target) {
    if (word == "packed") return true;
    if (word == "row_major") return target != Target::Essl300;
    if (word.starts_with("dmat")) return target == Target::Glsl330;
    const bool ms_image = word.find("image2DMS") != std::string_view::npos ||
                          word.find("imageCubeArray") != std::string_view::npos;
    return ms_image && target != Target::Glsl450;
}

TEST(GlReserved, ListMatchesGlslangExceptMesaOnlyWords) {
    std::set<std::string_view> all;
    for (Target target : kTargets)
        for (std::string_view word : reserved_words(target)) all.insert(word);
    ASSERT_GT(all.size(), 200u);
    for (Target target : kTargets) {
        SCOPED_TRACE(std::string(target_name(target)));
        const std::vector<std::string_view> words = reserved_words(target);
        EXPECT_TRUE(std::is_sorted(words.begin(), words.end()));
        EXPECT_EQ(std::adjacent_find(words.begin(), words.end()), words.end());
        for (std::string_view word : all) {
            const bool listed = std::binary_search(words.begin(), words.end(), word);
            EXPECT_EQ(is_reserved_identifier(word, target), listed) << word;
            EXPECT_EQ(accepted(target, word), !listed || mesa_only(word, target)) << word;
        }
    }
}

TEST(GlReserved, TheWordsTheLeadAskedAbout) {
    struct Row {
        const char* word;
        bool glsl450, glsl330, essl300; // true = reserved
    };
    const Row rows[] = {
        {"input", true, true, true},      {"output", true, true, true},     {"sample", true, false, true},
        {"packed", true, true, true},     {"texture", false, false, false}, {"filter", true, true, true},
        {"buffer", true, false, false},   {"precise", true, false, false},  {"resource", true, false, true},
        {"common", true, true, true},     {"patch", true, false, true},     {"smooth", true, true, true},
        {"row_major", true, true, false}, {"shared", true, true, true},     {"color", false, false, false},
    };
    for (const Row& row : rows) {
        SCOPED_TRACE(row.word);
        EXPECT_EQ(is_reserved_identifier(row.word, Target::Glsl450), row.glsl450);
        EXPECT_EQ(is_reserved_identifier(row.word, Target::Glsl330), row.glsl330);
        EXPECT_EQ(is_reserved_identifier(row.word, Target::Essl300), row.essl300);
    }
}

TEST(GlReserved, ImplementationPrefixes) {
    for (Target target : kTargets) {
        SCOPED_TRACE(std::string(target_name(target)));
        EXPECT_TRUE(is_reserved_identifier("gl_thing", target));
        EXPECT_FALSE(accepted(target, "gl_thing"));
        EXPECT_TRUE(is_reserved_identifier("a__b", target));
        EXPECT_TRUE(is_reserved_identifier("__x", target));
        // glslang only warns about "__"; Mesa is checked in the runtime tests.
        Validation v = validate(as_local(target, "a__b"), Stage::Fragment, target, "u.frag");
        EXPECT_TRUE(v.ok) << v.log;
        EXPECT_NE(v.log.find("WARNING"), std::string::npos) << v.log;
    }
}

TEST(GlReserved, OrdinaryNamesAreFree) {
    const char* names[] = {"color",  "light",     "albedo",       "texture", "normalize", "dot",
                           "demote", "float16_t", "location",     "std140",  "x_",        "_x",
                           "lights", "sampler",   "subpassInput", "main_"};
    for (Target target : kTargets)
        for (const char* name : names) {
            SCOPED_TRACE(std::string(target_name(target)) + " " + name);
            EXPECT_FALSE(is_reserved_identifier(name, target));
            EXPECT_TRUE(accepted(target, name));
        }
}

TEST(GlReserved, BuiltinFunctionNamesOnlyWorkAsLocalsInEssl300) {
    const std::string es = "#version 300 es\nprecision highp float;\nout vec4 o;\n";
    EXPECT_TRUE(accepted(Target::Essl300, "normalize"));
    EXPECT_FALSE(validate(es + "float normalize = 1.0;\nvoid main() { o = vec4(normalize); }\n",
                          Stage::Fragment, Target::Essl300, "b.frag")
                     .ok);
    EXPECT_FALSE(
        validate(es + "float normalize(float x) { return x; }\nvoid main() { o = vec4(normalize(1.0)); }\n",
                 Stage::Fragment, Target::Essl300, "b.frag")
            .ok);
    const std::string desktop = "#version 450 core\nout vec4 o;\n";
    EXPECT_TRUE(
        validate(desktop +
                     "float normalize(float x) { return x; }\nvoid main() { o = vec4(normalize(1.0)); }\n",
                 Stage::Fragment, Target::Glsl450, "b.frag")
            .ok);
    // Same parameters as a built-in but another return type: rejected on desktop too.
    EXPECT_FALSE(
        validate(desktop + "float isnan(float x) { return x; }\nvoid main() { o = vec4(isnan(1.0)); }\n",
                 Stage::Fragment, Target::Glsl450, "b.frag")
            .ok);
}

} // namespace
} // namespace lobe::glsl
