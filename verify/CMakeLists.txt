# verify/CMakeLists.txt — brdfgen_verify: glslang/SPIRV-Tools compilation, Vulkan context, compute harness.
add_library(brdfgen_verify STATIC)
target_sources(brdfgen_verify PRIVATE
  shader_compiler.cpp
  vulkan_context.cpp
  compute_harness.cpp)
target_include_directories(brdfgen_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(brdfgen_verify PRIVATE ENABLE_HLSL)
target_link_libraries(brdfgen_verify
  PUBLIC Vulkan::Vulkan fmt::fmt
  PRIVATE glslang::glslang glslang::SPIRV glslang::HLSL glslang::glslang-default-resource-limits
          SPIRV-Tools-static SPIRV-Tools-opt)
# glslang is built without RTTI: UBSan's vptr check (BRDFGEN_SANITIZE) would need its typeinfo symbols.
set_source_files_properties(shader_compiler.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
# Shader wrappers around emitted functions (needs the IR's function signatures).
target_sources(brdfgen_verify PRIVATE kernel_source.cpp)
target_link_libraries(brdfgen_verify PUBLIC brdfgen_ir)
# The C++ backend: compiles the emitted header with a real compiler and runs it.
target_sources(brdfgen_verify PRIVATE process.cpp cpp_backend.cpp)
target_compile_definitions(brdfgen_verify PRIVATE BRDFGEN_CXX_COMPILER="${CMAKE_CXX_COMPILER}")
# Acceptance intervals, the exact reference and input generation.
target_sources(brdfgen_verify PRIVATE vulkan_interval.cpp interval_lanes.cpp exact_reference.cpp input_generator.cpp)
# The midpoint-radius lane loops (midpoint_radius.h, instantiated here) vectorize only when GCC may
# if-convert floating-point comparisons and inline sqrt: no traps and no errno. Neither changes a result
# (the process never unmasks FP traps nor reads errno); contraction stays off (see the top level).
set_source_files_properties(exact_reference.cpp interval_lanes.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
target_link_libraries(brdfgen_verify PUBLIC brdfgen_spec MPFR::MPFR)
# The conformance run: GPU variants, comparison, shrinking, orchestration and reports.
target_sources(brdfgen_verify PRIVATE gpu_backend.cpp ulp_stats.cpp backend_scan.cpp interval_selection.cpp reference_pipeline.cpp run_cache.cpp conformance_run.cpp reproducer.cpp report.cpp op_probe.cpp)
target_link_libraries(brdfgen_verify PUBLIC brdfgen_emit nlohmann_json::nlohmann_json)
