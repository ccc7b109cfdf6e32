# The run-time modules (runtime/modules/loader.h): which commands load which shared libraries, and
# the error when a module is missing, and the PNG lobe writes without one. Shell scripts over the lobe
# executable (no timing).
if(TARGET lobe)
  foreach(t linked compile_path missing_module png_pixels)
    add_test(NAME modules.${t}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}_test.sh $<TARGET_FILE:lobe> ${PROJECT_SOURCE_DIR})
  endforeach()
endif()
