# tests/package/conformance_test.cmake — runs the conformance tests that the consumer project (configured
# by generate_test.cmake) registered with brdfgen_add_conformance_tests, with CTest's resource allocation,
# and checks their JUnit files; then checks the allotted GPU really is the device brdfgen runs on (a
# resource spec naming an unknown GPU fails), and which tests a whole profile registers.
# -D: WORK_DIR, SOURCE_DIR (consumer/), BINDIR, LIBEXECDIR, VERIFY_SCENE (ON/OFF).
include(${CMAKE_CURRENT_LIST_DIR}/package_test_support.cmake)
set(build ${WORK_DIR}/consumer-build)
set(brdfgen ${WORK_DIR}/prefix/${BINDIR}/brdfgen)

# The tests per term on a named device, per shard on an allotted GPU (and the scene's).
set(run "^(term|sharded)\\.")
set(expected term/term.llvmpipe.ue4.D_GGX term/term.llvmpipe.ue4.F_Schlick sharded/sharded.shard0of2
    sharded/sharded.shard1of2)
if(VERIFY_SCENE)
  set(run "^(term|sharded|scene)\\.")
  list(APPEND expected scene/scene.shard0of1)
endif()
foreach(test IN LISTS expected)
  file(REMOVE ${build}/${test}.xml)
endforeach()
package_run("ctest of the consumer's conformance tests" 0 out COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${build}
  -j2 -R ${run} --resource-spec-file ${SOURCE_DIR}/resources.json --output-on-failure)
list(LENGTH expected count)
package_expect("ctest" "${out}" CONTAINS "100% tests passed, 0 tests failed out of ${count}")

# Each test's JUnit file: brdfgen's testsuite, nothing failed, one testcase per backend of each term.
set(sharded_terms)
foreach(test IN LISTS expected)
  string(REGEX REPLACE "/.*" "-junit" dir ${test})
  string(REGEX REPLACE ".*/" "" name ${test})
  set(file ${build}/${dir}/${name}.xml)
  package_expect_file("JUnit of ${name}" ${file} CONTAINS "<testsuite name=\"brdfgen verify")
  package_expect_file("JUnit of ${name}" ${file} CONTAINS "failures=\"0\"")
  file(READ ${file} junit)
  string(REGEX MATCHALL "classname=\"[A-Za-z_0-9]+\\(" terms "${junit}")
  list(REMOVE_DUPLICATES terms)
  list(TRANSFORM terms REPLACE "classname=\"([A-Za-z_0-9]+)\\(" "\\1")
  if(name MATCHES "^term\\.llvmpipe\\.ue4\\.(.*)$" AND NOT terms STREQUAL CMAKE_MATCH_1)
    message(FATAL_ERROR "JUnit of ${name}: testcases of '${terms}', expected only ${CMAKE_MATCH_1}")
  endif()
  if(name MATCHES "^sharded\\.")
    if(NOT terms)
      message(FATAL_ERROR "JUnit of ${name}: no testcase")
    endif()
    list(APPEND sharded_terms ${terms})
  endif()
endforeach()
# The two shards split the three terms between them: each once.
list(SORT sharded_terms)
if(NOT sharded_terms STREQUAL "D_GGX;F_Schlick;Vis_SmithJointApprox")
  message(FATAL_ERROR "the shards' JUnit files cover '${sharded_terms}', expected each of D_GGX, F_Schlick, Vis_SmithJointApprox once")
endif()

# The allotted GPU is the device: a resource spec whose only GPU is "nosuchgpu" makes brdfgen fail.
package_run("ctest on a GPU brdfgen does not have" 8 out COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${build}
  -R "^sharded\\.shard0of2$" --resource-spec-file ${SOURCE_DIR}/resources_unknown_gpu.json --output-on-failure)
package_expect("ctest on an unknown GPU" "${out}" CONTAINS "brdfgen: error: device \"nosuchgpu\" not found")

# Asked for a GPU but given no allocation CTest would make, the wrapper says so (exit status 2).
package_run("the wrapper without CTEST_RESOURCE_GROUP_0_GPUS" 2 out COMMAND ${CMAKE_COMMAND} -E env
  CTEST_RESOURCE_GROUP_COUNT=1 ${WORK_DIR}/prefix/${LIBEXECDIR}/brdfgen/brdfgen-verify-on-allotted-gpu ${brdfgen})
package_expect("the wrapper" "${out}" CONTAINS
  "brdfgen-verify-on-allotted-gpu: CTEST_RESOURCE_GROUP_0_GPUS is '', not 'id:ID,slots:N'")

# A whole profile: a test per term name of `brdfgen list --api` (ue4: one per row; ue5 has two F_Schlick
# and one test for them), each in its own profile.
package_run("ctest -N" 0 out COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${build} -N -R "^all\\.")
package_run("brdfgen list --api ue4" 0 table COMMAND ${brdfgen} list --api ue4)
string(REGEX MATCHALL "\n" rows "${table}")
list(LENGTH rows rows)
math(EXPR ue4_terms "${rows} - 1")  # less the header
string(REGEX MATCHALL "all\\.ue4\\.[A-Za-z_0-9]+\n" registered "${out}")
list(LENGTH registered registered)
if(NOT registered EQUAL ue4_terms)
  message(FATAL_ERROR "ctest -N: ${registered} tests of ue4, expected ${ue4_terms} (brdfgen list --api ue4):\n${out}")
endif()
string(REGEX MATCHALL "all\\.ue5\\.F_Schlick\n" registered "${out}")
if(NOT registered STREQUAL "all.ue5.F_Schlick\n")
  message(FATAL_ERROR "ctest -N: expected one all.ue5.F_Schlick for ue5's two F_Schlick:\n${out}")
endif()
foreach(test all.ue4.D_GGX all.ue4.Vis_SmithJointApprox all.ue4.EnvBRDFApproxNonmetal all.ue5.D_Charlie)
  package_expect("ctest -N" "${out}" CONTAINS "${test}\n")
endforeach()
package_expect("ctest -N" "${out}" LACKS "all.ue4.D_Charlie")  # a ue5 term only
