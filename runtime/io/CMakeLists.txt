# lobe_io: writing an output file so that it is either complete or absent (no image library here).
add_library(lobe_io STATIC atomic_write.cpp)
target_include_directories(lobe_io PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lobe_io PUBLIC cxx_std_20)
set_target_properties(lobe_io PROPERTIES POSITION_INDEPENDENT_CODE ON) # also in liblobe_image_io.so
