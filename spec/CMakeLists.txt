# spec/CMakeLists.txt — the DSL, term metadata and every term definition.
add_library(brdfgen_spec STATIC
  trace.cpp term.cpp define.cpp registry.cpp exact_ops.cpp half_constants.cpp
  terms/diffuse.cpp terms/ndf.cpp terms/visibility.cpp terms/fresnel.cpp terms/environment.cpp
  terms/gltf.cpp)
target_link_libraries(brdfgen_spec PUBLIC brdfgen_ir)
