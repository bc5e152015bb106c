# tests/package/generate_test.cmake — configures and builds the consumer project (consumer/) against the
# installed package (WORK_DIR/prefix, from install_test.cmake), runs its program, and checks when
# generation runs: on the first build, not on a second with nothing changed, again after the brdfgen
# executable (and with SCENE, the scene and the profile file) is touched.
# -D: SOURCE_DIR (consumer/), WORK_DIR, GENERATOR, MAKE_PROGRAM, CXX_COMPILER, BINDIR, SCENE and VERIFY_SCENE
# (ON/OFF: the consumer's CONSUMER_SCENE, CONSUMER_VERIFY_SCENE).
include(${CMAKE_CURRENT_LIST_DIR}/package_test_support.cmake)
set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/consumer-build)
set(source ${WORK_DIR}/consumer-source)  # a copy: the test touches its inputs, not the source tree's
file(REMOVE_RECURSE ${build} ${source})
file(COPY ${SOURCE_DIR}/ DESTINATION ${source})
package_run("configuring the consumer" 0 out COMMAND ${CMAKE_COMMAND} -S ${source} -B ${build} -G ${GENERATOR}
  -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_PREFIX_PATH=${prefix}
  -DCONSUMER_SCENE=${SCENE} -DCONSUMER_VERIFY_SCENE=${VERIFY_SCENE})

set(generating "brdfgen: generating cpp,glsl,hlsl in ${build}/generated")
set(generating_scene "brdfgen: generating cpp,glsl in ${build}/scene_generated")
# build(<what> <expect generation: YES|NO> [<expect scene generation: YES|NO>])
function(build what generation)
  package_run("${what}" 0 out COMMAND ${CMAKE_COMMAND} --build ${build})
  set(relation LACKS)
  if(generation)
    set(relation CONTAINS)
  endif()
  package_expect("${what}: the build" "${out}" ${relation} "${generating}")
  if(SCENE)
    set(relation LACKS)
    if(ARGV2)
      set(relation CONTAINS)
    endif()
    package_expect("${what}: the build" "${out}" ${relation} "${generating_scene}")
  endif()
  if(NOT generation AND NOT ARGV2 AND GENERATOR STREQUAL "Ninja")
    package_expect("${what}: the build" "${out}" CONTAINS "ninja: no work to do.")
  endif()
endfunction()

build("first build" YES YES)
set(dir ${build}/generated)
package_expect_file("generated C++" ${dir}/brdf.h CONTAINS "inline float D_GGX(float Roughness, float NoH)")
package_expect_file("generated C++" ${dir}/brdf.h CONTAINS "inline float Vis_SmithJointApprox(")
package_expect_file("generated C++" ${dir}/brdf.h LACKS "D_Beckmann")  # TERMS: only the two terms
package_expect_file("generated GLSL" ${dir}/brdf.glsl CONTAINS "float D_GGX(float Roughness, float NoH)")
package_expect_file("generated HLSL" ${dir}/brdf.ush CONTAINS "float D_GGX(float Roughness, float NoH)")
package_run("the consumer program" 0 out COMMAND ${build}/consumer)
package_expect("the consumer program" "${out}" CONTAINS ": ok")

build("second build, nothing changed" NO NO)
file(TOUCH ${prefix}/${BINDIR}/brdfgen)
build("build after touching the brdfgen executable" YES YES)
build("build after that" NO NO)

if(SCENE)
  set(dir ${build}/scene_generated)
  package_expect_file("scene C++" ${dir}/brdf.h CONTAINS "D_GGX(")
  package_expect_file("scene GLSL" ${dir}/brdf.glsl LACKS "D_Charlie")  # the scene has no sheen
  package_expect_file("scene manifest" ${dir}/manifest.json CONTAINS "\"D_GGX\"")
  package_run("the scene consumer program" 0 out COMMAND ${build}/scene_consumer)
  foreach(input scene.gltf profile.json)
    file(TOUCH ${source}/${input})
    build("build after touching ${input}" NO YES)
    build("build after that" NO NO)
  endforeach()
endif()
