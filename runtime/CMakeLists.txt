# runtime/ builds on lang/ (never the other way round).
# Each sub-library lives in its own folder with its own CMakeLists.txt.
foreach(dir IN ITEMS modules io scene raster image interp render gl tradeoff testgen plot cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND NOT "runtime/${dir}" IN_LIST LOBE_SKIP_DIRS)
    add_subdirectory(${dir})
  endif()
endforeach()
