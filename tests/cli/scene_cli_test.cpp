// tests/cli/scene_cli_test.cpp — `brdfgen emit --scene`: only the needed terms, manifest.json beside them,
// the subset compiling (GLSL with glslang, C++ with the compiler) for every sample scene, and bad scenes
// and profiles as one line with exit status 2 and nothing written.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli_process.h"
#include "tests/support/test_support.h"
#include "verify/device/shader_compiler.h"

using namespace brdf;
using test::brdfgen;
using test::has;
namespace fs = std::filesystem;

namespace {
std::string scene(const std::string& name) { return test::source_path("tests/fixtures/scenes/" + name); }
}  // namespace

TEST_CASE("scene_cli_test: emit --scene writes only the needed terms and manifest.json beside them") {
  test::TempDir dir;
  const std::string out = dir.path.string() + "/";
  auto r = brdfgen({"emit", "--scene", scene("CompareSheen.gltf"), "--target", "glsl,cpp", "-o", out});
  CHECK(r.status == 0);
  CHECK(r.output.find("profile unreal (ue5): 6 terms needed") != std::string::npos);
  const std::string glsl = test::read_file(out + "brdf.glsl");
  for (const char* needed :
       {"D_Charlie(", "Vis_Charlie(", "D_GGX(", "Vis_SmithJointApprox(", "F_Schlick(", "Diffuse_Lambert("})
    CHECK_MESSAGE(glsl.find(needed) != std::string::npos, needed);
  for (const char* not_needed : {"D_GGXaniso(", "Vis_SmithJointAniso(", "D_Beckmann(", "Diffuse_Burley("})
    CHECK_MESSAGE(glsl.find(not_needed) == std::string::npos, not_needed);
  const auto manifest = nlohmann::json::parse(test::read_file(out + "manifest.json"));
  CHECK(manifest["materials"].size() == 2);
  CHECK(manifest["materials"][1]["lobes"] == nlohmann::json::parse(R"(["core", "sheen"])"));
  CHECK(fs::exists(out + "brdf.h"));
}

TEST_CASE("scene_cli_test: a scene without sheen or anisotropy emits neither pair") {
  test::TempDir dir;
  const std::string out = (dir.path / "brdf.glsl").string();
  auto r = brdfgen({"emit", "--scene", scene("ClearCoatTest.gltf"), "--target", "glsl", "-o", out});
  CHECK(r.status == 0);
  const std::string glsl = test::read_file(out);
  CHECK(glsl.find("D_Charlie(") == std::string::npos);
  CHECK(glsl.find("D_GGXaniso(") == std::string::npos);
  CHECK(glsl.find("D_GGX(") != std::string::npos);
  CHECK(fs::exists(dir.path / "manifest.json"));  // beside the one file
}

TEST_CASE("scene_cli_test: bad scene, bad profile, unknown role: one line, exit 2, nothing written") {
  test::TempDir dir;
  const std::string bad = (dir.path / "bad.gltf").string();
  std::ofstream(bad) << "{\"asset\": {\"version\": \"2.0\"},\n \"materials\": [{\"pbrMetallicRoughness\": "
                        "{\"metallicFactor\": 2}}]}";
  const std::string profile = (dir.path / "p.json").string();
  std::ofstream(profile) << "{\"api\": \"ue5\", \"roles\": {\"sheen.Q\": \"D_Charlie\"}}";
  const std::string out = (dir.path / "out").string() + "/";
  auto r = brdfgen({"emit", "--scene", bad, "-o", out});
  CHECK(r.status == 2);
  CHECK(r.output ==
        "brdfgen: error: " + bad +
            ":2:42: materials[0].pbrMetallicRoughness.metallicFactor: 2 is outside glTF's valid range [0, 1]\n");
  r = brdfgen({"emit", "--scene", scene("Avocado.gltf"), "--profile", profile, "-o", out});
  CHECK(r.status == 2);
  CHECK(r.output.rfind("brdfgen: error: " + profile + ":1:26: roles.sheen.Q: unknown role 'sheen.Q'", 0) == 0);
  // A profile file without a name is named by its stem in messages. (A name no build will have: D_GGXalpha
  // and the other glTF terms arrive with the gltf API.)
  const std::string later = (dir.path / "later.json").string();
  std::ofstream(later) << R"({"api": "ue5", "roles": {"diffuse": "Diffuse_Lambert", "D": "D_NotInTheSpec",
    "visibility": "Vis_SmithJoint", "fresnel": "F_Schlick"}})";
  r = brdfgen({"emit", "--scene", scene("Avocado.gltf"), "--profile", later, "-o", out});
  CHECK(r.status == 2);
  CHECK(r.output == "brdfgen: error: profile later: term 'D_NotInTheSpec' (D) is not in this build's ue5 profile\n");
  const std::string ue9 = (dir.path / "ue9.json").string();
  std::ofstream(ue9) << R"({"api": "ue9", "roles": {"diffuse": "Diffuse_Lambert", "D": "D_GGX",
    "visibility": "Vis_SmithJoint", "fresnel": "F_Schlick"}})";
  r = brdfgen({"emit", "--scene", scene("Avocado.gltf"), "--profile", ue9, "-o", out});
  CHECK(r.status == 2);
  CHECK(r.output == "brdfgen: error: profile ue9: 'ue9' is not an API profile of this build\n");
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("scene_cli_test: every sample scene's subset compiles: GLSL to valid SPIR-V, C++ with -Werror") {
  for (const char* name :
       {"AnisotropyBarnLamp.gltf", "AnisotropyStrengthTest.gltf", "Avocado.gltf", "ClearCoatTest.gltf",
        "CompareIor.gltf", "CompareRoughness.gltf", "CompareSheen.gltf", "CompareSpecular.gltf"}) {
    CAPTURE(name);
    test::TempDir dir;
    const std::string out = dir.path.string() + "/";
    REQUIRE(brdfgen({"emit", "--scene", scene(name), "--target", "glsl,cpp", "-o", out}).status == 0);
    // glslang parses and checks every function (it drops uncalled ones only when it writes SPIR-V).
    const std::string glsl = test::read_file(out + "brdf.glsl") + "\nlayout(local_size_x = 1) in;\nvoid main() {}\n";
    std::vector<uint32_t> spirv;
    REQUIRE_NOTHROW(spirv = verify::compile_to_spirv(glsl, verify::ShaderLanguage::Glsl, name));
    CHECK(verify::validate_spirv(spirv) == std::nullopt);
    std::ofstream(out + "main.cpp") << "#include \"brdf.h\"\nint main() { return 0; }\n";
    const verify::ProcessResult cxx =
        verify::run_process({BRDFGEN_CXX_COMPILER, "-std=c++17", "-Wall", "-Wextra", "-Werror", "-ffp-contract=off",
                             "-fsyntax-only", out + "main.cpp"});
    CHECK_MESSAGE(cxx.status == 0, cxx.output);
  }
}

TEST_CASE("scene_cli_test: verify --scene checks only the needed terms, over the scene's roughness and colours") {
  test::TempDir dir;
  const std::string json = (dir.path / "v.json").string();
  auto r = brdfgen({"verify", "--scene", scene("CompareSheen.gltf"), "--samples", "2048", "--json", json});
  CAPTURE(r.output);
  CHECK(r.status == 0);
  CHECK(r.output.find("profile unreal (ue5): 6 terms needed") != std::string::npos);
  const auto j = nlohmann::json::parse(test::read_file(json));  // one run: the run itself
  CHECK(j["profile"] == "ue5");
  std::vector<std::string> terms;
  for (const auto& t : j["terms"]) terms.push_back(t["term"]);
  CHECK(terms == std::vector<std::string>{"Diffuse_Lambert(float3)", "D_GGX(float,float)", "D_Charlie(float,float)",
                                          "Vis_SmithJointApprox(float,float,float)", "Vis_Charlie(float,float,float)",
                                          "F_Schlick(float3,float)", "F_Schlick(float3,float3,float)"});
  // Both materials have roughness 0.75 and no metallic-roughness texture: every in-domain D_GGX sample has
  // a2 = 0.75^4 (0x3ea20000), and the reproducer names the scene, not the API.
  const auto& d_ggx = j["terms"][1]["backends"];
  bool seen = false;
  for (const auto& b : d_ggx) {
    const std::string line = b["in_domain"]["worst_to_exact"];
    if (line.empty()) continue;
    seen = true;
    CHECK(line.find("a2=0x3ea20000 ") != std::string::npos);
    CHECK(line.find("brdfgen verify --scene " + scene("CompareSheen.gltf") + " --profile unreal --terms D_GGX") !=
          std::string::npos);
  }
  CHECK(seen);
  // Both materials are dielectrics of ior 1.5 (metallic 0): every in-domain F0 channel is one of the two
  // floats around 0.04 (0x3d23d70a, 0x3d23d70b) and F90 is 1 (specular 1).
  for (size_t k : {5, 6}) {
    CAPTURE(j["terms"][k]["term"]);
    const std::string line = j["terms"][k]["backends"][0]["in_domain"]["worst_to_exact"];
    REQUIRE_FALSE(line.empty());
    const std::string f0 = k == 5 ? "SpecularColor" : "F0";
    for (const char* c : {".x=", ".y=", ".z="}) {
      const size_t at = line.find(f0 + c);
      REQUIRE(at != std::string::npos);
      const std::string bits = line.substr(at + f0.size() + 3, 10);
      CHECK((bits == "0x3d23d70a" || bits == "0x3d23d70b"));
    }
    if (k == 6) CHECK(line.find("F90.x=0x3f800000 (1) F90.y=0x3f800000 (1) F90.z=0x3f800000 (1)") != std::string::npos);
  }
}

TEST_CASE("scene_cli_test: verify --scene refuses --api and a term the scene does not need") {
  auto r = brdfgen({"verify", "--scene", scene("CompareSheen.gltf"), "--terms", "D_Beckmann"});
  CHECK(r.status == 2);
  CHECK(r.output.find("--terms: the scene does not need 'D_Beckmann'") != std::string::npos);
  auto r2 = brdfgen({"verify", "--scene", scene("CompareSheen.gltf"), "--api", "ue4"});
  CHECK(r2.status == 2);
  CHECK(r2.output.find("--api excludes --scene") != std::string::npos);
}

TEST_CASE("scene_cli_test: the gltf and filament profiles emit their own sheen terms for a sheen scene") {
  for (const auto& [profile, sheen_v] : {std::pair{"gltf", "V_Sheen("}, std::pair{"filament", "V_Neubelt("}}) {
    CAPTURE(profile);
    test::TempDir dir;
    const std::string out = (dir.path / "brdf.glsl").string();
    auto r =
        brdfgen({"emit", "--scene", scene("CompareSheen.gltf"), "--profile", profile, "--target", "glsl", "-o", out});
    CHECK(r.status == 0);
    const std::string glsl = test::read_file(out);
    CHECK(glsl.find("Diffuse_Lambert(") != std::string::npos);
    CHECK(glsl.find("D_CharlieSheen(") != std::string::npos);
    CHECK(glsl.find(sheen_v) != std::string::npos);
    CHECK(glsl.find("D_Charlie(") == std::string::npos);  // Unreal's sheen terms are not these profiles'
  }
}

TEST_CASE("scene_cli_test: every sample scene's needed terms verify on lavapipe (verify --scene)") {
  for (const auto& entry : fs::directory_iterator(test::source_path("tests/fixtures/scenes"))) {
    if (entry.path().extension() != ".gltf") continue;
    CAPTURE(entry.path().filename().string());
    auto r = brdfgen({"verify", "--scene", entry.path().string(), "--samples", "1024"});
    CAPTURE(r.output);
    CHECK(r.status == 0);
    CHECK(r.output.find(" 0 failed") != std::string::npos);
  }
}
