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
add_subdirectory(gen/cli)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
find_package(benchmark QUIET)
add_subdirectory(bench)
