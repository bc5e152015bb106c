# tests/package/install_test.cmake — `cmake --install` of this build into WORK_DIR/prefix (the fixture the
# other package tests use), then checks the package's files are there and the installed brdfgen runs.
# -D: BUILD_DIR, WORK_DIR, VERSION, BINDIR, LIBDIR, LIBEXECDIR (GNUInstallDirs' relative paths).
include(${CMAKE_CURRENT_LIST_DIR}/package_test_support.cmake)
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${prefix})
package_run("cmake --install" 0 out COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
set(package ${LIBDIR}/cmake/brdfgen)
foreach(file ${BINDIR}/brdfgen ${package}/brdfgenConfig.cmake ${package}/brdfgenConfigVersion.cmake
        ${package}/brdfgenTargets.cmake ${package}/brdfgen_generate.cmake ${package}/brdfgen_conformance_tests.cmake
        ${LIBEXECDIR}/brdfgen/brdfgen-verify-on-allotted-gpu)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "cmake --install: ${prefix}/${file} is missing; it installed:\n${out}")
  endif()
endforeach()
package_run("installed brdfgen --version" 0 out COMMAND ${prefix}/${BINDIR}/brdfgen --version)
if(NOT out STREQUAL "brdfgen ${VERSION}\n")
  message(FATAL_ERROR "installed brdfgen --version printed '${out}', expected 'brdfgen ${VERSION}'")
endif()
