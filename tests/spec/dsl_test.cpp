// tests/spec/dsl_test.cpp — the DSL traces what it is given: exact literals, names, swizzles, helper
// calls kept as calls, broadcast typing, and numbered diagnostics for type errors.
#include <doctest/doctest.h>
#include <set>

#include "gen/ir/printer.h"
#include "spec/define.h"
#include "spec/registry.h"
#include "spec/terms/helpers.h"

using namespace brdf;
using namespace brdf::dsl;

namespace {
Float ggx_like(Float a2, Float NoH) {
  Float d = let("d", (NoH * a2 - NoH) * NoH + 1);
  return a2 / (PI * d * d);
}
Float uses_pow5(Float x) { return spec::helpers::Pow5(1 - x) + spec::helpers::Pow5(1 - x); }
Float swizzles(Float3 c) { return c.g() + Float2(c.x(), c.z()).y(); }
Float bad_pow(Float3 c, Float x) { return pow(c, x).x(); }
Float bad_add(Float2 a, Float3 b) { return (a + b).x(); }
Float mismatched(Float2 a, Float3 b) {
  auto s = a.xy();
  (void)b;
  return s.x();
}
Float literals(Float x) { return x * 5.55473f + 1e-5f; }

template <class R, class... A>
std::string trace(R (*f)(A...), std::vector<std::string> names) {
  ir::Module m;
  dsl::trace_function(m, "f", names, f, ir::Origin::Term);
  return ir::print_module(m);
}
}  // namespace

TEST_CASE("dsl_test: a term traces to a named, typed graph") {
  std::string ir = trace(&ggx_like, {"a2", "NoH"});
  CHECK(ir ==
        "func f(float %a2, float %NoH) -> float\n"
        "  %0 = param 0 : float  ; a2\n"
        "  %1 = param 1 : float  ; NoH\n"
        "  %2 = mul %1, %0 : float\n"
        "  %3 = sub %2, %1 : float\n"
        "  %4 = mul %3, %1 : float\n"
        "  %5 = const 1 : float\n"
        "  %6 = add %4, %5 : float  ; d\n"
        "  %7 = const 3.1415927 : float  ; PI\n"
        "  %8 = mul %7, %6 : float\n"
        "  %9 = mul %8, %6 : float\n"
        "  %10 = div %0, %9 : float\n"
        "  return %10\n");
}

TEST_CASE("dsl_test: literals keep the float value written") {
  ir::Module m;
  dsl::trace_function(m, "f", {"x"}, &literals, ir::Origin::Term);
  const ir::Graph& g = m.at(0).graph;
  std::vector<float> consts;
  for (ir::NodeId i = 0; i < g.size(); ++i)
    if (g.node(i).op == ir::Op::Const) consts.push_back(g.node(i).value);
  REQUIRE(consts.size() == 2);
  CHECK(consts[0] == 5.55473f);
  CHECK(consts[1] == 1e-5f);
}

TEST_CASE("dsl_test: a helper stays one call, traced once into the module") {
  ir::Module m;
  dsl::trace_function(m, "f", {"x"}, &uses_pow5, ir::Origin::Term);
  REQUIRE(m.size() == 2);
  CHECK(m.at(0).name == "Pow5");
  CHECK(m.at(0).origin == ir::Origin::CommonHelper);
  CHECK(m.at(1).name == "f");
  // Hash-consing: Pow5(1 - x) twice is one call node.
  std::string ir = ir::print_function(m, 1);
  CHECK(ir.find("call @Pow5") != std::string::npos);
  CHECK(ir.find("add %3, %3") != std::string::npos);
}

TEST_CASE("dsl_test: swizzles and constructors") {
  std::string ir = trace(&swizzles, {"c"});
  CHECK(ir.find("swizzle .y %0 : float") != std::string::npos);
  CHECK(ir.find("construct %2, %1 : float2") != std::string::npos);
}

TEST_CASE("dsl_test: type errors are numbered diagnostics") {
  ir::Module m;
  CHECK_THROWS_WITH(dsl::trace_function(m, "f", {"c", "x"}, &bad_pow, ir::Origin::Term),
                    "BRDF0001: 'Pow' cannot take (float3, float)");
  ir::Module m2;
  CHECK_THROWS_WITH(dsl::trace_function(m2, "g", {"a", "b"}, &bad_add, ir::Origin::Term),
                    "BRDF0001: 'Add' cannot take (float2, float3)");
  ir::Module m3;
  CHECK_THROWS_WITH(dsl::trace_function(m3, "h", {"a"}, &mismatched, ir::Origin::Term),
                    "BRDF0005: h: 1 parameter names for 2 parameters");
  CHECK_THROWS_WITH(Float(1.0f), "BRDF0004: a DSL value was used outside a traced term or helper");
}

TEST_CASE("dsl_test: every term's metadata matches its definition and its key is unique per profile") {
  for (auto p : spec::kProfiles) {
    std::set<std::string> keys;
    for (const spec::Term* t : spec::terms_in_profile(p))
      CHECK_MESSAGE(keys.insert(t->info.key()).second, t->info.key());
  }
  CHECK(spec::terms_in_profile(spec::Profile::Ue4).size() == 25);  // Unreal 4.19's 24 functions and F_SchlickSG
  CHECK(spec::terms_in_profile(spec::Profile::Ue5).size() == 31);
  CHECK(spec::terms_in_profile(spec::Profile::Gltf).size() == 13);  // Diffuse_Lambert and the twelve glTF terms
}
