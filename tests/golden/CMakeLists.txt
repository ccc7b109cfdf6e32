# Golden tests: every .lobe file under diag/, ir/, cli/, glsl/, specialize/ and brdf/ (each running lobe on a .brdf beside it or in tests/brdf) is one CTest test.
# `cmake --build build --target golden-update` regenerates all expectations (review the diff!).
add_executable(golden_runner golden_runner.cpp)
file(GLOB_RECURSE LOBE_GOLDEN_FILES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/diag/*.lobe ${CMAKE_CURRENT_SOURCE_DIR}/ir/*.lobe ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.lobe
     ${CMAKE_CURRENT_SOURCE_DIR}/glsl/*.lobe ${CMAKE_CURRENT_SOURCE_DIR}/specialize/*.lobe
     ${CMAKE_CURRENT_SOURCE_DIR}/brdf/*.lobe)
foreach(f ${LOBE_GOLDEN_FILES})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${f})
  string(REGEX REPLACE "\\.lobe$" "" name ${rel})
  string(REPLACE "/" "." name ${name})
  add_test(NAME golden.${name} COMMAND golden_runner --lobe $<TARGET_FILE:lobe> ${f})
endforeach()
add_custom_target(golden-update
  COMMAND golden_runner --lobe $<TARGET_FILE:lobe> --update ${CMAKE_CURRENT_SOURCE_DIR}
  DEPENDS golden_runner lobe
  COMMENT "Regenerating golden expectations")
