// bench/scene_bench.cpp — reading a large glTF scene and computing its needs: a generated 5 MB .gltf with
// 1,000 materials (bench/large_scene_generator), read from disk with scene::read_scene_file, then
// compute_needs under the unreal profile, RUNS times (plus one warm-up). Prints the file's size, one line per
// run (with the time of the read alone, and of dumping manifest.json after, which is not counted), and min /
// median / max of read + needs in ms. Target: median <= 100 ms.
//
// Usage: bench_scene [RUNS=11] [FILE] (FILE: where the scene is written; default: the temp dir)
// Exit status: 0 median within target; 1 over target; 2 bad usage or a failed read.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench/large_scene_generator.h"
#include "scene/manifest.h"
#include "scene/scene_error.h"
#include "scene/scene_file.h"
#include "scene/scene_needs.h"

namespace {

constexpr double kTargetMs = 100.0;
constexpr size_t kMaterials = 1000, kBytes = 5'000'000;

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

int main(int argc, char** argv) {
  namespace scene = brdf::scene;
  const int runs = argc > 1 ? std::atoi(argv[1]) : 11;
  const std::string path =
      argc > 2 ? argv[2] : (std::filesystem::temp_directory_path() / "brdfgen_bench_large_scene.gltf").string();
  if (runs < 1) {
    std::fprintf(stderr, "usage: bench_scene [RUNS=11] [FILE]\n");
    return 2;
  }
  const std::string text = brdf::bench::large_scene_gltf(kMaterials, kBytes);
  std::ofstream(path, std::ios::binary) << text;
  std::printf("scene: %s, %zu bytes, %zu materials\n", path.c_str(), text.size(), kMaterials);
  const scene::SceneProfile profile = scene::load_scene_profile("unreal");
  std::vector<double> times;
  try {
    for (int r = 0; r <= runs; ++r) {  // run 0 is a warm-up, not counted
      const auto t0 = std::chrono::steady_clock::now();
      const scene::Scene s = scene::read_scene_file(path);
      const double read_ms = ms_since(t0);
      const scene::SceneNeeds needs = scene::compute_needs(s, profile);
      const double total = ms_since(t0);
      const auto t1 = std::chrono::steady_clock::now();
      const std::string manifest = scene::manifest_json(s, profile, needs).dump(2);
      const double manifest_ms = ms_since(t1);
      if (r == 0) continue;
      times.push_back(total);
      std::printf("run %2d: %.1f ms (read %.1f ms; %zu materials, %zu terms); manifest.json %zu bytes in %.1f ms\n", r,
                  total, read_ms, s.materials.size(), needs.terms.size(), manifest.size(), manifest_ms);
    }
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "bench_scene: %s\n", e.what());
    return 2;
  }
  std::sort(times.begin(), times.end());
  const double median = times[times.size() / 2];
  std::printf("read + needs: min %.1f ms, median %.1f ms, max %.1f ms over %d runs (target <= %.0f ms)\n",
              times.front(), median, times.back(), runs, kTargetMs);
  std::filesystem::remove(path);
  return median <= kTargetMs ? 0 : 1;
}
