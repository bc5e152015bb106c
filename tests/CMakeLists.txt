# tests/CMakeLists.txt — one doctest executable over every tests/<module>/*_test.cpp, registered with ctest.
file(GLOB_RECURSE BRDFGEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(brdfgen_tests test_main.cpp ${BRDFGEN_TEST_SOURCES})
target_link_libraries(brdfgen_tests PRIVATE brdfgen_scene brdfgen_verify brdfgen_emit brdfgen_spec brdfgen_ir doctest::doctest fmt::fmt)
target_compile_definitions(brdfgen_tests PRIVATE
  BRDFGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BRDFGEN_BINARY_DIR="${PROJECT_BINARY_DIR}"
  BRDFGEN_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  BRDFGEN_CLI_PATH="$<TARGET_FILE:brdfgen>"
  BRDFGEN_VERSION_STRING="${PROJECT_VERSION}"
  BRDFGEN_SANITIZE_BUILD=$<BOOL:${BRDFGEN_SANITIZE}>)
add_dependencies(brdfgen_tests brdfgen)
target_include_directories(brdfgen_tests PRIVATE ${PROJECT_BINARY_DIR}/generated)
include(doctest)
doctest_discover_tests(brdfgen_tests)

# The CMake package: installed, found and used by a consumer project.
add_subdirectory(package)

# The scene reader's fuzz target (tests/fuzz): built with clang in its own small build and run for 20 s.
# Not under the sanitizer preset: the target carries ASan + UBSan itself.
if(NOT BRDFGEN_SANITIZE)
  find_program(BRDFGEN_FUZZ_CXX NAMES clang++-14 clang++)
  if(BRDFGEN_FUZZ_CXX)
    add_test(NAME scene_reader_fuzz
             COMMAND ${CMAKE_COMMAND} -DFUZZ_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fuzz
                     -DFUZZ_BINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/fuzz -DFUZZ_CXX=${BRDFGEN_FUZZ_CXX}
                     -DFUZZ_SECONDS=20 -DSCENES_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/scenes
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.cmake
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(scene_reader_fuzz PROPERTIES TIMEOUT 900)
  else()
    # No clang: a test that fails and says why, rather than a fuzz run silently missing.
    add_test(NAME scene_reader_fuzz COMMAND ${CMAKE_COMMAND} -E echo
             "scene_reader_fuzz needs clang++ (Debian clang-14, libclang-rt-14-dev; scripts/setup.sh installs them)")
    set_tests_properties(scene_reader_fuzz PROPERTIES WILL_FAIL ON)
  endif()
endif()
