# lobe_gl: headless OpenGL 4.5 core on Mesa llvmpipe (EGL, no X). GL entry points are linked from
# libOpenGL (GLVND); glSpecializeShader comes from eglGetProcAddress. Never link libOSMesa with this.
add_library(lobe_gl STATIC
    context.cpp          # Context: EGL display (Mesa software device / surfaceless), 4.5 core context
    shader_program.cpp   # ShaderProgram: GLSL or SPIR-V -> linked program, driver log, compile+link time
    uniforms.cpp         # Uniform values and factories
    uniform_binding.cpp  # names -> locations / block offsets, UBO upload
    render_target.cpp    # RGBA32F + DEPTH32F framebuffer
    resolve.cpp          # flip rows, k×k box filter
    draw.cpp             # draw(): state, draw calls, readback, timing
    gl_api.cpp           # GL error names
)
target_include_directories(lobe_gl PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lobe_gl PUBLIC cxx_std_20)
target_link_libraries(lobe_gl PUBLIC glm::glm PRIVATE OpenGL::OpenGL OpenGL::EGL)
