# `lobe testgen` (docs/testing.md, "Test bundles"): the GL harness that runs a generated material at a
# set of points (also the differential tester's llvmpipe leg), the bundle writer and the checker.
add_library(lobe_testgen_gl STATIC
    harness.cpp        # the library shader wrapped in a main() over uniform arrays, its uniforms
    bundle_write.cpp   # lobe testgen -o DIR: sources, shaders, case.json, manifest.json, run.sh
    bundle_check.cpp   # lobe testgen --check DIR: each case on the GL context, against its tolerances
)
target_include_directories(lobe_testgen_gl PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(lobe_testgen_gl PRIVATE LOBE_VERSION="${PROJECT_VERSION}")
target_link_libraries(lobe_testgen_gl PUBLIC lobe_testgen lobe_glsl lobe_gl lobe_io PRIVATE nlohmann_json::nlohmann_json)
