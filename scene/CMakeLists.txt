# scene/CMakeLists.txt — brdfgen_scene: glTF 2.0 scenes (.gltf, .glb; materials only) and scene profiles ->
# the lobes, roles, terms and parameter ranges a scene needs, and its manifest.json. The reader half
# (json_location, json_source, glb_container, gltf_reader, scene_file, material_parameter) depends on
# nothing else of brdfgen, so the fuzz target (tests/fuzz) builds it alone.
set(BRDFGEN_SCENE_READER_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/json_location.cpp ${CMAKE_CURRENT_SOURCE_DIR}/json_source.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/glb_container.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gltf_reader.cpp ${CMAKE_CURRENT_SOURCE_DIR}/scene_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/material_parameter.cpp
  CACHE INTERNAL "the scene reader's sources (tests/fuzz builds them with clang)")
add_library(brdfgen_scene STATIC
  ${BRDFGEN_SCENE_READER_SOURCES}
  lobe_role.cpp scene_profile.cpp builtin_profiles.cpp term_resolution.cpp scene_needs.cpp manifest.cpp
  term_domains.cpp role_ranges.cpp specialized_term.cpp)
target_link_libraries(brdfgen_scene PUBLIC brdfgen_spec nlohmann_json::nlohmann_json fmt::fmt)
