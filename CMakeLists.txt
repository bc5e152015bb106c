# CMakeLists.txt — brdfgen: BRDF terms written once, emitted as HLSL / GLSL / C++, verified on Vulkan.
cmake_minimum_required(VERSION 3.25)
project(brdfgen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# Float semantics are part of the contract: the IR's float evaluator must agree bit for bit with the
# emitted C++, which is defined for -ffp-contract=off. Every target here is built that way.
add_compile_options(-Wall -Wextra -Werror=switch -ffp-contract=off)

# The verifier's lane loops (the exact reference's midpoint-radius tier above all) run faster with AVX2:
# about a fifth less exact-reference time, 4 % of a conformance run (bench/README.md, section 4). auto
# builds for x86-64-v3 when the build machine runs x86-64-v3 code, so the binaries run where they are
# built; set BRDFGEN_ARCH=none for binaries that must run on any x86-64, or to a -march value. No result
# changes: contraction stays off (above), and every other operation is IEEE either way.
set(BRDFGEN_ARCH "auto" CACHE STRING "-march for brdfgen's own code: auto, none, or a -march value")
if(BRDFGEN_ARCH STREQUAL "auto")
  set(BRDFGEN_ARCH "none")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT CMAKE_CROSSCOMPILING)
    include(CheckCXXSourceRuns)
    set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
    check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"x86-64-v3\") ? 0 : 1; }"
                          BRDFGEN_BUILD_MACHINE_RUNS_X86_64_V3)
    unset(CMAKE_REQUIRED_FLAGS)
    if(BRDFGEN_BUILD_MACHINE_RUNS_X86_64_V3)
      set(BRDFGEN_ARCH "x86-64-v3")
    endif()
  endif()
endif()
if(NOT BRDFGEN_ARCH STREQUAL "none")
  add_compile_options(-march=${BRDFGEN_ARCH})
endif()
message(STATUS "brdfgen: -march=${BRDFGEN_ARCH}")

option(BRDFGEN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(BRDFGEN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)   # glslang 12's config needs it first
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(doctest REQUIRED)
find_package(glslang REQUIRED)
find_package(SPIRV-Tools REQUIRED)
find_package(SPIRV-Tools-opt REQUIRED)
find_package(Vulkan REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(MPFR REQUIRED)

include_directories(${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(gen)
add_subdirectory(spec)
add_subdirectory(emit)
add_subdirectory(verify)
add_subdirectory(scene)
add_subdirectory(cli)
add_subdirectory(package)  # cmake --install: the executable and find_package(brdfgen)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
# The benchmarks measure release builds: the sanitizer build (scripts/test.sh's second half) leaves them out,
# which keeps CI's sanitizer run to what it checks.
if(NOT BRDFGEN_SANITIZE)
  find_package(benchmark QUIET)
  add_subdirectory(bench)
endif()
