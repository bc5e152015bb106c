// tests/gen/passes_test.cpp — each pass on a small graph, IR text in and CHECK-style lines out; and the
// dependency closure of a set of terms.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include "gen/ir/printer.h"
#include "gen/passes/const_fold_pass.h"
#include "gen/passes/cse_pass.h"
#include "gen/passes/dce_pass.h"
#include "gen/passes/dependency_closure.h"
#include "spec/define.h"
#include "spec/registry.h"

using namespace brdf;
using namespace brdf::dsl;

namespace {
// Literal arithmetic that folds exactly, a literal division and PI that must not fold, and x * 1.
Float foldable(Float x) { return (Float(2) * 3 + x) * 1 + Float(1) / 3 + Float(PI) * 2 + Float(0.1f) * 0.1f; }
// A select on a literal condition and a swizzle of a constructed vector.
Float selects(Float x) { return select(Float(1) < 2, x, x * x) + Float2(x, 2 * x).y(); }
// Dead code: a value computed and dropped.
Float dead(Float x) {
  Float unused = sqrt(x) * 7;
  (void)unused;
  return x + 1;
}

ir::Module module_of(Float (*f)(Float)) {
  ir::Module m;
  dsl::trace_function(m, "f", {"x"}, f, ir::Origin::Term);
  return m;
}
bool contains(const std::string& s, const std::string& line) { return s.find(line) != std::string::npos; }
}  // namespace

TEST_CASE("const_fold_pass_test: folds exact literal arithmetic, never division or PI") {
  ir::Module m = module_of(&foldable);
  CHECK(passes::ConstFoldPass().run(m) == passes::Status::Changed);
  std::string ir = ir::print_module(m);
  CHECK(contains(ir, "const 6 : float"));                             // 2 * 3
  CHECK(contains(ir, "= add %"));                                     // 6 + x stays
  CHECK_FALSE(contains(ir, "const 1 : float\n  %4 = mul"));           // x * 1 is gone
  CHECK(contains(ir, "= div %"));                                     // 1 / 3 stays: GPUs do not round it alike
  CHECK(contains(ir, "; PI"));                                        // PI * 2 stays symbolic
  CHECK(contains(ir, fmt::format("const {} : float", 0.1f * 0.1f)));  // rounded once, as every target does
  CHECK(passes::ConstFoldPass().run(m) == passes::Status::Unchanged);
}

TEST_CASE("const_fold_pass_test: literal select and constructed swizzle") {
  ir::Module m = module_of(&selects);
  passes::ConstFoldPass().run(m);
  passes::DcePass().run(m);
  std::string ir = ir::print_module(m);
  CHECK_FALSE(contains(ir, "select"));
  CHECK_FALSE(contains(ir, "swizzle"));
  CHECK_FALSE(contains(ir, "construct"));
  CHECK(contains(ir, "add %0, %"));
}

TEST_CASE("const_fold_pass_test: a literal the spec named stays a local, an unnamed one folds") {
  // Diffuse_Gotanda's shape: Unreal writes `float F0 = 0.04;` ... `(1 - F0)`, and so must the output.
  ir::Module m = module_of(+[](Float x) {
    Float F0 = let("F0", 0.04f);
    Float c = Float(2) - 0.5f;
    return (1 - F0) * x + c;
  });
  CHECK(passes::ConstFoldPass().run(m) == passes::Status::Changed);
  passes::DcePass().run(m);
  CHECK(ir::print_module(m) ==
        "func f(float %x) -> float\n"
        "  %0 = param 0 : float  ; x\n"
        "  %1 = const 0.04 : float  ; F0\n"
        "  %2 = const 1.5 : float\n"
        "  %3 = const 1 : float\n"
        "  %4 = sub %3, %1 : float\n"
        "  %5 = mul %4, %0 : float\n"
        "  %6 = add %5, %2 : float\n"
        "  return %6\n");
}

TEST_CASE("live_nodes_test: the nodes the result reaches, itself included, and no others") {
  ir::Module m = module_of(&dead);
  const ir::Graph& g = m.at(0).graph;
  auto ops_marked = [&](const std::vector<char>& marks, char mark) {
    std::vector<std::string> ops;
    for (ir::NodeId id = 0; id < g.size(); ++id)
      if (marks[id] == mark) ops.emplace_back(ir::op_info(g.node(id).op).name);
    std::sort(ops.begin(), ops.end());
    return ops;
  };
  const std::vector<char> live = ir::live_nodes(g, m.at(0).result);
  REQUIRE(live.size() == g.size());
  CHECK(ops_marked(live, 1) == std::vector<std::string>{"Add", "Const", "Param"});
  CHECK(ops_marked(live, 0) == std::vector<std::string>{"Const", "Mul", "Sqrt"});
  // From an inner node, through two levels (sqrt(x) * 7 reaches x): what it reaches, nothing after it.
  for (ir::NodeId id = 0; id < g.size(); ++id)
    if (g.node(id).op == ir::Op::Mul)
      CHECK(ops_marked(ir::live_nodes(g, id), 1) == std::vector<std::string>{"Const", "Mul", "Param", "Sqrt"});
}

TEST_CASE("dce_pass_test: drops what the result does not reach, keeps parameters") {
  ir::Module m = module_of(&dead);
  CHECK(contains(ir::print_module(m), "sqrt"));
  CHECK(passes::DcePass().run(m) == passes::Status::Changed);
  CHECK(ir::print_module(m) ==
        "func f(float %x) -> float\n"
        "  %0 = param 0 : float  ; x\n"
        "  %1 = const 1 : float\n"
        "  %2 = add %0, %1 : float\n"
        "  return %2\n");
  CHECK(passes::DcePass().run(m) == passes::Status::Unchanged);
}

TEST_CASE("cse_pass_test: nodes that folding makes equal are merged, CSE then finds nothing left") {
  // (x * 1) * (x * 1) + x * x: folding x * 1 → x rebuilds through Graph::make, which hash-conses, so both
  // products become one node; CsePass's rebuild confirms there is nothing more to merge.
  ir::Module m = module_of(+[](Float x) { return (x * 1) * (x * 1) + x * x; });
  passes::ConstFoldPass().run(m);
  passes::DcePass().run(m);
  CHECK(ir::print_module(m) ==
        "func f(float %x) -> float\n"
        "  %0 = param 0 : float  ; x\n"
        "  %1 = mul %0, %0 : float\n"
        "  %2 = add %1, %1 : float\n"
        "  return %2\n");
  CHECK(passes::CsePass().run(m) == passes::Status::Unchanged);
}

TEST_CASE("dependency_closure_test: a term's helpers come before it, unused helpers are left out") {
  auto terms = spec::terms_in_profile(spec::Profile::Ue4);
  spec::TracedModule tm = spec::trace_terms(terms);
  auto name_of = [&](uint32_t f) { return tm.module.at(f).key(); };
  auto blinn = spec::find_terms(spec::Profile::Ue4, "D_Blinn");
  size_t k = std::find(terms.begin(), terms.end(), blinn[0]) - terms.begin();
  std::vector<std::string> names;
  for (uint32_t f : passes::dependency_closure(tm.module, {tm.term_functions[k]})) names.push_back(name_of(f));
  CHECK(names ==
        std::vector<std::string>{"ClampedPow(float,float)", "PhongShadingPow(float,float)", "D_Blinn(float,float)"});
}
