# The CPU renderer: scene + materials -> rasterizer + batched interpreter -> image.
add_library(lobe_render STATIC material_setup.cpp shade_lanes.cpp object_draw.cpp scene_renderer.cpp debug_nan.cpp)
target_link_libraries(lobe_render PUBLIC lobe_interp lobe_scene lobe_raster lobe_stdlib)
target_compile_options(lobe_render PRIVATE -O3)
if(LOBE_NATIVE)
  target_compile_options(lobe_render PRIVATE -march=native)
endif()

# --backend gl: the same scenes through the emitted GLSL on llvmpipe. The GL harness is reached through
# gl::backend() (runtime/gl/backend.h): lobe_render_gl has it linked in (tests, benchmarks); the lobe
# executable links lobe_render_gl_core with lobe_gl_dl, which loads liblobe_gl_backend.so on first use.
add_library(lobe_render_gl_core STATIC gl_render.cpp)
target_link_libraries(lobe_render_gl_core PUBLIC lobe_render lobe_glsl lobe_gl_data)
add_library(lobe_render_gl INTERFACE)
target_link_libraries(lobe_render_gl INTERFACE lobe_render_gl_core lobe_gl_direct)
