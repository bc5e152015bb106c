# tests/CMakeLists.txt — one doctest executable over every tests/<module>/*_test.cpp, registered with ctest.
file(GLOB_RECURSE BRDFGEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(brdfgen_tests test_main.cpp ${BRDFGEN_TEST_SOURCES})
target_link_libraries(brdfgen_tests PRIVATE brdfgen_scene brdfgen_verify brdfgen_emit brdfgen_spec brdfgen_ir doctest::doctest fmt::fmt)
target_compile_definitions(brdfgen_tests PRIVATE
  BRDFGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BRDFGEN_BINARY_DIR="${PROJECT_BINARY_DIR}"
  BRDFGEN_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  BRDFGEN_CLI_PATH="$<TARGET_FILE:brdfgen>"
  BRDFGEN_VERSION_STRING="${PROJECT_VERSION}")
add_dependencies(brdfgen_tests brdfgen)
target_include_directories(brdfgen_tests PRIVATE ${PROJECT_BINARY_DIR}/generated)
include(doctest)
doctest_discover_tests(brdfgen_tests)
