# The batched IR interpreter. Slots are reinterpreted as float/int/mask lanes, hence
# -fno-strict-aliasing; -O3 so the per-op loops vectorize. No FMA contraction (set globally), so
# the results stay bit-identical to the constant folder's. See CMakeLists.txt for the
# math flags that let the hard-case selects vectorize.
add_library(lobe_interp STATIC bytecode.cpp interpreter.cpp)
target_link_libraries(lobe_interp PUBLIC lobe_lang glm::glm)
target_compile_options(lobe_interp PRIVATE -O3 -fno-strict-aliasing)
if(LOBE_NATIVE)
  target_compile_options(lobe_interp PRIVATE -march=native)
endif()
