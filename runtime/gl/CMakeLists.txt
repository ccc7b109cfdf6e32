# lobe_gl: headless OpenGL 4.5 core on Mesa llvmpipe (EGL, no X). GL entry points are linked from
# libOpenGL (GLVND); glSpecializeShader comes from eglGetProcAddress. Never link libOSMesa with this.
# lobe_gl_data: the plain data types (uniform values) that need no GL, for code that builds draws.
add_library(lobe_gl_data STATIC uniforms.cpp) # Uniform values and factories
target_include_directories(lobe_gl_data PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lobe_gl_data PUBLIC cxx_std_20)
target_link_libraries(lobe_gl_data PUBLIC glm::glm)

add_library(lobe_gl STATIC
    context.cpp          # Context: EGL display (Mesa software device / surfaceless), 4.5 core context
    shader_program.cpp   # ShaderProgram: GLSL or SPIR-V -> linked program, driver log, compile+link time
    uniform_binding.cpp  # names -> locations / block offsets, UBO upload
    render_target.cpp    # RGBA32F + DEPTH32F framebuffer
    resolve.cpp          # flip rows, k×k box filter
    draw.cpp             # draw(): state, draw calls, readback, timing
    scene_draw.cpp       # draw_scene(): a whole --backend gl frame from plain data
    gl_api.cpp           # GL error names
)
target_include_directories(lobe_gl PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lobe_gl PUBLIC cxx_std_20)
target_link_libraries(lobe_gl PUBLIC lobe_gl_data glm::glm PRIVATE OpenGL::OpenGL OpenGL::EGL)

# gl::backend() (backend.h), in two libraries: lobe_gl_direct (the harness linked in: tests,
# benchmarks, the module) and lobe_gl_dl (the module loaded on first use: the lobe executable, which
# so never loads EGL/GL unless it renders with --backend gl; docs/architecture.md, "Run-time modules").
add_library(lobe_gl_direct STATIC backend_direct.cpp)
target_link_libraries(lobe_gl_direct PUBLIC lobe_gl lobe_testgen_check)
add_library(lobe_gl_dl STATIC backend_dl.cpp)
target_link_libraries(lobe_gl_dl PUBLIC lobe_gl_data PRIVATE lobe_modules)
# PIC: these go into the module
set_target_properties(lobe_gl_data lobe_gl lobe_gl_direct PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The module, written beside the lobe executable; only its entry point is exported.
add_library(lobe_gl_backend MODULE module_entry.cpp)
target_link_libraries(lobe_gl_backend PRIVATE lobe_gl_direct)
set_target_properties(lobe_gl_backend PROPERTIES
  PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(lobe_gl_backend PRIVATE -Wl,--exclude-libs,ALL -Wl,-Bsymbolic)
if(NOT LOBE_SANITIZE) # clang links the sanitizers' runtime into the executable only: the module
  target_link_options(lobe_gl_backend PRIVATE -Wl,--no-undefined) # then refers to it, undefined until loaded
endif()
