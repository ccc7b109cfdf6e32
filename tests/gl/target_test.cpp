#include "lang/glsl/target.h"

#include <gtest/gtest.h>

namespace lobe::glsl {
namespace {

TEST(GlTarget, NamesRoundTrip) {
    for (Target target : {Target::Glsl450, Target::Glsl330, Target::Essl300})
        EXPECT_EQ(parse_target(target_name(target)), target);
    EXPECT_EQ(target_name(Target::Glsl450), "glsl450");
    EXPECT_EQ(target_name(Target::Glsl330), "glsl330");
    EXPECT_EQ(target_name(Target::Essl300), "essl300");
    EXPECT_FALSE(parse_target("glsl460").has_value());
    EXPECT_FALSE(parse_target("GLSL450").has_value());
    EXPECT_FALSE(parse_target("").has_value());
}

TEST(GlTarget, VersionDirectives) {
    EXPECT_EQ(version_directive(Target::Glsl450), "#version 450 core");
    EXPECT_EQ(version_directive(Target::Glsl330), "#version 330 core");
    EXPECT_EQ(version_directive(Target::Essl300), "#version 300 es");
}

} // namespace
} // namespace lobe::glsl
