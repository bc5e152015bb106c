# brdfgen_conformance_tests.cmake — brdfgen_add_conformance_tests(<prefix> [SCENE file] [PROFILE name|file]
#   [API name...] [TERMS name...] [SHARDS n] [DEVICES device...] [ONE_GPU_EACH] [SAMPLES n] [SEED s]
#   [JUNIT_DIR dir]): one CTest test per term, or per shard with SHARDS n (`brdfgen verify --shard i/n`),
# each running `brdfgen verify` with its JUnit file in JUNIT_DIR (default <binary dir>/<prefix>-junit/,
# one <test name>.xml per test). So `ctest -j`, resource groups and a CI server's matrix spread a
# conformance run over cores, GPUs and machines.
#   per term: <prefix>.<api>.<term> runs `verify --api <api> --terms <term>`; the terms are TERMS, or
#     those `brdfgen list --api <api>` prints at configure time (configure reruns when brdfgen changes).
#   per shard: <prefix>.shard<i>of<n> runs `verify --shard i/n` over every API at once (--api a,b: a term
#     the same in two profiles is verified once). With SCENE the tests are per shard (SHARDS 1 unless
#     given): which terms a scene needs is worked out by brdfgen when it runs.
#   DEVICES: the tests once per device, `--device <device>`, named <prefix>.<device>.<...>.
#   ONE_GPU_EACH: each test asks CTest for one GPU (RESOURCE_GROUPS "gpus:1") and runs on the one CTest
#     allots it, from `ctest --resource-spec-file FILE` (brdfgen-verify-on-allotted-gpu passes its id as
#     --device); without a resource spec file, brdfgen's default device.
# Sets <prefix>_TESTS to the names of the tests it registers (for set_tests_properties).
# (_brdfgen_profile_argument, shared with brdfgen_generate, is in brdfgen_generate.cmake.)

function(brdfgen_add_conformance_tests prefix)
  cmake_parse_arguments(PARSE_ARGV 1 arg "ONE_GPU_EACH" "SCENE;PROFILE;SHARDS;SAMPLES;SEED;JUNIT_DIR"
                        "API;TERMS;DEVICES")
  if(arg_UNPARSED_ARGUMENTS)
    list(JOIN arg_UNPARSED_ARGUMENTS " " unknown)
    message(FATAL_ERROR "brdfgen_add_conformance_tests(${prefix}): unknown argument(s) ${unknown} (expected SCENE, PROFILE, API, TERMS, SHARDS, DEVICES, ONE_GPU_EACH, SAMPLES, SEED, JUNIT_DIR)")
  endif()
  if(arg_ONE_GPU_EACH AND arg_DEVICES)
    message(FATAL_ERROR "brdfgen_add_conformance_tests(${prefix}): DEVICES names each test's device, ONE_GPU_EACH lets CTest allot one: give one of them")
  endif()
  if(DEFINED arg_SHARDS AND NOT arg_SHARDS MATCHES "^[1-9][0-9]*$")
    message(FATAL_ERROR "brdfgen_add_conformance_tests(${prefix}): SHARDS '${arg_SHARDS}' is not a positive count")
  endif()
  if(DEFINED arg_SCENE AND NOT DEFINED arg_SHARDS)
    set(arg_SHARDS 1)
  endif()
  if(NOT DEFINED arg_JUNIT_DIR)
    set(arg_JUNIT_DIR ${CMAKE_CURRENT_BINARY_DIR}/${prefix}-junit)
  endif()
  cmake_path(ABSOLUTE_PATH arg_JUNIT_DIR BASE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} NORMALIZE)
  file(MAKE_DIRECTORY ${arg_JUNIT_DIR})

  # The options every test shares.
  set(common)
  foreach(option SAMPLES SEED)
    if(DEFINED arg_${option})
      string(TOLOWER ${option} flag)
      list(APPEND common --${flag} ${arg_${option}})
    endif()
  endforeach()
  if(DEFINED arg_SCENE)
    cmake_path(ABSOLUTE_PATH arg_SCENE BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE)
    list(APPEND common --scene ${arg_SCENE})
  endif()
  if(DEFINED arg_PROFILE)
    _brdfgen_profile_argument(${prefix} "${arg_PROFILE}" profile is_file)
    list(APPEND common --profile ${profile})
  endif()

  # The runs: their names, and the verify options of each in options_of_<name>.
  set(runs)
  if(DEFINED arg_SHARDS)
    _brdfgen_shard_runs()
  else()
    _brdfgen_term_runs()
  endif()

  set(devices ${arg_DEVICES})
  if(NOT devices)
    set(devices "-")  # the default device, or the one CTest allots (ONE_GPU_EACH)
  endif()
  set(tests)
  foreach(device IN LISTS devices)
    foreach(name IN LISTS runs)
      set(device_options)
      if(device STREQUAL "-")
        set(test ${prefix}.${name})
      else()
        string(MAKE_C_IDENTIFIER "${device}" device_name)
        set(test ${prefix}.${device_name}.${name})
        set(device_options --device ${device})
      endif()
      set(verify ${options_of_${name}} ${common} ${device_options} --junit ${arg_JUNIT_DIR}/${test}.xml)
      _brdfgen_add_verify_test(${test} "${arg_ONE_GPU_EACH}" ${verify})
      list(APPEND tests ${test})
    endforeach()
  endforeach()
  set(${prefix}_TESTS ${tests} PARENT_SCOPE)
endfunction()

# The runs of SHARDS n (in brdfgen_add_conformance_tests' scope): shard<i>of<n>, every API and term at once.
macro(_brdfgen_shard_runs)
  set(apis)
  if(arg_API)
    list(JOIN arg_API "," apis)
    set(apis --api ${apis})
  endif()
  set(terms)
  if(arg_TERMS)
    list(JOIN arg_TERMS "," terms)
    set(terms --terms ${terms})
  endif()
  math(EXPR last "${arg_SHARDS} - 1")
  foreach(i RANGE ${last})
    list(APPEND runs shard${i}of${arg_SHARDS})
    set(options_of_shard${i}of${arg_SHARDS} ${apis} ${terms} --shard ${i}/${arg_SHARDS})
  endforeach()
endmacro()

# The runs per term (in brdfgen_add_conformance_tests' scope): <api>.<term>, or <term> without API.
macro(_brdfgen_term_runs)
  if(NOT arg_API AND NOT arg_TERMS)
    message(FATAL_ERROR "brdfgen_add_conformance_tests(${prefix}): a test per term needs API (whose terms brdfgen lists) or TERMS; or give SHARDS")
  endif()
  set(apis ${arg_API})
  if(NOT apis)
    set(apis "-")  # brdfgen's default profile
  endif()
  foreach(api IN LISTS apis)
    set(terms ${arg_TERMS})
    if(NOT terms)
      _brdfgen_list_terms(${prefix} ${api} terms)
    endif()
    foreach(term IN LISTS terms)
      if(api STREQUAL "-")
        list(APPEND runs ${term})
        set(options_of_${term} --terms ${term})
      else()
        list(APPEND runs ${api}.${term})
        set(options_of_${api}.${term} --api ${api} --terms ${term})
      endif()
    endforeach()
  endforeach()
endmacro()

# One test running `brdfgen verify <options>`: directly, or with one_gpu_each through the wrapper that
# passes the GPU CTest allots as --device.
function(_brdfgen_add_verify_test test one_gpu_each)
  if(one_gpu_each)
    add_test(NAME ${test} COMMAND ${BRDFGEN_VERIFY_ON_ALLOTTED_GPU} $<TARGET_FILE:brdfgen::brdfgen> ${ARGN})
    set_tests_properties(${test} PROPERTIES RESOURCE_GROUPS "gpus:1")
  else()
    add_test(NAME ${test} COMMAND $<TARGET_FILE:brdfgen::brdfgen> verify ${ARGN})
  endif()
  set_tests_properties(${test} PROPERTIES LABELS brdfgen-conformance)
endfunction()

# The term names `brdfgen list --api <api>` prints (a name once, for all its overloads), or for api "-"
# the default profile's. The signature column reads "<type> <name>(<parameters>)".
function(_brdfgen_list_terms prefix api out)
  get_target_property(brdfgen brdfgen::brdfgen LOCATION)
  set(command ${brdfgen} list)
  if(NOT api STREQUAL "-")
    list(APPEND command --api ${api})
  endif()
  execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE table ERROR_VARIABLE error)
  if(NOT status EQUAL 0)
    string(STRIP "${error}" error)
    message(FATAL_ERROR "brdfgen_add_conformance_tests(${prefix}): `brdfgen list --api ${api}` failed (exit status ${status}): ${error}")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${brdfgen})
  string(REGEX MATCHALL "\n[^ \n]+ +[^ \n]+ +[^ \n]+ [A-Za-z_][A-Za-z0-9_]*\\(" signatures "\n${table}")
  set(names)
  foreach(signature IN LISTS signatures)
    string(REGEX REPLACE ".* ([A-Za-z_][A-Za-z0-9_]*)\\($" "\\1" name "${signature}")
    list(APPEND names ${name})
  endforeach()
  list(REMOVE_DUPLICATES names)
  if(NOT names)
    message(FATAL_ERROR "brdfgen_add_conformance_tests(${prefix}): `brdfgen list --api ${api}` named no term")
  endif()
  set(${out} ${names} PARENT_SCOPE)
endfunction()
