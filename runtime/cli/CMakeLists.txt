# The `lobe` command-line tool: a thin layer over lang/ and runtime/.
add_executable(lobe main.cpp commands_lang.cpp commands_render.cpp commands_compile.cpp commands_tradeoff.cpp
    commands_accuracy.cpp commands_numerics.cpp commands_testgen.cpp compile_helpers.cpp file_io.cpp)
target_link_libraries(lobe PRIVATE lobe_lang lobe_stdlib lobe_render lobe_render_gl lobe_tradeoff_sweep lobe_image lobe_io lobe_glsl lobe_testgen_gl CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(lobe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
