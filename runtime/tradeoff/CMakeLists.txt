# lobe_tradeoff: the report side of `lobe tradeoff` (error metrics, Pareto front, power-law fits, CSV /
# markdown / SVG / PNG writers). Images come and go, and the PNG's text is drawn, through image_io.h and
# text.h: the executable links lobe_image (OpenImageIO) or lobe_image_dl (the module) with this.
add_library(lobe_tradeoff STATIC
  canvas.cpp
  colormap.cpp
  error_image.cpp
  fit.cpp
  metrics.cpp
  pareto.cpp
  plot_layout.cpp
  plot_png.cpp
  reading.cpp
  report.cpp
  ssim.cpp
  svg.cpp)
target_include_directories(lobe_tradeoff PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lobe_tradeoff PUBLIC cxx_std_20)
target_link_libraries(lobe_tradeoff PUBLIC lobe_image_base)

# The measuring side: renders a scene under each configuration (needs the renderer).
add_library(lobe_tradeoff_sweep STATIC sweep.cpp)
target_include_directories(lobe_tradeoff_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lobe_tradeoff_sweep PUBLIC lobe_tradeoff lobe_render lobe_io nlohmann_json::nlohmann_json)
