# lobe_raster: the CPU rasterizer (OpenGL conventions; see docs/rasterizer.md). Independent of lang/.
add_library(lobe_raster STATIC
  big_buffer.cpp
  clip.cpp
  parallel.cpp
  planes.cpp
  rasterizer.cpp
  sample_resolve.cpp
  setup.cpp
  tile.cpp)
target_include_directories(lobe_raster PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lobe_raster PUBLIC cxx_std_20)
target_link_libraries(lobe_raster PUBLIC glm::glm Threads::Threads)
# The span loops (coverage, depth) and the per-fragment set-up vectorize for the host's vector width.
if(LOBE_NATIVE)
  target_compile_options(lobe_raster PRIVATE -march=native)
endif()
