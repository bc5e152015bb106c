# tests/fuzz/CMakeLists.txt — a separate small build of the scene reader's libFuzzer target with clang
# (-fsanitize=fuzzer,address,undefined). tests/fuzz/run_fuzz.cmake configures, builds and runs it as the
# ctest test scene_reader_fuzz; the main build may use any compiler.
cmake_minimum_required(VERSION 3.25)
project(brdfgen_scene_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz target needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}")
endif()
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_executable(scene_reader_fuzz scene_reader_fuzz.cpp
  ${root}/scene/json_location.cpp ${root}/scene/json_source.cpp ${root}/scene/glb_container.cpp ${root}/scene/gltf_reader.cpp
  ${root}/scene/scene_file.cpp ${root}/scene/material_parameter.cpp)
target_include_directories(scene_reader_fuzz PRIVATE ${root})
target_compile_options(scene_reader_fuzz PRIVATE ${sanitizers} -g -O1)
target_link_options(scene_reader_fuzz PRIVATE ${sanitizers})
target_link_libraries(scene_reader_fuzz PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
