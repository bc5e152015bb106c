# gen/CMakeLists.txt — the IR, its evaluators and float semantics, and the passes: the lowest layer.
add_library(brdfgen_ir STATIC
  ir/op.cpp ir/graph.cpp ir/module.cpp ir/mutator.cpp ir/printer.cpp ir/float_evaluator.cpp ir/half_evaluator.cpp
  passes/pass.cpp passes/const_fold_pass.cpp passes/cse_pass.cpp passes/dce_pass.cpp
  passes/dependency_closure.cpp passes/exact_op_pass.cpp passes/range_analysis.cpp passes/specialize_pass.cpp)
target_link_libraries(brdfgen_ir PUBLIC fmt::fmt)
