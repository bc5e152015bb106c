# tests/package/consumer/CMakeLists.txt — an engine's use of the installed brdfgen package, built by
# tests/package/generate_test.cmake and run by conformance_test.cmake: brdfgen_generate writes the C++,
# GLSL and HLSL of two terms, which a small program includes and checks; brdfgen_add_conformance_tests
# registers conformance tests per term (on a named device), per shard (one GPU each, from a resource spec
# file) and per term of whole profiles (only registered). CONSUMER_SCENE adds the scene path.
cmake_minimum_required(VERSION 3.25)
project(brdfgen_consumer LANGUAGES CXX)
set(CONSUMER_SAMPLES 64 CACHE STRING "random samples per term of the conformance tests")
option(CONSUMER_SCENE "also generate from scene.gltf with profile.json (needs brdfgen emit --scene)" OFF)
option(CONSUMER_VERIFY_SCENE "also register a conformance test of the scene (needs brdfgen verify --scene)" OFF)

find_package(brdfgen 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_compile_features(consumer PRIVATE cxx_std_17)
target_compile_options(consumer PRIVATE -ffp-contract=off)  # what the emitted C++ is defined for
brdfgen_generate(consumer API ue4 LANGUAGES cpp glsl hlsl OUTPUT_DIR generated TERMS D_GGX Vis_SmithJointApprox)

if(CONSUMER_SCENE)
  add_executable(scene_consumer scene_main.cpp)
  target_compile_options(scene_consumer PRIVATE -ffp-contract=off)
  brdfgen_generate(scene_consumer SCENE scene.gltf PROFILE profile.json LANGUAGES cpp glsl OUTPUT_DIR scene_generated)
endif()

enable_testing()
brdfgen_add_conformance_tests(term API ue4 TERMS D_GGX F_Schlick DEVICES llvmpipe SAMPLES ${CONSUMER_SAMPLES})
brdfgen_add_conformance_tests(sharded API ue4 TERMS D_GGX Vis_SmithJointApprox F_Schlick SHARDS 2 ONE_GPU_EACH
                              SAMPLES ${CONSUMER_SAMPLES} SEED 7)
brdfgen_add_conformance_tests(all API ue4 ue5)
if(CONSUMER_VERIFY_SCENE)
  brdfgen_add_conformance_tests(scene SCENE scene.gltf PROFILE unreal SAMPLES ${CONSUMER_SAMPLES})
endif()
