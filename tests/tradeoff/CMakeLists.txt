# Tradeoff report unit tests (GoogleTest). Every test's ctest name starts with "tradeoff.".
include(GoogleTest)

if(TARGET lobe_tradeoff)
  add_executable(lobe_tradeoff_tests
    fit_test.cpp
    metrics_test.cpp
    pareto_test.cpp
    plot_test.cpp
    reading_test.cpp
    report_test.cpp
    ssim_test.cpp)
  target_link_libraries(lobe_tradeoff_tests PRIVATE lobe_tradeoff lobe_image GTest::gtest_main PkgConfig::OIIO)
  gtest_discover_tests(lobe_tradeoff_tests TEST_PREFIX "tradeoff." DISCOVERY_TIMEOUT 60)
endif()
if(TARGET lobe_tradeoff_sweep)
  add_executable(lobe_tradeoff_sweep_tests sweep_test.cpp)
  target_link_libraries(lobe_tradeoff_sweep_tests PRIVATE lobe_tradeoff_sweep lobe_image GTest::gtest_main)
  gtest_discover_tests(lobe_tradeoff_sweep_tests TEST_PREFIX "tradeoff." DISCOVERY_TIMEOUT 60)
endif()
