# The CPU renderer and the emitted GLSL on llvmpipe draw the same pictures (OSL's idiff thresholds).
include(GoogleTest)
add_executable(render_gl_tests cpu_vs_gl_test.cpp)
target_link_libraries(render_gl_tests PRIVATE lobe_render_gl lobe_image GTest::gtest_main)
target_compile_definitions(render_gl_tests PRIVATE LOBE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(render_gl_tests TEST_PREFIX "cpu_vs_gl." DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
