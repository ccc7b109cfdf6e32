// Context: the headless llvmpipe context, created once per test process.
#include "runtime/gl/context.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace lobe::gl {
namespace {

TEST(GlContext, ReportsLlvmpipeAndGl45Core) {
    std::string error;
    Context* context = Context::get(&error);
    ASSERT_NE(context, nullptr) << error;
    EXPECT_TRUE(error.empty());
    EXPECT_NE(context->renderer().find("llvmpipe"), std::string::npos) << context->renderer();
    EXPECT_EQ(context->version().rfind("4.5 (Core Profile)", 0), 0u) << context->version();
    EXPECT_EQ(context->glsl_version().rfind("4.50", 0), 0u) << context->glsl_version();
    EXPECT_GT(context->creation_ms(), 0.0);
    EXPECT_TRUE(context->has_extension("GL_ARB_gl_spirv"));
    EXPECT_FALSE(context->has_extension("GL_LOBE_no_such_extension"));
    std::printf("[ info ] %s, %s, via %s, created in %.1f ms\n", context->renderer().c_str(),
                context->version().c_str(), std::string(context->platform()).c_str(), context->creation_ms());
}

TEST(GlContext, IsCreatedOnce) {
    Context* first = Context::get();
    Context* second = Context::get();
    ASSERT_NE(first, nullptr);
    EXPECT_EQ(first, second);
}

TEST(GlContext, DisablesMesaShaderCache) {
    ASSERT_NE(Context::get(), nullptr);
    const char* value = std::getenv("MESA_SHADER_CACHE_DISABLE");
    ASSERT_NE(value, nullptr);
    EXPECT_NE(*value, '\0');
}

} // namespace
} // namespace lobe::gl
