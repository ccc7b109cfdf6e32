# lobe_scene: scene files (JSON), cameras, lights, built-in and OBJ meshes, quality presets. Of lang/ it
# uses only the names of the quality knobs (arithmetic policies, environment schemes).
add_library(lobe_scene STATIC
  build_mesh.cpp
  camera.cpp
  json_reader.cpp
  light.cpp
  mesh.cpp
  normals.cpp
  obj_check.cpp
  obj_chunks.cpp
  obj_loader.cpp
  primitives.cpp
  quality_preset.cpp
  scene_parse.cpp
  scene_write.cpp
  transform.cpp)
target_include_directories(lobe_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(lobe_scene PUBLIC cxx_std_20)
target_link_libraries(lobe_scene
  PUBLIC lobe_lang glm::glm nlohmann_json::nlohmann_json  # lobe_lang: the quality knobs' names
  PRIVATE tinyobjloader::tinyobjloader lobe_raster)  # lobe_raster: parallel_for for the OBJ chunks
