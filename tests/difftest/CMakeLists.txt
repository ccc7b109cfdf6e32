# Differential testing of the back ends (docs/testing.md): random materials on the evaluator (-O0, -O2),
# the batched interpreter and llvmpipe; reduced disagreements are kept under regressions/. The generator,
# the points and the GL tolerance rules are lang/testgen (shared with `lobe testgen`), the GL harness
# runtime/testgen.
add_executable(difftest difftest_main.cpp backends.cpp features.cpp gl_backend.cpp reducer.cpp regression.cpp)
target_link_libraries(difftest PRIVATE lobe_testgen lobe_testgen_gl lobe_interp lobe_glsl lobe_gl lobe_stdlib)
target_include_directories(difftest PRIVATE ${PROJECT_SOURCE_DIR})

# A few hundred programs on the CPU back ends in every policy, a smaller share also on llvmpipe.
add_test(NAME difftest.cpu COMMAND difftest --seed 1 --count 500 --no-reduce --require-features)
add_test(NAME difftest.gl COMMAND difftest --seed 100001 --count 60 --gl --no-reduce)
add_test(NAME difftest.replay COMMAND difftest --gl --replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
set_tests_properties(difftest.gl difftest.replay PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
