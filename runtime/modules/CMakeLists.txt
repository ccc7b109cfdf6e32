# lobe_modules: finding and loading lobe's run-time modules (loader.h). Used by the executable only:
# the tests link the image and GL libraries directly.
add_library(lobe_modules STATIC loader.cpp)
target_include_directories(lobe_modules PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lobe_modules PUBLIC cxx_std_20)
target_link_libraries(lobe_modules PUBLIC ${CMAKE_DL_LIBS})
