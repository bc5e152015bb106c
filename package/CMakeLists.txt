# package/CMakeLists.txt — the CMake package: `cmake --install` puts the brdfgen executable, the package
# config (find_package(brdfgen)), brdfgen_generate, brdfgen_add_conformance_tests and the CTest GPU wrapper
# under the prefix. brdfgen needs no other file of its own at run time, only system ones (README, "Using
# brdfgen from CMake"): its shared libraries, and for `verify` a Vulkan driver and the C++ compiler
# ($BRDFGEN_CXX, else the one it was built with, else c++) that compiles the emitted C++.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(BRDFGEN_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/brdfgen)
set(BRDFGEN_WRAPPER_DIR ${CMAKE_INSTALL_LIBEXECDIR}/brdfgen)

install(TARGETS brdfgen EXPORT brdfgenTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT brdfgenTargets NAMESPACE brdfgen:: DESTINATION ${BRDFGEN_PACKAGE_DIR})

configure_package_config_file(brdfgenConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/brdfgenConfig.cmake
  INSTALL_DESTINATION ${BRDFGEN_PACKAGE_DIR} PATH_VARS BRDFGEN_WRAPPER_DIR)
# 0.x: a minor version may change the command line, so only the same minor version is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/brdfgenConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/brdfgenConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/brdfgenConfigVersion.cmake
  brdfgen_generate.cmake brdfgen_conformance_tests.cmake DESTINATION ${BRDFGEN_PACKAGE_DIR})
install(PROGRAMS brdfgen-verify-on-allotted-gpu DESTINATION ${BRDFGEN_WRAPPER_DIR})
