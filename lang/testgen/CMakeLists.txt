# lobe_testgen: the seeded generator of random well-typed materials, the points and lights they run on,
# and the GL tolerance rules; shared by the differential tester (tests/difftest) and `lobe testgen`
# (runtime/testgen). docs/testing.md.
add_library(lobe_testgen STATIC program.cpp generator.cpp generator_glsl.cpp builtin_table.cpp points.cpp gl_tolerance.cpp)
target_include_directories(lobe_testgen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lobe_testgen PUBLIC lobe_lang lobe_stdlib)
