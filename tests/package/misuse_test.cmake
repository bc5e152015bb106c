# tests/package/misuse_test.cmake — configures misuse/ once per wrong call against the installed package
# and checks the configure fails with the line that names the mistake.
# -D: WORK_DIR, MISUSE_DIR (misuse/).
include(${CMAKE_CURRENT_LIST_DIR}/package_test_support.cmake)
set(cases
  "language|brdfgen_generate(shaders): unknown language 'hlls' (languages: hlsl, glsl, cpp)"
  "no_output_dir|brdfgen_generate(shaders): LANGUAGES (hlsl, glsl, cpp) and OUTPUT_DIR are required"
  "profile_file|brdfgen: PROFILE file ${MISUSE_DIR}/profiles/missing.json does not exist (shaders)"
  "unknown_argument|brdfgen_generate(shaders): unknown argument(s) TARGETS cpp"
  "devices_and_gpus|brdfgen_add_conformance_tests(c): DEVICES names each test's device, ONE_GPU_EACH lets CTest allot one"
  "shards|brdfgen_add_conformance_tests(c): SHARDS '0' is not a positive count"
  "no_terms|brdfgen_add_conformance_tests(c): a test per term needs API (whose terms brdfgen lists) or TERMS"
  "api|`brdfgen list --api ue6` failed (exit status 2): brdfgen: error: --api: unknown value 'ue6'")
foreach(case IN LISTS cases)
  string(REGEX REPLACE "\\|.*" "" misuse "${case}")
  string(REGEX REPLACE "^[^|]*\\|" "" expected "${case}")
  set(build ${WORK_DIR}/misuse-build-${misuse})
  file(REMOVE_RECURSE ${build})
  package_run("misuse ${misuse}" 1 out COMMAND ${CMAKE_COMMAND} -S ${MISUSE_DIR} -B ${build}
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DMISUSE=${misuse})
  string(REGEX REPLACE "[ \n]+" " " out "${out}")  # CMake wraps a message's lines
  package_expect("misuse ${misuse}" "${out}" CONTAINS "${expected}")
endforeach()
