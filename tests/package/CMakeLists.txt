# tests/package/CMakeLists.txt — the CMake package as an engine uses it, ctest tests in order (fixtures):
# package.install (`cmake --install` into a prefix under this folder), package.generate (the consumer
# project in consumer/ configured, built and run against it; when generation reruns), package.conformance
# (the consumer's brdfgen_add_conformance_tests, run by ctest with a resource spec) and package.misuse
# (wrong calls of the functions, each one line at configure time).
#
# Release build only: these tests check the install layout, the custom command's dependencies and the
# tests CTest registers, none of which sanitizers instrument; the code they run (brdfgen emit, list and
# verify) runs under the sanitizers in tests/cli. An installed sanitizer build is not what an engine gets.
if(BRDFGEN_SANITIZE)
  message(STATUS "brdfgen: tests/package are not registered in a sanitizer build (see tests/package/CMakeLists.txt)")
  return()
endif()
include(GNUInstallDirs)

# The scene path: generation from consumer/scene.gltf and profile.json (`brdfgen emit --scene FILE
# --profile FILE`), and its reruns when either is touched; and a conformance test of the scene's terms
# (`brdfgen verify --scene FILE --profile unreal`).
set(BRDFGEN_PACKAGE_TEST_SCENE ON)
set(BRDFGEN_PACKAGE_TEST_VERIFY_SCENE ON)

set(consumer ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
set(args -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR} -DSOURCE_DIR=${consumer} -DBINDIR=${CMAKE_INSTALL_BINDIR}
  -DLIBEXECDIR=${CMAKE_INSTALL_LIBEXECDIR} -DSCENE=${BRDFGEN_PACKAGE_TEST_SCENE} -DVERIFY_SCENE=${BRDFGEN_PACKAGE_TEST_VERIFY_SCENE})
add_test(NAME package.install COMMAND ${CMAKE_COMMAND} ${args} -DBUILD_DIR=${PROJECT_BINARY_DIR}
  -DVERSION=${PROJECT_VERSION} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
add_test(NAME package.generate COMMAND ${CMAKE_COMMAND} ${args} -DGENERATOR=${CMAKE_GENERATOR}
  -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/generate_test.cmake)
add_test(NAME package.misuse COMMAND ${CMAKE_COMMAND} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
  -DMISUSE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/misuse -P ${CMAKE_CURRENT_SOURCE_DIR}/misuse_test.cmake)
add_test(NAME package.conformance COMMAND ${CMAKE_COMMAND} ${args} -P ${CMAKE_CURRENT_SOURCE_DIR}/conformance_test.cmake)
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP brdfgen_installed)
set_tests_properties(package.misuse PROPERTIES FIXTURES_REQUIRED brdfgen_installed)
set_tests_properties(package.generate PROPERTIES FIXTURES_REQUIRED brdfgen_installed FIXTURES_SETUP brdfgen_consumer)
set_tests_properties(package.conformance PROPERTIES FIXTURES_REQUIRED "brdfgen_installed;brdfgen_consumer")
# The consumer's own ctest runs two tests at once (-j2).
set_tests_properties(package.conformance PROPERTIES PROCESSORS 2)
