# The `lobe` command-line tool: a thin layer over lang/ and runtime/.
add_executable(lobe main.cpp commands_lang.cpp commands_render.cpp commands_compile.cpp commands_tradeoff.cpp
    commands_accuracy.cpp commands_numerics.cpp commands_testgen.cpp commands_plot.cpp commands_brdf.cpp compile_helpers.cpp file_io.cpp)
# Image files and the GL harness through run-time modules (lobe_image_dl, lobe_gl_dl, lobe_plot_dl; built with lobe,
# beside it): the commands that need neither never load OpenImageIO or EGL/GL (docs/architecture.md).
target_link_libraries(lobe PRIVATE lobe_lang lobe_stdlib lobe_render lobe_render_gl_core lobe_tradeoff_sweep
    lobe_image_dl lobe_gl_dl lobe_io lobe_glsl lobe_testgen_bundle lobe_plot_data lobe_plot_dl CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(lobe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(lobe lobe_image_io lobe_gl_backend lobe_plot)
