# `lobe testgen` bundles (docs/testing.md, "Test bundles"): a 20-program bundle passes on llvmpipe for
# all three targets through its run.sh; a bundle with one corrupted expected value fails, naming the case,
# target, point, output and values; the same seed writes byte-identical bundles. The CLI's usage errors
# are golden tests (tests/golden/cli/testgen_*.lobe).
foreach(mode IN ITEMS passes corrupted deterministic)
  add_test(NAME testgen.${mode}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/testgen_test.sh ${mode} $<TARGET_FILE:lobe>
                   ${CMAKE_CURRENT_BINARY_DIR}/work_${mode})
  set_tests_properties(testgen.${mode} PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
endforeach()
