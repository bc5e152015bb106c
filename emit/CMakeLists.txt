# emit/CMakeLists.txt — the printer core and one small file per target.
# The C++ target's float semantics (gen/ir/float_semantics.h, which the IR's float evaluator includes) are
# copied into every emitted header from this generated string.
# The fp16 C++ carries gen/ir/half.h's conversions and gen/ir/half_semantics.h's brdf::half the same way.
set(BRDFGEN_FLOAT_SEMANTICS ${PROJECT_SOURCE_DIR}/gen/ir/float_semantics.h)
set(BRDFGEN_HALF_CONVERSIONS ${PROJECT_SOURCE_DIR}/gen/ir/half.h)
set(BRDFGEN_HALF_SEMANTICS ${PROJECT_SOURCE_DIR}/gen/ir/half_semantics.h)
file(READ ${BRDFGEN_FLOAT_SEMANTICS} BRDFGEN_CPP_PRELUDE)
file(READ ${BRDFGEN_HALF_CONVERSIONS} BRDFGEN_CPP_HALF_CONVERSIONS)
file(READ ${BRDFGEN_HALF_SEMANTICS} BRDFGEN_CPP_HALF_PRELUDE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BRDFGEN_FLOAT_SEMANTICS} ${BRDFGEN_HALF_CONVERSIONS}
                                                                ${BRDFGEN_HALF_SEMANTICS})
configure_file(cpp_prelude_text.h.in ${PROJECT_BINARY_DIR}/generated/emit/cpp_prelude_text.h @ONLY)
configure_file(${PROJECT_SOURCE_DIR}/gen/version.h.in ${PROJECT_BINARY_DIR}/generated/gen/version.h @ONLY)
add_library(brdfgen_emit STATIC
  banner.cpp c_like_emitter.cpp hlsl_emitter.cpp glsl_emitter.cpp cpp_emitter.cpp emit.cpp)
target_include_directories(brdfgen_emit PUBLIC ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(brdfgen_emit PUBLIC brdfgen_spec brdfgen_ir fmt::fmt)
