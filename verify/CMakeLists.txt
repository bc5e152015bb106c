# verify/CMakeLists.txt — brdfgen_verify, in four concepts: device/ (glslang + SPIRV-Tools compilation,
# Vulkan context, compute harness), backends/ (the emitted code as GPU kernels and as a compiled C++
# process), numbers/ (ULPs, the exact reference and its tiers, the Vulkan precision intervals), run/ (the
# conformance run and its stages) and report/ (text, JSON, JUnit).
add_library(brdfgen_verify STATIC)
target_include_directories(brdfgen_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(brdfgen_verify
  PUBLIC brdfgen_emit brdfgen_spec brdfgen_ir Vulkan::Vulkan fmt::fmt MPFR::MPFR nlohmann_json::nlohmann_json
  PRIVATE glslang::glslang glslang::SPIRV glslang::HLSL glslang::glslang-default-resource-limits
          SPIRV-Tools-static SPIRV-Tools-opt)

target_sources(brdfgen_verify PRIVATE
  device/shader_compiler.cpp device/vulkan_context.cpp device/fp16_support.cpp device/compute_harness.cpp
  device/device_deviation.cpp device/spirv_cost.cpp device/kernel_timing.cpp)
target_compile_definitions(brdfgen_verify PRIVATE ENABLE_HLSL)
# glslang is built without RTTI: UBSan's vptr check (BRDFGEN_SANITIZE) would need its typeinfo symbols.
set_source_files_properties(device/shader_compiler.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)

# Shader wrappers around emitted functions, the GPU variants, and the C++ backend (compiles the emitted
# header with a real compiler and runs it).
target_sources(brdfgen_verify PRIVATE
  backends/kernel_source.cpp backends/gpu_backend.cpp backends/process.cpp backends/cpp_backend.cpp backends/cpp_timing.cpp)
target_compile_definitions(brdfgen_verify PRIVATE BRDFGEN_CXX_COMPILER="${CMAKE_CXX_COMPILER}")

# Acceptance intervals, the exact reference and its tiers, ULP statistics.
target_sources(brdfgen_verify PRIVATE
  numbers/vulkan_interval.cpp numbers/interval_lanes.cpp numbers/double_interval.cpp numbers/exact_reference.cpp
  numbers/ulp_stats.cpp)
# The midpoint-radius lane loops (midpoint_radius.h, instantiated in exact_reference.cpp) vectorize only
# when GCC may if-convert floating-point comparisons and inline sqrt: no traps and no errno. Neither
# changes a result (the process never unmasks FP traps nor reads errno); contraction stays off (see the
# top level).
set_source_files_properties(numbers/exact_reference.cpp numbers/interval_lanes.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")

# The conformance run: inputs, the background reference pipeline, which samples need intervals, scans,
# reproducers, the cache shared across profiles, and the orchestration.
target_sources(brdfgen_verify PRIVATE
  run/input_generator.cpp run/reference_pipeline.cpp run/interval_selection.cpp run/backend_scan.cpp
  run/reproducer.cpp run/run_cache.cpp run/deviation_waiver.cpp run/conformance_run.cpp run/chunked_run.cpp
  run/specialization_check.cpp)
# The stages of one run, in order (conformance_run.cpp lists what each does).
target_sources(brdfgen_verify PRIVATE
  run/stages/term_state.cpp run/stages/plan.cpp run/stages/compile.cpp run/stages/cpp_run.cpp
  run/stages/dispatch.cpp run/stages/intervals.cpp run/stages/scan.cpp run/stages/reproducer_lines.cpp
  run/stages/judge.cpp run/stages/judge_exact_op.cpp run/stages/term_report.cpp)
# The probe of the device's + - * / sqrt at start-up (exact-op mode).
target_sources(brdfgen_verify PRIVATE device/op_probe.cpp)

target_sources(brdfgen_verify PRIVATE report/report.cpp report/svg_chart.cpp report/findings_json.cpp
  report/report_data.cpp report/report_render.cpp report/term_summary.cpp report/device_findings.cpp)
# Numerical stability: condition numbers from the dual-number gradient, the classifier, singular points.
target_sources(brdfgen_verify PRIVATE stability/condition.cpp stability/classify.cpp stability/singular_points.cpp
  stability/sweep.cpp stability/stable_variant.cpp)
# Reference models of TERMS.md's last table that are not terms of the spec (numerical integration).
target_sources(brdfgen_verify PRIVATE model/split_sum.cpp model/reference_model.cpp)
