# `lobe testgen` (docs/testing.md, "Test bundles"). Writing a bundle needs no GL: lobe_testgen_bundle
# (the harness shader around a generated material, the writer) is linked into the lobe executable.
# Checking one runs GL: lobe_testgen_check is linked into the GL module (runtime/gl, backend.h's
# check_bundle), so that `lobe testgen -o` never loads EGL/GL (docs/architecture.md, "Run-time modules").
add_library(lobe_testgen_bundle STATIC
    harness.cpp        # the library shader wrapped in a main() over uniform arrays, its uniforms
    bundle_write.cpp   # lobe testgen -o DIR: sources, shaders, case.json, manifest.json, run.sh
)
target_include_directories(lobe_testgen_bundle PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(lobe_testgen_bundle PRIVATE LOBE_VERSION="${PROJECT_VERSION}")
target_link_libraries(lobe_testgen_bundle PUBLIC lobe_testgen lobe_glsl lobe_gl_data lobe_io
                      PRIVATE nlohmann_json::nlohmann_json)

add_library(lobe_testgen_check STATIC
    bundle_check.cpp   # lobe testgen --check DIR: each case on the GL context, against its tolerances
)
target_include_directories(lobe_testgen_check PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lobe_testgen_check PUBLIC lobe_gl PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(lobe_testgen_check PROPERTIES POSITION_INDEPENDENT_CODE ON) # goes into the module

# Both, for the differential tester and the tests (GL linked in).
add_library(lobe_testgen_gl INTERFACE)
target_link_libraries(lobe_testgen_gl INTERFACE lobe_testgen_bundle lobe_testgen_check)
