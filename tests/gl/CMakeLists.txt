# GLSL-side tests. Each executable is one ctest (not one per gtest case) so that a process pays glslang's
# initialisation and the llvmpipe context once.
find_program(LOBE_SPIRV_VAL_EXE spirv-val)  # from spirv-tools; spirv_test.cpp fails if it is missing

add_executable(gl_glsl_tests
    target_test.cpp
    validate_test.cpp
    reserved_test.cpp
    spirv_test.cpp
    folding_test.cpp
)
target_link_libraries(gl_glsl_tests PRIVATE lobe_glsl GTest::gtest_main)
target_compile_definitions(gl_glsl_tests PRIVATE LOBE_SPIRV_VAL="${LOBE_SPIRV_VAL_EXE}")
add_test(NAME gl.glsl COMMAND gl_glsl_tests)

add_executable(gl_runtime_tests
    resolve_test.cpp
    context_test.cpp
    draw_test.cpp
    uniforms_test.cpp
    spirv_draw_test.cpp
    mesa_glsl_test.cpp
    timing_test.cpp
)
target_link_libraries(gl_runtime_tests PRIVATE lobe_gl lobe_glsl lobe_raster GTest::gtest_main)
add_test(NAME gl.runtime COMMAND gl_runtime_tests)

add_executable(gl_unavailable_tests unavailable_test.cpp)
target_link_libraries(gl_unavailable_tests PRIVATE lobe_gl GTest::gtest_main)
add_test(NAME gl.unavailable COMMAND gl_unavailable_tests)
set_tests_properties(gl.unavailable PROPERTIES
    ENVIRONMENT "__EGL_VENDOR_LIBRARY_FILENAMES=${CMAKE_CURRENT_BINARY_DIR}/no-such-egl-vendor.json")

# The GLSL emitter (lang/glsl/emit*.cpp): validation of every material, and its semantics on llvmpipe.
add_executable(gl_emit_tests
    emit_validate_test.cpp
    emit_hard_cases_test.cpp
    emit_builtin_sweep_test.cpp
    emit_bool_int_vectors_test.cpp
    emit_semantics_test.cpp
    emit_unit_test.cpp
    emit_precise_test.cpp
    emit_matrix_test.cpp
)
target_link_libraries(gl_emit_tests PRIVATE lobe_glsl lobe_gl lobe_stdlib lobe_testgen GTest::gtest_main)
target_compile_definitions(gl_emit_tests PRIVATE LOBE_SPIRV_VAL="${LOBE_SPIRV_VAL_EXE}" LOBE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME gl.emit COMMAND gl_emit_tests)
