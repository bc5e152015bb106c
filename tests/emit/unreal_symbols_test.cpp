// tests/emit/unreal_symbols_test.cpp — the ue4 unreal-frame .ush is a whole-file drop-in for Unreal 4.19's
// BRDF.ush: its top-level symbols (function definitions and global declarations, read from the text)
// hold every one of Unreal's, with Unreal's parameter names, so Unreal's shaders that include BRDF.ush and
// call EnvBRDF or read PreIntegratedGF still find them.
#include <doctest/doctest.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "emit/emit.h"
#include "spec/registry.h"

using namespace brdf;

namespace {

// Unreal 4.19's BRDF.ush: its 24 functions and its 2 resources (the globals EnvBRDF samples).
const std::vector<std::string> kUnrealFunctions = {"Diffuse_Lambert",
                                                   "Diffuse_Burley",
                                                   "Diffuse_OrenNayar",
                                                   "Diffuse_Gotanda",
                                                   "D_Blinn",
                                                   "D_Beckmann",
                                                   "D_GGX",
                                                   "D_GGXaniso",
                                                   "Vis_Implicit",
                                                   "Vis_Neumann",
                                                   "Vis_Kelemen",
                                                   "Vis_Schlick",
                                                   "Vis_Smith",
                                                   "Vis_SmithJointApprox",
                                                   "F_None",
                                                   "F_Schlick",
                                                   "F_Fresnel",
                                                   "EnvBRDF",
                                                   "EnvBRDFApprox",
                                                   "EnvBRDFApproxNonmetal",
                                                   "D_InvBlinn",
                                                   "D_InvBeckmann",
                                                   "D_InvGGX",
                                                   "Vis_Cloth"};
const std::vector<std::pair<std::string, std::string>> kUnrealGlobals = {{"Texture2D", "PreIntegratedGF"},
                                                                         {"SamplerState", "PreIntegratedGFSampler"}};

struct Symbol {
  enum Kind { Function, Global } kind;
  std::string type;  // the declared type (a function's result type)
  std::string name;
  std::vector<std::string> params;  // a function's parameter names
};

// "float3 EnvBRDF" -> {"float3", "EnvBRDF"}: the last two words of a declarator (qualifiers before).
std::pair<std::string, std::string> type_and_name(const std::string& text) {
  std::vector<std::string> words;
  std::string w;
  for (char c : text + " ") {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      w += c;
    } else if (!w.empty()) {
      words.push_back(w);
      w.clear();
    }
  }
  if (words.empty()) return {};
  return {words.size() > 1 ? words[words.size() - 2] : "", words.back()};
}

// The top-level symbols of HLSL |text|: comments and preprocessor lines dropped, then each statement at
// brace depth 0 ends at ';' (a global: the name before any '=') or at '{' (a function: the name before
// '(', its parameters' names between the parentheses, its body skipped).
std::vector<Symbol> top_level_symbols(const std::string& text) {
  std::string code;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "//") == 0 || (text[i] == '#' && (i == 0 || text[i - 1] == '\n'))) {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
    } else if (text.compare(i, 2, "/*") == 0) {
      i = text.find("*/", i) + 1;
    }
    code += text[i];
  }
  std::vector<Symbol> out;
  std::string statement;
  int depth = 0;
  for (char c : code) {
    if (depth > 0) {
      depth += c == '{' ? 1 : c == '}' ? -1 : 0;
      continue;
    }
    if (c == ';') {
      auto [type, name] = type_and_name(statement.substr(0, statement.find('=')));
      if (!name.empty()) out.push_back({Symbol::Global, type, name, {}});
      statement.clear();
    } else if (c == '{') {
      const size_t open = statement.find('('), close = statement.rfind(')');
      auto [type, name] = type_and_name(statement.substr(0, open));
      Symbol f{Symbol::Function, type, name, {}};
      std::string list = statement.substr(open + 1, close - open - 1) + ",";
      for (size_t at = 0, comma; (comma = list.find(',', at)) != std::string::npos; at = comma + 1)
        if (std::string p = type_and_name(list.substr(at, comma - at)).second; !p.empty()) f.params.push_back(p);
      out.push_back(f);
      statement.clear();
      depth = 1;
    } else {
      statement += c;
    }
  }
  return out;
}

const Symbol* find(const std::vector<Symbol>& symbols, Symbol::Kind kind, const std::string& name) {
  auto it =
      std::find_if(symbols.begin(), symbols.end(), [&](const Symbol& s) { return s.kind == kind && s.name == name; });
  return it == symbols.end() ? nullptr : &*it;
}

// The names of Unreal 4.19's BRDF.ush that |ush| does not declare (globals also need Unreal's type).
std::vector<std::string> missing_unreal_symbols(const std::string& ush) {
  const std::vector<Symbol> symbols = top_level_symbols(ush);
  std::vector<std::string> missing;
  for (const std::string& name : kUnrealFunctions)
    if (!find(symbols, Symbol::Function, name)) missing.push_back(name);
  for (const auto& [type, name] : kUnrealGlobals)
    if (const Symbol* s = find(symbols, Symbol::Global, name); !s || s->type != type) missing.push_back(name);
  return missing;
}

std::string ue4_unreal_ush(const std::vector<const spec::Term*>& terms) {
  return emit::emit_terms(terms, {emit::Target::Hlsl, spec::Profile::Ue4, emit::Frame::Unreal, false});
}

}  // namespace

TEST_CASE("unreal_symbols_test: the reader lists functions, their parameters and globals") {
  const std::vector<Symbol> s = top_level_symbols(
      "// float Commented(float x) { }\n#ifndef G\nstatic const float PI = 3.14;\nTexture2D T;\n"
      "/* SamplerState Hidden; */\nfloat3 F(float3 A, float B)\n{\n\tif (B) { return A; }\n\treturn A;\n}\n");
  REQUIRE(s.size() == 3);
  CHECK((s[0].kind == Symbol::Global && s[0].type == "float" && s[0].name == "PI"));
  CHECK((s[1].kind == Symbol::Global && s[1].type == "Texture2D" && s[1].name == "T"));
  CHECK((s[2].kind == Symbol::Function && s[2].type == "float3" && s[2].name == "F"));
  CHECK(s[2].params == std::vector<std::string>{"A", "B"});
}

TEST_CASE("unreal_symbols_test: the ue4 unreal-frame .ush declares every symbol of Unreal 4.19's BRDF.ush") {
  const std::string ush = ue4_unreal_ush(spec::terms_in_profile(spec::Profile::Ue4));
  CHECK(missing_unreal_symbols(ush) == std::vector<std::string>{});
  const std::vector<Symbol> symbols = top_level_symbols(ush);
  // Unreal's parameters, as its other shaders pass them: EnvBRDF( GBuffer.SpecularColor, GBuffer.Roughness, NoV ).
  const Symbol* env = find(symbols, Symbol::Function, "EnvBRDF");
  REQUIRE(env);
  CHECK(env->params == std::vector<std::string>{"SpecularColor", "Roughness", "NoV"});
  CHECK(find(symbols, Symbol::Function, "D_GGXaniso")->params ==
        std::vector<std::string>{"RoughnessX", "RoughnessY", "NoH", "H", "X", "Y"});
  // Declared once each, before EnvBRDF (HLSL needs a global declared before its use).
  auto at = [&](const std::string& name) {
    return std::find_if(symbols.begin(), symbols.end(), [&](const Symbol& s) { return s.name == name; }) -
           symbols.begin();
  };
  CHECK(at("PreIntegratedGF") < at("EnvBRDF"));
  CHECK(at("PreIntegratedGFSampler") < at("EnvBRDF"));
  CHECK(std::count_if(symbols.begin(), symbols.end(), [](const Symbol& s) { return s.name == "PreIntegratedGF"; }) ==
        1);
}

// What a user met before EnvBRDF was a term: the same file without it lacks exactly Unreal's three.
TEST_CASE("unreal_symbols_test: without EnvBRDF the file misses EnvBRDF and both resources") {
  std::vector<const spec::Term*> terms = spec::terms_in_profile(spec::Profile::Ue4);
  std::erase_if(terms, [](const spec::Term* t) { return t->info.name == "EnvBRDF"; });
  CHECK(missing_unreal_symbols(ue4_unreal_ush(terms)) ==
        std::vector<std::string>{"EnvBRDF", "PreIntegratedGF", "PreIntegratedGFSampler"});
}
