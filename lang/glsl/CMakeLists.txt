# lobe_glsl: the GLSL back end. Add emitter / name-mangling sources to LOBE_GLSL_SOURCES.
# It depends only on glslang and SPIRV-Tools for now (not on the rest of lang/).
find_package(SPIRV-Tools CONFIG REQUIRED GLOBAL)  # validator + disassembler; GLOBAL: consumers link it too

set(LOBE_GLSL_SOURCES
    target.cpp            # Target / Stage names and #version lines
    glslang_process.cpp   # one glslang::InitializeProcess per process
    validate.cpp          # validate(), to_spirv()
    spirv_check.cpp       # validate_spirv(), disassemble_spirv()
    reserved.cpp          # is_reserved_identifier(): keywords and reserved words per target
)
add_library(lobe_glsl STATIC ${LOBE_GLSL_SOURCES})
target_include_directories(lobe_glsl PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lobe_glsl PUBLIC cxx_std_20)
target_link_libraries(lobe_glsl PRIVATE
    glslang::glslang glslang::glslang-default-resource-limits glslang::SPIRV SPIRV-Tools-static)
# glslang is built without RTTI: UBSan's vptr check (LOBE_SANITIZE) would need its typeinfo symbols.
target_compile_options(lobe_glsl PRIVATE -fno-sanitize=vptr)
