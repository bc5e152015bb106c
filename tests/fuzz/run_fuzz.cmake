# tests/fuzz/run_fuzz.cmake — the ctest test scene_reader_fuzz: configure and build tests/fuzz with clang
# into FUZZ_BINARY_DIR, then run the target for FUZZ_SECONDS seconds from the sample scenes and a .glb.
# Fails on a build error or on any crash, hang (5 s an input), leak or sanitizer report. Inputs are kept
# under 4 KiB: at the sample scenes' 32 KiB the run makes about 300 inputs a second, at 4 KiB 4,500.
# Arguments: -DFUZZ_SOURCE_DIR -DFUZZ_BINARY_DIR -DFUZZ_CXX -DFUZZ_SECONDS -DSCENES_DIR (seeds: those and
# tests/fuzz/seeds, a small .glb)
foreach(v FUZZ_SOURCE_DIR FUZZ_BINARY_DIR FUZZ_CXX FUZZ_SECONDS SCENES_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_fuzz.cmake: -D${v}=... is missing")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${FUZZ_SOURCE_DIR} -B ${FUZZ_BINARY_DIR} -G Ninja
                        -DCMAKE_CXX_COMPILER=${FUZZ_CXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "configuring the fuzz target with ${FUZZ_CXX} failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${FUZZ_BINARY_DIR} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the fuzz target failed (${rc})")
endif()
# A fresh corpus each run (libFuzzer adds to the first directory), seeded from the sample scenes.
set(corpus ${FUZZ_BINARY_DIR}/corpus)
file(REMOVE_RECURSE ${corpus})
file(MAKE_DIRECTORY ${corpus})
execute_process(COMMAND ${FUZZ_BINARY_DIR}/scene_reader_fuzz -max_total_time=${FUZZ_SECONDS} -timeout=5
                        -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 ${corpus} ${SCENES_DIR} ${FUZZ_SOURCE_DIR}/seeds
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "scene_reader_fuzz found a crash, hang or sanitizer report (exit ${rc}); the input is in "
                      "the working directory as crash-* / timeout-* / leak-*")
endif()
