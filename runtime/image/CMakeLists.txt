# lobe_image: image files (OpenImageIO) and comparisons. OIIO through pkg-config: see docs/dependencies.md.
add_library(lobe_image STATIC
  compare.cpp
  image_io.cpp
  srgb.cpp)
target_include_directories(lobe_image PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lobe_image PUBLIC cxx_std_20)
target_link_libraries(lobe_image PUBLIC lobe_io PRIVATE PkgConfig::OIIO)
