// tests/cli/cli_test.cpp — the brdfgen command line as a user meets it: one-line errors with their
// documented exit statuses, no partial or damaged files, --help and --version.
#include <doctest/doctest.h>
#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli_process.h"
#include "tests/support/test_support.h"

using namespace brdf;
using test::brdfgen;
using test::has;
namespace fs = std::filesystem;

namespace {
int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

using test::TempDir;
}  // namespace

TEST_CASE("cli_test: an unknown term names the closest terms, exits 2 and writes nothing") {
  TempDir dir;
  auto r = brdfgen({"emit", "--target", "hlsl", "--terms", "D_GGXX", "-o", (dir.path / "x.ush").string()});
  CHECK(r.status == 2);
  CHECK(lines(r.output) == 1);
  CHECK(r.output == "brdfgen: error: unknown term 'D_GGXX'; closest: D_GGX, D_InvGGX, D_Blinn\n");
  CHECK(fs::is_empty(dir.path));
}

TEST_CASE("cli_test: a term of the other profile says which profile has it") {
  auto r = brdfgen({"emit", "--terms", "Vis_SmithJoint"});
  CHECK(r.status == 2);
  CHECK(r.output == "brdfgen: error: term 'Vis_SmithJoint' is not in the ue4 profile (it is in ue5: use --api ue5)\n");
}

TEST_CASE("cli_test: unknown target, profile and frame are one-line errors with status 2") {
  auto t = brdfgen({"emit", "--target", "metal"});
  CHECK(t.status == 2);
  CHECK(t.output ==
        "brdfgen: error: --target: unknown value 'metal' (expected hlsl, glsl or cpp) (see brdfgen --help)\n");
  auto p = brdfgen({"emit", "--api", "ue3"});
  CHECK(p.status == 2);
  CHECK(p.output == "brdfgen: error: --api: unknown value 'ue3' (expected ue4, ue5 or gltf) (see brdfgen --help)\n");
  auto f = brdfgen({"emit", "--frame", "godot"});
  CHECK(f.status == 2);
  CHECK(f.output ==
        "brdfgen: error: --frame: unknown value 'godot' (expected unreal or standalone) (see brdfgen --help)\n");
  auto o = brdfgen({"emit", "--no-such-option"});
  CHECK(o.status == 2);
  CHECK(lines(o.output) == 1);
  CHECK(o.output.find("--no-such-option") != std::string::npos);
}

TEST_CASE("cli_test: an unwritable output exits 4, leaves no partial file and keeps what was there") {
  TempDir dir;
  fs::path missing = dir.path / "no" / "such" / "dir" / "brdf.ush";
  auto r = brdfgen({"emit", "-o", missing.string()});
  CHECK(r.status == 4);
  CHECK(lines(r.output) == 1);
  CHECK(r.output.find("cannot write " + missing.string()) != std::string::npos);

  // A read-only directory: the existing file there must be untouched and no temp file left behind.
  fs::path ro = dir.path / "ro";
  fs::create_directory(ro);
  std::ofstream(ro / "brdf.ush") << "precious";
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  bool root = ::geteuid() == 0;  // root ignores directory permissions: check with a file in the way instead
  if (!root) {
    auto w = brdfgen({"emit", "-o", (ro / "brdf.ush").string()});
    CHECK(w.status == 4);
  }
  fs::permissions(ro, fs::perms::owner_all);
  // A directory where the file should go cannot be replaced by a file: rename fails, nothing changes.
  fs::create_directory(dir.path / "taken.ush");
  std::ofstream(dir.path / "taken.ush" / "keep") << "keep";
  auto d = brdfgen({"emit", "--target", "hlsl,glsl", "-o", (dir.path / "taken.ush" / "keep").string()});
  CHECK(d.status == 4);
  CHECK(test::read_file((dir.path / "taken.ush" / "keep").string()) == "keep");
  CHECK(test::read_file((ro / "brdf.ush").string()) == "precious");
  for (auto& e : fs::recursive_directory_iterator(dir.path))
    CHECK_MESSAGE(e.path().string().find(".tmp-brdfgen-") == std::string::npos, e.path().string());
}

TEST_CASE("cli_test: emit of several targets into a directory reports each file") {
  TempDir dir;
  auto r = brdfgen({"emit", "--target", "hlsl,glsl,cpp", "-o", dir.path.string()});
  CHECK(r.status == 0);
  for (const char* f : {"brdf.ush", "brdf.glsl", "brdf.h"}) {
    CHECK(fs::exists(dir.path / f));
    CHECK(r.output.find((dir.path / f).string()) != std::string::npos);
  }
  CHECK(test::read_file((dir.path / "brdf.ush").string()) ==
        test::read_file(test::source_path("tests/golden/ue4_unreal.ush")));
}

TEST_CASE("cli_test: --help on every subcommand, --version, list") {
  auto v = brdfgen({"--version"});
  CHECK(v.status == 0);
  CHECK(v.output == "brdfgen " BRDFGEN_VERSION_STRING "\n");
  for (const char* sub : {"emit", "list"}) {
    auto h = brdfgen({sub, "--help"});
    CHECK(h.status == 0);
    CHECK(h.output.find("Usage") != std::string::npos);
  }
  auto e = brdfgen({"emit", "--help"});
  CHECK(e.output.find("--precise") != std::string::npos);
  auto l = brdfgen({"list"});
  CHECK(l.status == 0);
  CHECK(l.output.find("float D_GGX(float Roughness, float NoH)") != std::string::npos);
  CHECK(l.output.find("float D_GGX(float a2, float NoH)") != std::string::npos);
  auto none = brdfgen({});
  CHECK(none.status == 2);
}

TEST_CASE("cli_test: --api gltf: emit's HLSL is standalone by default, list and errors name the profile") {
  TempDir dir;
  auto e = brdfgen({"emit", "--api", "gltf", "--target", "hlsl,glsl,cpp", "-o", dir.path.string()});
  CHECK(e.status == 0);
  CHECK(lines(e.output) == 3);
  CHECK(e.output.find("(13 terms, ") != std::string::npos);
  for (const char* f : {"brdf.ush:gltf_standalone.ush", "brdf.glsl:gltf.glsl", "brdf.h:gltf.h"}) {
    const std::string pair = f, out = pair.substr(0, pair.find(':')), golden = pair.substr(pair.find(':') + 1);
    CAPTURE(out);
    CHECK(test::read_file((dir.path / out).string()) == test::read_file(test::source_path("tests/golden/" + golden)));
  }
  auto unreal = brdfgen({"emit", "--api", "gltf", "--frame", "unreal", "--terms", "Fd_Wrap"});
  CHECK(unreal.status == 0);
  CHECK(unreal.output.find("api profile gltf, frame unreal.") != std::string::npos);
  CHECK(unreal.output.find("float Square(") == std::string::npos);  // Common.ush's, in that frame
  auto l = brdfgen({"list", "--api", "gltf"});
  CHECK(l.status == 0);
  CHECK(lines(l.output) == 14);  // the header, Diffuse_Lambert and the twelve glTF terms
  CHECK(l.output.find("visibility   gltf     float V_Sheen(float NoL, float NoV, float sheenRoughness)") !=
        std::string::npos);
  auto wrong = brdfgen({"emit", "--api", "ue5", "--terms", "V_Sheen"});
  CHECK(wrong.status == 2);
  CHECK(wrong.output == "brdfgen: error: term 'V_Sheen' is not in the ue5 profile (it is in gltf: use --api gltf)\n");
  auto bad = brdfgen({"list", "--api", "ue6"});
  CHECK(bad.status == 2);
  CHECK(bad.output.find("unknown value 'ue6' (expected ue4, ue5 or gltf)") != std::string::npos);
}

TEST_CASE("cli_test: verify writes JSON and JUnit, and exits 0 when every check passes") {
  TempDir dir;
  std::string json = (dir.path / "r.json").string(), junit = (dir.path / "r.xml").string();
  auto r = brdfgen({"verify", "--terms", "D_GGX", "--samples", "256", "--json", json, "--junit", junit});
  CHECK(r.status == 0);
  CHECK(r.output.find("1 terms: 1 passed, 0 failed") != std::string::npos);
  std::string j = test::read_file(json);
  CHECK(j.find("\"term\": \"D_GGX(float,float)\"") != std::string::npos);
  std::string x = test::read_file(junit);
  CHECK(x.find("tests=\"12\" failures=\"0\" skipped=\"0\"") != std::string::npos);
  CHECK(x.find("<testcase classname=\"D_GGX(float,float)\" name=\"hlsl/exact-op\"/>") != std::string::npos);
  CHECK(x.find("<testcase classname=\"D_GGX(float,float)\" name=\"glsl/pinned/emitted\"/>") != std::string::npos);
}

TEST_CASE("cli_test: verify --api ue4,ue5 runs both profiles, verifies a shared term once, one JSON and JUnit") {
  TempDir dir;
  std::string json = (dir.path / "r.json").string(), junit = (dir.path / "r.xml").string();
  auto r = brdfgen(
      {"verify", "--api", "ue4,ue5", "--terms", "Vis_Kelemen", "--samples", "256", "--json", json, "--junit", junit});
  CHECK(r.status == 0);
  CHECK(r.output.find("profile ue4") != std::string::npos);
  CHECK(r.output.find("profile ue5") != std::string::npos);
  CHECK(r.output.find("the ue4 run's result (the same code, not run again)") != std::string::npos);
  std::string j = test::read_file(json);
  CHECK(j.rfind("{\n  \"runs\": [", 0) == 0);
  CHECK(j.find("\"profile\": \"ue4\"") < j.find("\"profile\": \"ue5\""));
  CHECK(j.find("\"reused_from\": \"ue4\"") != std::string::npos);
  std::string x = test::read_file(junit);
  CHECK(x.find("<testsuites>") != std::string::npos);
  CHECK(x.find("<testsuite name=\"brdfgen verify ue4\" tests=\"12\" failures=\"0\" skipped=\"0\">") !=
        std::string::npos);
  CHECK(x.find("<testsuite name=\"brdfgen verify ue5\" tests=\"12\" failures=\"0\" skipped=\"0\">") !=
        std::string::npos);
  auto twice = brdfgen({"verify", "--api", "ue4,ue4"});
  CHECK(twice.status == 2);
  CHECK(twice.output == "brdfgen: error: --api names 'ue4' twice\n");
  auto unknown = brdfgen({"verify", "--api", "ue4,ue6"});
  CHECK(unknown.status == 2);
  CHECK(unknown.output ==
        "brdfgen: error: --api: unknown value 'ue6' (expected ue4, ue5 or gltf) (see brdfgen --help)\n");
}

TEST_CASE("cli_test: verify's environment and usage errors are one line with their statuses") {
  auto shard = brdfgen({"verify", "--shard", "3/2"});
  CHECK(shard.status == 2);
  CHECK(shard.output == "brdfgen: error: bad --shard '3/2' (expected I/N with 0 <= I < N)\n");
  auto device = brdfgen({"verify", "--terms", "D_GGX", "--samples", "16", "--device", "No Such GPU"});
  CHECK(device.status == 3);
  CHECK(lines(device.output) == 1);
  CHECK(device.output.find("No Such GPU") != std::string::npos);
  auto none = verify::run_process({"env", "VK_ICD_FILENAMES=/nonexistent.json", "VK_DRIVER_FILES=/nonexistent.json",
                                   BRDFGEN_CLI_PATH, "verify", "--terms", "D_GGX", "--samples", "16"});
  CHECK(none.status == 3);
  CHECK(lines(none.output) == 1);
  CHECK(none.output.find("no Vulkan driver found") != std::string::npos);
  auto list = brdfgen({"verify", "--list-devices"});
  CHECK(list.status == 0);
  CHECK(list.output.find("llvmpipe") != std::string::npos);
}

TEST_CASE("cli_test: verify --deviations: an unreadable or malformed file is one line with status 2") {
  TempDir dir;
  const std::string missing = (dir.path / "missing.json").string(), bad = (dir.path / "bad.json").string();
  auto none = brdfgen({"verify", "--terms", "D_GGX", "--samples", "16", "--deviations", missing});
  CHECK(none.status == 2);
  CHECK(none.output == "brdfgen: error: cannot read deviations file '" + missing + "': No such file or directory\n");
  std::ofstream(bad) << "{\"deviations\": [\n  {\"driver\": \"llvmpipe\" \"op\": \"exp2\"}\n]}\n";
  auto malformed = brdfgen({"verify", "--terms", "D_GGX", "--samples", "16", "--deviations", bad});
  CHECK(malformed.status == 2);
  CHECK(malformed.output == "brdfgen: error: " + bad +
                                ":2:28: invalid JSON: syntax error while parsing object - unexpected string literal; "
                                "expected '}'\n");
  std::ofstream(bad) << "{\"deviations\": [{\"driver\": \"llvmpipe\", \"op\": \"exp3\", \"range\": [0, 1], "
                        "\"excess_ulp\": 1, \"note\": \"\"}]}";
  auto op = brdfgen({"verify", "--terms", "D_GGX", "--samples", "16", "--deviations", bad});
  CHECK(op.status == 2);
  CHECK(op.output ==
        "brdfgen: error: " + bad + ": deviations[0].op: unknown op 'exp3' (ops with a deviation: exp, exp2)\n");
  // --list-devices shows what an entry compares: the driver name and the version read from driverInfo.
  auto list = brdfgen({"verify", "--list-devices"});
  CHECK(list.status == 0);
  CHECK(list.output.find("(driver llvmpipe, version 22.3.6) (default)\n") != std::string::npos);
}

TEST_CASE(
    "cli_test: verify waives lavapipe's known exp2 deviation by the built-in entry (exit 0) and fails without it (exit "
    "1)") {
  // --seed 2: F_SchlickSG's random sample 769195 (VoH = 0.008958461) meets lavapipe's exp2 beyond its bound
  // (bench/README.md section 6); the inputs of a seed are a prefix of those of more samples.
  TempDir dir;
  const std::string json = (dir.path / "r.json").string(), junit = (dir.path / "r.xml").string(),
                    file = (dir.path / "dev.json").string();
  const std::vector<std::string> run{"verify", "--terms", "F_SchlickSG", "--samples", "769196", "--seed", "2"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = run;
    args.insert(args.end(), extra.begin(), extra.end());
    return brdfgen(args);
  };
  auto waived = with({"--json", json, "--junit", junit, "--details"});
  CAPTURE(waived.output);
  CHECK(waived.status == 0);
  CHECK(waived.output.find("F_SchlickSG(float3,float)                    glsl/pinned/emitted      waived         0") !=
        std::string::npos);
  CHECK(
      waived.output.find("\nF_SchlickSG(float3,float) glsl/pinned/emitted: 1 samples waived\n  waived: brdfgen verify "
                         "--api ue4 --terms F_SchlickSG --seed 2: F_SchlickSG(float3,float) glsl/pinned/emitted sample "
                         "769195: ") != std::string::npos);
  CHECK(waived.output.find("| llvmpipe 22.3.6 exp2 x in [-0.099200636, -0.040409237]: up to 0.34 ULP beyond the bound "
                           "(built-in): Mesa 22.3.6") != std::string::npos);
  CHECK(waived.output.find("1 terms: 1 passed, 0 failed; 4 samples waived (known device deviations)") !=
        std::string::npos);
  const std::string j = test::read_file(json);
  CHECK(j.find("\"verdict\": \"waived\"") != std::string::npos);
  CHECK(j.find("\"sample\": 769195") != std::string::npos);
  CHECK(test::read_file(junit).find("tests=\"12\" failures=\"0\" skipped=\"4\">") != std::string::npos);
  // Without the built-in entries the same sample fails; a file's entries are added (here one for exp, which
  // F_SchlickSG does not use: the run lists it as applying to the device, and it waives nothing).
  std::ofstream(file) << "{\"deviations\": [{\"driver\": \"llvmpipe\", \"version\": {\"min\": \"22.3.6\"}, \"op\": "
                         "\"exp\", \"range\": [-0.1, -0.04], \"excess_ulp\": 0.34, \"note\": \"ours\"}]}";
  auto raw = with({"--no-builtin-deviations", "--deviations", file, "--json", json, "--details"});
  CHECK(raw.status == 1);
  CHECK(raw.output.find("glsl/pinned/emitted        FAIL         1") != std::string::npos);
  CHECK(raw.output.find("waived") == std::string::npos);
  // The default table: one line per term, its verdict and the waived (or failing) backend.
  auto brief = with({});
  CHECK(brief.output.find("F_SchlickSG(float3,float) waived  glsl/pinned/emitted ") != std::string::npos);
  auto brief_raw = with({"--no-builtin-deviations"});
  CHECK(brief_raw.output.find("F_SchlickSG(float3,float)   FAIL  glsl/pinned/emitted ") != std::string::npos);
  const nlohmann::json listed = nlohmann::json::parse(test::read_file(json))["deviations"];
  REQUIRE(listed.size() == 1);
  CHECK(listed[0]["op"] == "exp");
  CHECK(listed[0]["source"] == file);
}

TEST_CASE("cli_test: emit --exact-ops prints the software helpers, precise, and defines its own Unreal helpers") {
  auto r = brdfgen({"emit", "--target", "hlsl", "--frame", "unreal", "--exact-ops", "--terms", "D_Blinn,F_Schlick"});
  CHECK(r.status == 0);
  CHECK(r.output.find(", exact ops.") != std::string::npos);
  CHECK(r.output.find("float ExactPow(float x, float y)") != std::string::npos);
  CHECK(r.output.find("float ExactPow5(float x)") != std::string::npos);  // Unreal's Pow5 is not precise
  CHECK(r.output.find(" Pow5(") == std::string::npos);
  CHECK(r.output.find("pow(") == std::string::npos);
  CHECK(r.output.find("\tprecise float ") != std::string::npos);
}

// The expected half values are worked out by hand: 1e-5 / 2^-24 = 167.77, so the half is 168 * 2^-24 =
// 1.0013580322265625e-05, a subnormal (below 2^-14); ClampedPow's 1e-6 / 2^-24 = 16.78 gives 17 * 2^-24 =
// 1.0132789611816406e-06; PI = 3.14159274 lies between the halves 3.140625 and 3.142578125, nearer the first.
TEST_CASE("cli_test: list --precision fp16 names the constants that change in half, and how") {
  auto r = brdfgen({"list", "--precision", "fp16", "--api", "ue4"});
  CHECK(r.status == 0);
  auto line_of = [&](const std::string& key, const std::string& needle) {
    for (size_t at = 0; at < r.output.size();) {
      const size_t end = r.output.find('\n', at);
      const std::string line = r.output.substr(at, end - at);
      if (line.rfind(key, 0) == 0 && line.find(needle) != std::string::npos) return line;
      at = end == std::string::npos ? end : end + 1;
    }
    return std::string();
  };
  const std::string kelemen = line_of("Vis_Kelemen(float)", "1e-05");
  CHECK(kelemen.find("1.001358e-05") != std::string::npos);
  CHECK(kelemen.find("subnormal in half") != std::string::npos);
  const std::string blinn = line_of("D_Blinn(float,float)", "ClampedPow");
  CHECK(blinn.find("1.013279e-06") != std::string::npos);
  CHECK(blinn.find("subnormal in half") != std::string::npos);
  CHECK(line_of("D_GGX(float,float)", "PI 3.1415927").find("3.140625") != std::string::npos);
  CHECK(line_of("Vis_Implicit()", "").empty());  // no constant at all
  CHECK(r.output.find("constants change in half (round to nearest even)") != std::string::npos);
  auto bad = brdfgen({"list", "--precision", "fp8"});
  CHECK(bad.status == 2);
}

TEST_CASE("cli_test: verify of a term without parameters alone (Vis_Implicit): the C++ driver reads no input") {
  // Its driver once failed to build alone: the input accessor was unused, and -Werror made that an error.
  auto r = brdfgen({"verify", "--terms", "Vis_Implicit", "--samples", "256"});
  CAPTURE(r.output);
  CHECK(r.status == 0);
  CHECK(r.output.find("1 terms: 1 passed, 0 failed") != std::string::npos);
}
