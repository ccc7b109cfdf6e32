include(GoogleTest)
add_executable(render_tests render_analytic_test.cpp render_features_test.cpp specialize_test.cpp examples_test.cpp
               numerics_report_test.cpp brdf_files_test.cpp matrix_example_test.cpp)
target_link_libraries(render_tests PRIVATE lobe_render lobe_image GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE LOBE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(render_tests TEST_PREFIX "render." DISCOVERY_TIMEOUT 60)
