# bench/CMakeLists.txt — the benchmarks behind README's figures: emit wall time, SPIR-V size, C++ speed (see bench/README.md).
set(BENCH_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The terms compared against hand-written ports (bench/reference/): ue4 profile. The one list of them:
# bench_spirv_size takes their signatures from the registry, and bench_cpp_speed checks that its calls
# of the ports are these (BRDFGEN_BENCH_TERMS, space-separated).
set(BENCH_TERMS
  D_GGX D_Blinn D_Beckmann D_GGXaniso
  Diffuse_Lambert Diffuse_Burley Diffuse_OrenNayar
  Vis_Schlick Vis_SmithJointApprox Vis_Kelemen
  F_Schlick F_SchlickSG F_Fresnel EnvBRDFApprox)
list(JOIN BENCH_TERMS " " BENCH_TERMS_STRING)

# ---- 1. emit wall time: `ninja bench-emit` --------------------------------------------------------
add_executable(bench_emit_wall emit_wall_bench.cpp)
add_custom_target(bench-emit
  COMMAND bench_emit_wall $<TARGET_FILE:brdfgen> 21
  DEPENDS bench_emit_wall brdfgen
  COMMENT "brdfgen emit wall time (21 runs per profile)"
  USES_TERMINAL VERBATIM)

# ---- 2. SPIR-V size: `ninja bench-spirv` ----------------------------------------------------------
set(BENCH_GLSL_OUTPUTS)
foreach(term IN LISTS BENCH_TERMS)
  set(out ${BENCH_GENERATED}/glsl/${term}.glsl)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${BENCH_GENERATED}/glsl
    COMMAND brdfgen emit --target glsl --terms ${term} -o ${out}
    DEPENDS brdfgen
    COMMENT "brdfgen emit --target glsl --terms ${term}"
    VERBATIM)
  list(APPEND BENCH_GLSL_OUTPUTS ${out})
endforeach()
add_custom_target(bench_spirv_inputs DEPENDS ${BENCH_GLSL_OUTPUTS})

add_executable(bench_spirv_size spirv_size_bench.cpp)
target_link_libraries(bench_spirv_size PRIVATE brdfgen_verify)
target_compile_definitions(bench_spirv_size PRIVATE
  BRDFGEN_BENCH_GLSL_DIR="${BENCH_GENERATED}/glsl"
  BRDFGEN_BENCH_REFERENCE_GLSL="${CMAKE_CURRENT_SOURCE_DIR}/reference/brdf_reference.glsl"
  BRDFGEN_BENCH_TERMS="${BENCH_TERMS_STRING}")
add_dependencies(bench_spirv_size bench_spirv_inputs)
add_custom_target(bench-spirv
  COMMAND bench_spirv_size
  DEPENDS bench_spirv_size bench_spirv_inputs ${CMAKE_CURRENT_SOURCE_DIR}/reference/brdf_reference.glsl
  COMMENT "SPIR-V instruction counts, emitted vs hand-written GLSL"
  USES_TERMINAL VERBATIM)

# ---- 3. C++ speed: `ninja bench-cpp` (needs Google Benchmark) -------------------------------------
if(benchmark_FOUND)
  add_custom_command(OUTPUT ${BENCH_GENERATED}/brdf_ue4.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${BENCH_GENERATED}
    COMMAND brdfgen emit --target cpp -o ${BENCH_GENERATED}/brdf_ue4.h
    DEPENDS brdfgen
    COMMENT "brdfgen emit --target cpp -> bench/generated/brdf_ue4.h"
    VERBATIM)
  add_executable(bench_cpp_speed cpp_speed_bench.cpp ${BENCH_GENERATED}/brdf_ue4.h)
  target_include_directories(bench_cpp_speed PRIVATE ${BENCH_GENERATED} ${CMAKE_CURRENT_SOURCE_DIR}/reference)
  # Emitted and reference code share this one translation unit, so these flags hold for both. -O2 comes
  # after the build type's flags and wins; -ffp-contract=off is also set project-wide.
  target_compile_options(bench_cpp_speed PRIVATE -O2 -ffp-contract=off)
  target_compile_definitions(bench_cpp_speed PRIVATE BRDFGEN_BENCH_TERMS="${BENCH_TERMS_STRING}")
  target_link_libraries(bench_cpp_speed PRIVATE benchmark::benchmark)
  add_custom_target(bench-cpp
    COMMAND bench_cpp_speed --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
    DEPENDS bench_cpp_speed
    COMMENT "C++ ns/eval, emitted vs hand-written"
    USES_TERMINAL VERBATIM)
else()
  message(STATUS "Google Benchmark not found: bench_cpp_speed / bench-cpp are not built")
endif()

# ---- 4. full conformance run: `ninja bench-conformance` --------------------------------------------
add_executable(bench_conformance conformance_bench.cpp)
target_link_libraries(bench_conformance PRIVATE brdfgen_verify)
add_custom_target(bench-conformance
  COMMAND ${CMAKE_COMMAND} -E env MESA_SHADER_CACHE_DISABLE=true $<TARGET_FILE:bench_conformance>
  DEPENDS bench_conformance
  COMMENT "full conformance run, both profiles, 2^20 random inputs per term"
  USES_TERMINAL VERBATIM)
add_custom_target(bench-conformance-precisions
  COMMAND ${CMAKE_COMMAND} -E env MESA_SHADER_CACHE_DISABLE=true $<TARGET_FILE:bench_conformance> --precision fp32,fp16,relaxed
  DEPENDS bench_conformance
  COMMENT "full conformance run, both profiles, fp32 + fp16 + relaxed, 2^20 random inputs per term and precision"
  USES_TERMINAL VERBATIM)

# ---- 5. the CPU side per term: `ninja bench-reference` ---------------------------------------------
add_executable(bench_reference reference_bench.cpp)
target_link_libraries(bench_reference PRIVATE brdfgen_verify)
add_custom_target(bench-reference
  COMMAND bench_reference
  DEPENDS bench_reference
  COMMENT "exact reference, Vulkan intervals and float evaluation: M samples/s per term, one thread"
  USES_TERMINAL VERBATIM)

# ---- 6. the device's exp2 and exp against the Vulkan bound: `ninja bench-exp2-probe` -------------------
add_executable(bench_exp2_probe exp2_probe.cpp)
target_link_libraries(bench_exp2_probe PRIVATE brdfgen_verify)
add_custom_target(bench-exp2-probe
  COMMAND bench_exp2_probe
  DEPENDS bench_exp2_probe
  COMMENT "exp2 and exp on the device vs 3 + 2|x| ULP, every float with 2^-8 <= |x| < 8"
  USES_TERMINAL VERBATIM)

# ---- 7. reading a large scene: `ninja bench-scene` ----------------------------------------------------
add_executable(bench_scene scene_bench.cpp large_scene_generator.cpp)
target_link_libraries(bench_scene PRIVATE brdfgen_scene)
add_custom_target(bench-scene
  COMMAND bench_scene 11
  DEPENDS bench_scene
  COMMENT "read a generated 5 MB .gltf with 1,000 materials and compute its needs (11 runs)"
  USES_TERMINAL VERBATIM)

# ---- 8. the whole report: `ninja bench-report` --------------------------------------------------------
add_executable(bench_report report_bench.cpp)
target_link_libraries(bench_report PRIVATE brdfgen_verify)
add_custom_target(bench-report
  COMMAND ${CMAKE_COMMAND} -E env MESA_SHADER_CACHE_DISABLE=true $<TARGET_FILE:bench_report> $<TARGET_FILE:brdfgen> 3
  DEPENDS bench_report brdfgen
  COMMENT "brdfgen report --api ue4,ue5 --precision fp32,fp16 at the default samples: wall time and its split (3 runs)"
  USES_TERMINAL VERBATIM)
