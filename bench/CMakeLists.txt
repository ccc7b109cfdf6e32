# Benchmarks (not tests): `make bench` runs them. They print ratios against a baseline run side by side.
add_executable(bench_interp_vs_cpp interp_vs_cpp.cpp)
target_link_libraries(bench_interp_vs_cpp PRIVATE lobe_render)
target_compile_options(bench_interp_vs_cpp PRIVATE -O3)
if(LOBE_NATIVE)
  target_compile_options(bench_interp_vs_cpp PRIVATE -march=native)
endif()
target_compile_definitions(bench_interp_vs_cpp PRIVATE LOBE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_specialize specialize_speedup.cpp)
target_link_libraries(bench_specialize PRIVATE lobe_render)
target_compile_options(bench_specialize PRIVATE -O3)
target_compile_definitions(bench_specialize PRIVATE LOBE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_cpu_vs_gl cpu_vs_gl.cpp)
target_link_libraries(bench_cpu_vs_gl PRIVATE lobe_render_gl)
target_compile_definitions(bench_cpu_vs_gl PRIVATE LOBE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Whole-process start-up of lobe against a baseline lobe and glslangValidator (docs/performance.md,
# "Start-up"); runs the lobe executable, links nothing of lobe's.
add_executable(bench_startup startup.cpp)

# Frame time against samples x lights and against triangles, with least-squares fits (issue 13, item 6).
add_executable(bench_scaling scaling.cpp)
target_link_libraries(bench_scaling PRIVATE lobe_render)
target_compile_options(bench_scaling PRIVATE -O3)
target_compile_definitions(bench_scaling PRIVATE LOBE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# pow per lane, exact (glibc) against fast (SLEEF), by input class (docs/performance.md, "The
# arithmetic policies on the same scene").
add_executable(bench_pow_cost pow_cost.cpp)
target_link_libraries(bench_pow_cost PRIVATE lobe_lang)
target_compile_options(bench_pow_cost PRIVATE -O3)
