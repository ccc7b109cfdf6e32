# lang/: front end, IR, passes. Never includes anything from runtime/.
file(GLOB LOBE_LANG_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/ir/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/preprocess/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/passes/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp)
add_library(lobe_lang STATIC ${LOBE_LANG_SOURCES})
target_include_directories(lobe_lang PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lobe_lang PUBLIC glm::glm PRIVATE PkgConfig::SLEEF)
target_compile_features(lobe_lang PUBLIC cxx_std_20)
# The fast policy's AVX2 SLEEF calls (run only where the CPU has AVX2 and FMA: ir/fast_math.cpp).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/ir/fast_math_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")

# GLSL back end (emitter + in-process glslang validation) in its own library.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/glsl/CMakeLists.txt AND NOT "lang/glsl" IN_LIST LOBE_SKIP_DIRS)
  add_subdirectory(glsl)
endif()

# The random-material generator and its inputs (difftest and `lobe testgen`).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/testgen/CMakeLists.txt AND NOT "lang/testgen" IN_LIST LOBE_SKIP_DIRS)
  add_subdirectory(testgen)
endif()
