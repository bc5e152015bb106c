# tests/package/package_test_support.cmake — what the package tests' scripts share: run a command and
# fail with its output unless its exit status is the one expected, and assert on text.

# package_run(<what> <expected status> <output variable> COMMAND ...): the command's stdout + stderr.
function(package_run what expected out)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "" "COMMAND")
  execute_process(COMMAND ${arg_COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT status STREQUAL "${expected}")
    list(JOIN arg_COMMAND " " command)
    message(FATAL_ERROR "${what}: exit status ${status}, expected ${expected}\n$ ${command}\n${output}")
  endif()
  set(${out} "${output}" PARENT_SCOPE)
endfunction()

# package_expect(<what> <text> CONTAINS|LACKS <substring>)
function(package_expect what text relation substring)
  string(FIND "${text}" "${substring}" at)
  if(relation STREQUAL "CONTAINS" AND at EQUAL -1)
    message(FATAL_ERROR "${what}: expected '${substring}' in:\n${text}")
  elseif(relation STREQUAL "LACKS" AND NOT at EQUAL -1)
    message(FATAL_ERROR "${what}: expected no '${substring}' in:\n${text}")
  endif()
endfunction()

# package_expect_file(<what> <file> CONTAINS|LACKS <substring>)
function(package_expect_file what file relation substring)
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "${what}: ${file} does not exist")
  endif()
  file(READ ${file} text)
  package_expect("${what} (${file})" "${text}" ${relation} "${substring}")
endfunction()
