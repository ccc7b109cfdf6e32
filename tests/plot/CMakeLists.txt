# lobe plot (docs/plots.md): the plotted numbers against oracles and the drawing (GoogleTest, cairo
# linked directly), and the command line (a shell script over the lobe executable, its plot module).
# Every test's ctest name starts with "plot.".
include(GoogleTest)

if(TARGET lobe_plot_data)
  add_executable(lobe_plot_tests plot_data_test.cpp)
  target_link_libraries(lobe_plot_tests PRIVATE lobe_plot_data lobe_plot_api lobe_plot_cairo lobe_image lobe_stdlib
    GTest::gtest_main)
  gtest_discover_tests(lobe_plot_tests TEST_PREFIX "plot." DISCOVERY_TIMEOUT 60)
endif()
if(TARGET lobe)
  add_test(NAME plot.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot_cli_test.sh $<TARGET_FILE:lobe> ${PROJECT_SOURCE_DIR})
endif()
