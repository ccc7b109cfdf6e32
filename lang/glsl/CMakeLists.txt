# lobe_glsl: the GLSL back end. Add emitter / name-mangling sources to LOBE_GLSL_SOURCES.
# The validator depends only on glslang and SPIRV-Tools; the emitter reads the IR (lobe_lang).
find_package(SPIRV-Tools CONFIG REQUIRED GLOBAL)  # validator + disassembler; GLOBAL: consumers link it too

set(LOBE_GLSL_SOURCES
    target.cpp            # Target / Stage names and #version lines
    glslang_process.cpp   # one glslang::InitializeProcess per process
    validate.cpp          # validate(), to_spirv()
    spirv_check.cpp       # validate_spirv(), disassemble_spirv()
    reserved.cpp          # is_reserved_identifier(): keywords and reserved words per target
    names.cpp             # NameTable: mangled, unique, non-reserved names for emitted GLSL
    literal.cpp           # float/int/vector constants as GLSL text (exact round trip, inf/NaN by bits)
    helpers.cpp           # the op table and the lobe_* helper functions (hard cases)
    helpers_hyperbolic_rounding.cpp # the helpers of sinh..atanh, round, fma, ldexp, isnan, isinf
    interface.cpp         # the fixed uniform / attribute names of emitted shaders
    emit_function.cpp     # one IR function -> one GLSL function
    emit.cpp              # emit_library(), emit_program(): whole shaders
    check.cpp             # check_shader(): validation of emitted GLSL with a readable report
)
add_library(lobe_glsl STATIC ${LOBE_GLSL_SOURCES})
target_include_directories(lobe_glsl PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lobe_glsl PUBLIC cxx_std_20)
target_link_libraries(lobe_glsl PUBLIC lobe_lang)
target_link_libraries(lobe_glsl PRIVATE
    glslang::glslang glslang::glslang-default-resource-limits glslang::SPIRV SPIRV-Tools-static)
# glslang is built without RTTI: UBSan's vptr check (LOBE_SANITIZE) would need its typeinfo symbols.
target_compile_options(lobe_glsl PRIVATE -fno-sanitize=vptr)
