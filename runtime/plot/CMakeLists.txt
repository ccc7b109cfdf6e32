# lobe plot (docs/plots.md): the numbers (lobe_plot_data: the material pipeline and the interpreter,
# no drawing library) and the drawing (cairo, reached through a table like the image module):
#   lobe_plot_cairo  cairo linked in: the tests, and the module below;
#   lobe_plot_dl     liblobe_plot.so loaded on first use: the lobe executable, which so never links cairo
#                    (docs/architecture.md, "Run-time modules").
add_library(lobe_plot_data STATIC brdf_data.cpp plot_charts.cpp plot_csv.cpp)
target_link_libraries(lobe_plot_data PUBLIC lobe_render lobe_image_base)

add_library(lobe_plot_api STATIC plot_api.cpp)
target_link_libraries(lobe_plot_api PUBLIC lobe_image_base PRIVATE lobe_io)
set_target_properties(lobe_plot_api PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(lobe_plot_cairo STATIC draw_cairo.cpp)
target_include_directories(lobe_plot_cairo PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lobe_plot_cairo PUBLIC cxx_std_20)
target_link_libraries(lobe_plot_cairo PRIVATE PkgConfig::CAIRO)
set_target_properties(lobe_plot_cairo PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(lobe_plot_dl STATIC backend_dl.cpp)
target_link_libraries(lobe_plot_dl PUBLIC lobe_plot_api PRIVATE lobe_modules)

# The module, written beside the lobe executable; only its entry point is exported.
add_library(lobe_plot MODULE module_entry.cpp)
target_link_libraries(lobe_plot PRIVATE lobe_plot_cairo)
set_target_properties(lobe_plot PROPERTIES
  PREFIX "lib" OUTPUT_NAME lobe_plot LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(lobe_plot PRIVATE -Wl,--exclude-libs,ALL -Wl,-Bsymbolic)
if(NOT LOBE_SANITIZE)
  target_link_options(lobe_plot PRIVATE -Wl,--no-undefined)
endif()
