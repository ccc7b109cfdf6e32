// Without a usable EGL vendor (ctest points GLVND at a vendor file that does not exist), everything fails
// cleanly with the same message instead of crashing. Runs in its own process: the context is per process.
#include "runtime/gl/context.h"
#include "runtime/gl/draw.h"

#include <gtest/gtest.h>

namespace lobe::gl {
namespace {

TEST(GlUnavailable, ContextProgramAndDrawReportTheReason) {
    std::string error;
    EXPECT_EQ(Context::get(&error), nullptr);
    EXPECT_EQ(error.rfind("lobe gl: ", 0), 0u) << error;
    EXPECT_NE(error.find("EGL"), std::string::npos) << error;

    std::string again;
    EXPECT_EQ(Context::get(&again), nullptr);
    EXPECT_EQ(again, error); // the failure is remembered, not retried

    ShaderProgram program = ShaderProgram::from_source("#version 450 core\nvoid main() {}\n",
                                                       "#version 450 core\nvoid main() {}\n");
    EXPECT_FALSE(program.ok());
    EXPECT_EQ(program.log(), error);

    std::string log;
    EXPECT_FALSE(ShaderProgram::compiles(ShaderStage::Vertex, "#version 450 core\nvoid main() {}\n", &log));
    EXPECT_EQ(log, error);

    DrawOptions options;
    options.width = options.height = 4;
    DrawResult result = draw(program, {}, {}, options);
    EXPECT_FALSE(result.ok);
    EXPECT_EQ(result.error, error);
}

} // namespace
} // namespace lobe::gl
