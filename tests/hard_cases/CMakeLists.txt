# The hard-case suite (docs/hard_cases.md): every case file of cases/ on every back end.
include(GoogleTest)
add_executable(hard_case_tests hard_case_test.cpp hard_case_load.cpp hard_case_run.cpp hard_case_doc.cpp
               numerics_cross_test.cpp)
target_link_libraries(hard_case_tests PRIVATE lobe_render_gl lobe_image GTest::gtest)
target_include_directories(hard_case_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(hard_case_tests PRIVATE LOBE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(hard_case_tests TEST_PREFIX "hard_case." DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
