# bench/CMakeLists.txt — the benchmarks behind README's figures.
