# Unit tests of the front end, IR, semantics and passes (GoogleTest).
include(GoogleTest)
file(GLOB LOBE_LANG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(lang_tests ${LOBE_LANG_TEST_SOURCES})
target_link_libraries(lang_tests PRIVATE lobe_lang lobe_stdlib GTest::gtest_main)
target_compile_definitions(lang_tests PRIVATE LOBE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(lang_tests TEST_PREFIX "lang." DISCOVERY_TIMEOUT 60)
