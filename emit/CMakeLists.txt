# emit/CMakeLists.txt — the printer core and one small file per target.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/cpp_prelude.h BRDFGEN_CPP_PRELUDE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS cpp_prelude.h)
configure_file(cpp_prelude_text.h.in ${PROJECT_BINARY_DIR}/generated/emit/cpp_prelude_text.h @ONLY)
configure_file(${PROJECT_SOURCE_DIR}/gen/version.h.in ${PROJECT_BINARY_DIR}/generated/gen/version.h @ONLY)
add_library(brdfgen_emit STATIC
  banner.cpp c_like_emitter.cpp hlsl_emitter.cpp glsl_emitter.cpp cpp_emitter.cpp emit.cpp)
target_include_directories(brdfgen_emit PUBLIC ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(brdfgen_emit PUBLIC brdfgen_spec brdfgen_ir fmt::fmt)
