# brdfgen_generate.cmake — brdfgen_generate(<target> [SCENE file] [PROFILE name|file] [API name]
#   LANGUAGES hlsl|glsl|cpp... OUTPUT_DIR dir [TERMS name...]): a custom command that runs
# `brdfgen emit` at build time into OUTPUT_DIR and adds the files to <target> (and OUTPUT_DIR to its
# include path when cpp is among the LANGUAGES). Generation reruns when the brdfgen executable, the scene
# or the profile file changes (with Ninja also when the arguments do: it tracks the command line).
# SCENE and PROFILE are passed on as `emit --scene` / `--profile`; brdfgen checks every value.

function(brdfgen_generate target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SCENE;PROFILE;API;OUTPUT_DIR" "LANGUAGES;TERMS")
  if(arg_UNPARSED_ARGUMENTS)
    list(JOIN arg_UNPARSED_ARGUMENTS " " unknown)
    message(FATAL_ERROR "brdfgen_generate(${target}): unknown argument(s) ${unknown} (expected SCENE, PROFILE, API, LANGUAGES, OUTPUT_DIR, TERMS)")
  endif()
  if(NOT TARGET ${target})
    message(FATAL_ERROR "brdfgen_generate(${target}): no target named ${target}")
  endif()
  if(NOT arg_LANGUAGES OR NOT arg_OUTPUT_DIR)
    message(FATAL_ERROR "brdfgen_generate(${target}): LANGUAGES (hlsl, glsl, cpp) and OUTPUT_DIR are required")
  endif()
  cmake_path(ABSOLUTE_PATH arg_OUTPUT_DIR BASE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} NORMALIZE OUTPUT_VARIABLE dir)
  # The file `brdfgen emit -o DIR/` writes for each language (cli/emit_command.cpp: brdf.<extension>).
  set(file_of_hlsl brdf.ush)
  set(file_of_glsl brdf.glsl)
  set(file_of_cpp brdf.h)

  set(outputs)
  foreach(language IN LISTS arg_LANGUAGES)
    if(NOT DEFINED file_of_${language})
      message(FATAL_ERROR "brdfgen_generate(${target}): unknown language '${language}' (languages: hlsl, glsl, cpp)")
    endif()
    list(APPEND outputs ${dir}/${file_of_${language}})
  endforeach()
  list(JOIN arg_LANGUAGES "," targets)
  set(command emit --target ${targets} -o ${dir}/)
  set(depends $<TARGET_FILE:brdfgen::brdfgen>)
  if(arg_API)
    list(APPEND command --api ${arg_API})
  endif()
  if(arg_TERMS)
    list(JOIN arg_TERMS "," terms)
    list(APPEND command --terms ${terms})
  endif()
  if(DEFINED arg_SCENE)
    cmake_path(ABSOLUTE_PATH arg_SCENE BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE OUTPUT_VARIABLE scene)
    if(NOT EXISTS ${scene})
      message(FATAL_ERROR "brdfgen_generate(${target}): SCENE ${scene} does not exist")
    endif()
    list(APPEND command --scene ${scene})
    list(APPEND depends ${scene})
    list(APPEND outputs ${dir}/manifest.json)  # emit --scene writes it beside the sources
  endif()
  if(DEFINED arg_PROFILE)
    _brdfgen_profile_argument(${target} "${arg_PROFILE}" profile is_file)
    list(APPEND command --profile ${profile})
    if(is_file)
      list(APPEND depends ${profile})
    endif()
  endif()

  file(MAKE_DIRECTORY ${dir})
  add_custom_command(OUTPUT ${outputs}
    COMMAND brdfgen::brdfgen ${command}
    DEPENDS ${depends}
    COMMENT "brdfgen: generating ${targets} in ${dir}"
    VERBATIM)
  get_target_property(type ${target} TYPE)
  set(scope PRIVATE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  endif()
  target_sources(${target} ${scope} ${outputs})
  if("cpp" IN_LIST arg_LANGUAGES)
    target_include_directories(${target} ${scope} ${dir})
  endif()
endfunction()

# A PROFILE is a file when it names one (it has a '/' or a '.': the built-in names are plain words); a
# file must exist, so that a typo is an error here, not a profile name brdfgen does not know.
function(_brdfgen_profile_argument target value out_value out_is_file)
  if(value MATCHES "[/.]")
    cmake_path(ABSOLUTE_PATH value BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE OUTPUT_VARIABLE file)
    if(NOT EXISTS ${file})
      message(FATAL_ERROR "brdfgen: PROFILE file ${file} does not exist (${target})")
    endif()
    set(${out_value} ${file} PARENT_SCOPE)
    set(${out_is_file} TRUE PARENT_SCOPE)
  else()
    set(${out_value} ${value} PARENT_SCOPE)
    set(${out_is_file} FALSE PARENT_SCOPE)
  endif()
endfunction()
