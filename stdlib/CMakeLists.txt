# Embeds every stdlib/*.lobe file into the binary, so build/lobe works from any directory.
file(GLOB LOBE_STDLIB_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lobe)
list(SORT LOBE_STDLIB_FILES)
string(REPLACE ";" "," LOBE_STDLIB_FILE_LIST "${LOBE_STDLIB_FILES}")  # keeps the list one argument
set(LOBE_STDLIB_CPP ${CMAKE_CURRENT_BINARY_DIR}/stdlib_embedded.cpp)
add_custom_command(
  OUTPUT ${LOBE_STDLIB_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${LOBE_STDLIB_CPP} "-DFILES=${LOBE_STDLIB_FILE_LIST}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${LOBE_STDLIB_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding the lobe stdlib"
  VERBATIM)
add_library(lobe_stdlib STATIC ${LOBE_STDLIB_CPP})
target_link_libraries(lobe_stdlib PUBLIC lobe_lang)
