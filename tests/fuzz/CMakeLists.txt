# libFuzzer targets (docs/testing.md, "Fuzzing"), built with -DLOBE_FUZZ=ON (clang) and, as `make fuzz`
# builds them, with AddressSanitizer + UBSan. Seeds: every .lobe, scene, OBJ and .brdf file of the repository
# (stdlib, examples, tests), collected here at configure time, plus tests/fuzz/corpus/TARGET (the
# committed inputs: hand-written seeds and every finding, kept as a regression input).
set(LOBE_FUZZ_SEEDS ${CMAKE_CURRENT_BINARY_DIR}/seeds)
function(lobe_fuzz_seeds kind)
  file(REMOVE_RECURSE ${LOBE_FUZZ_SEEDS}/${kind})
  file(MAKE_DIRECTORY ${LOBE_FUZZ_SEEDS}/${kind})
  foreach(glob IN LISTS ARGN)
    file(GLOB_RECURSE files CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/${glob})
    foreach(f IN LISTS files)
      if(f MATCHES "^(build|out)/")
        continue()
      endif()
      string(REPLACE "/" "__" flat ${f})
      configure_file(${PROJECT_SOURCE_DIR}/${f} ${LOBE_FUZZ_SEEDS}/${kind}/${flat} COPYONLY)
    endforeach()
  endforeach()
endfunction()
lobe_fuzz_seeds(lobe stdlib/*.lobe examples/*.lobe tests/*.lobe)
lobe_fuzz_seeds(scene examples/*.json tests/golden/*.json tests/hard_cases/*.json)
lobe_fuzz_seeds(obj examples/*.obj tests/*.obj)
lobe_fuzz_seeds(brdf examples/*.brdf tests/*.brdf)

set(LOBE_FUZZ_TARGETS)
function(lobe_fuzz_target name seeds)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  # Every seed and committed input once: the regression test of the fuzz findings.
  add_test(NAME fuzz.${name}.corpus
           COMMAND ${name} -runs=0 -timeout=60 -rss_limit_mb=4096 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   ${LOBE_FUZZ_SEEDS}/${seeds})
  set_property(GLOBAL APPEND PROPERTY LOBE_FUZZ_TARGETS ${name})
endfunction()
lobe_fuzz_target(fuzz_source lobe lobe_lang lobe_testgen lobe_stdlib)
lobe_fuzz_target(fuzz_glsl lobe lobe_glsl lobe_testgen lobe_stdlib)
lobe_fuzz_target(fuzz_brdf brdf lobe_lang lobe_testgen lobe_glsl lobe_stdlib)
lobe_fuzz_target(fuzz_scene scene lobe_scene)
lobe_fuzz_target(fuzz_obj obj lobe_scene)

# The dictionaries (-dict=) `make fuzz` gives the targets over lobe source and .brdf files, made from
# the language's tables by fuzz_dict (tests/fuzz/make_dict.cpp).
add_executable(fuzz_dict make_dict.cpp)
target_link_libraries(fuzz_dict PRIVATE lobe_lang lobe_stdlib)
target_include_directories(fuzz_dict PRIVATE ${PROJECT_SOURCE_DIR})
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/fuzz/lobe.dict ${CMAKE_BINARY_DIR}/fuzz/brdf.dict
                   COMMAND fuzz_dict lobe ${CMAKE_BINARY_DIR}/fuzz/lobe.dict
                   COMMAND fuzz_dict brdf ${CMAKE_BINARY_DIR}/fuzz/brdf.dict
                   DEPENDS fuzz_dict VERBATIM)
add_custom_target(fuzz_dicts ALL DEPENDS ${CMAKE_BINARY_DIR}/fuzz/lobe.dict ${CMAKE_BINARY_DIR}/fuzz/brdf.dict)
