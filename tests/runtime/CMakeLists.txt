# Runtime unit tests (GoogleTest). Every test's ctest name starts with "runtime.".
include(GoogleTest)

function(lobe_runtime_test name)
  add_executable(${name} ${ARGN})
  target_compile_definitions(${name} PRIVATE LOBE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  gtest_discover_tests(${name} TEST_PREFIX "runtime." DISCOVERY_TIMEOUT 60)
endfunction()

if(TARGET lobe_raster)
  lobe_runtime_test(lobe_raster_tests
    raster_clip_test.cpp
    raster_coverage_test.cpp
    raster_interp_test.cpp
    raster_misc_test.cpp
    raster_snap_test.cpp)
  target_link_libraries(lobe_raster_tests PRIVATE lobe_raster)
endif()

if(TARGET lobe_scene)
  lobe_runtime_test(lobe_scene_tests
    camera_light_test.cpp
    mesh_test.cpp
    obj_test.cpp
    obj_readers_test.cpp
    scene_errors_test.cpp
    scene_parse_test.cpp)
  target_link_libraries(lobe_scene_tests PRIVATE lobe_scene)
endif()

if(TARGET lobe_image)
  lobe_runtime_test(lobe_image_tests image_test.cpp png_write_test.cpp)
  # png_write_test.cpp reads files with OIIO directly (the stored 8-bit values)
  target_link_libraries(lobe_image_tests PRIVATE lobe_image lobe_png PkgConfig::OIIO)
endif()
