cmake_minimum_required(VERSION 3.25)
project(lobe VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(LOBE_SKIP_DIRS "" CACHE STRING "Sub-folders to leave out (developer use), e.g. tests/gl;runtime/gl")
option(LOBE_NATIVE "Build the interpreter and rasterizer for the host CPU (vector width)" ON)
option(LOBE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(LOBE_FUZZ "Build the libFuzzer targets (tests/fuzz); needs clang" OFF)
if(LOBE_SANITIZE)
  # Every UBSan report aborts (a test fails) instead of printing and going on.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()
if(LOBE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LOBE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for libFuzzer in every library it drives
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)  # GCC 12 false positives in std::string concatenation (GCC bug 105329)
endif()
# Identical float results in the constant folder and the interpreter need no FMA contraction.
# -fno-math-errno and -fno-trapping-math change no value (lobe reads neither errno after math calls
# nor the floating-point exception flags); they let the per-lane loops with the hard-case selects
# (normalize(0), x/0, sqrt) vectorize.
add_compile_options(-ffp-contract=off -fno-math-errno -fno-trapping-math)

# --- Dependencies (Debian 12 packages; docs/dependencies.md explains the quirks handled here) ---
find_package(Threads REQUIRED)                 # must precede glslang 12.0.0 (its OSDependent target needs it)
find_package(glslang 12 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PNG REQUIRED)                     # .png written in-process (runtime/image/png_write.h)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg)  # lobe plot's drawing, in its module only
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)  # the fast policy's elementary functions  # the CMake config hard-codes /usr/include/opencv4
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

enable_testing()

add_subdirectory(lang)
add_subdirectory(stdlib)
add_subdirectory(runtime)
add_subdirectory(tests)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
