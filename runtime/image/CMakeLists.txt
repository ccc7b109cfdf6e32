# Image files, comparisons and text (image_io.h, compare.h, text.h) over one table of functions
# (backend.h), in two libraries that each define image_backend():
#   lobe_image     OpenImageIO linked in: the tests, and the module below;
#   lobe_image_dl  liblobe_image_io.so loaded on first use: the lobe executable, so that the commands
#                  that write no image never load OpenImageIO (docs/architecture.md, "Run-time modules").
# Both write .png themselves (lobe_png, libpng): only the other formats, reading, comparing and text
# go to OIIO.
# A library that uses images links lobe_image_base and leaves the choice to the executable.
# OIIO through pkg-config: see docs/dependencies.md. PIC: these go into a shared module.
add_library(lobe_image_base STATIC image_path.cpp srgb.cpp)
target_include_directories(lobe_image_base PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lobe_image_base PUBLIC cxx_std_20)
set_target_properties(lobe_image_base PROPERTIES POSITION_INDEPENDENT_CODE ON)

# PNG written in-process with libpng (png_write.h): linked by both libraries below, so .png never needs
# the module.
add_library(lobe_png STATIC png_write.cpp)
target_link_libraries(lobe_png PUBLIC lobe_image_base PRIVATE lobe_io PNG::PNG)
set_target_properties(lobe_png PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(lobe_image STATIC image_api.cpp backend_oiio.cpp oiio_io.cpp oiio_compare.cpp oiio_text.cpp)
target_link_libraries(lobe_image PUBLIC lobe_image_base PRIVATE lobe_png lobe_io PkgConfig::OIIO)
set_target_properties(lobe_image PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(lobe_image_dl STATIC image_api.cpp backend_dl.cpp)
target_link_libraries(lobe_image_dl PUBLIC lobe_image_base PRIVATE lobe_png lobe_modules Threads::Threads)

# The module, written beside the lobe executable. Only its entry point is exported (--exclude-libs:
# lobe_image's symbols stay inside, so they never bind to the executable's lobe_image_dl).
add_library(lobe_image_io MODULE module_entry.cpp)
target_link_libraries(lobe_image_io PRIVATE lobe_image)
set_target_properties(lobe_image_io PROPERTIES
  PREFIX "lib" OUTPUT_NAME lobe_image_io LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(lobe_image_io PRIVATE -Wl,--exclude-libs,ALL -Wl,-Bsymbolic)
if(NOT LOBE_SANITIZE) # clang links the sanitizers' runtime into the executable only: the module
  target_link_options(lobe_image_io PRIVATE -Wl,--no-undefined) # then refers to it, undefined until loaded
endif()
