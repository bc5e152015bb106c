// bench/emit_wall_bench.cpp — whole-process wall time of `brdfgen emit --target hlsl,glsl,cpp -o DIR` per profile.
//
// Spawns the brdfgen binary (posix_spawn, stdout/stderr to /dev/null) RUNS times per API profile, every
// term of the profile, into a fresh temp dir, times spawn..waitpid with steady_clock and prints
// min / median / max in ms. Target: median <= 50 ms.
//
// Usage: bench_emit_wall BRDFGEN [RUNS=21]
// Exit status: 0 every median within target; 1 some median over target; 2 bad usage or a failed run.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace {

constexpr double kTargetMs = 50.0;

// Runs argv once; returns the wall time in ms, or a negative value when it could not run or failed.
double run_once(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  int err = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) return -1.0;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1.0;
  auto stop = std::chrono::steady_clock::now();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1.0;
  return std::chrono::duration<double, std::milli>(stop - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: %s BRDFGEN [RUNS=21]\n", argv[0]);
    return 2;
  }
  const std::string brdfgen = argv[1];
  const int runs = argc == 3 ? std::atoi(argv[2]) : 21;
  if (runs < 1) {
    std::fprintf(stderr, "RUNS must be a positive integer\n");
    return 2;
  }
  std::string tmpl = (std::filesystem::temp_directory_path() / "brdfgen-bench-emit-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) {
    std::perror("mkdtemp");
    return 2;
  }
  const std::filesystem::path dir = tmpl;

  struct Profile {
    const char* name;
    std::vector<std::string> extra;
  };
  const Profile profiles[] = {{"ue4", {}}, {"ue5", {"--api", "ue5"}}};

  std::printf("brdfgen emit --target hlsl,glsl,cpp -o DIR, every term; %d runs per profile (wall ms, whole process)\n",
              runs);
  std::printf("%-8s %8s %8s %8s %8s  %s\n", "profile", "min", "median", "max", "target", "median <= target");
  int rc = 0;
  for (const Profile& p : profiles) {
    std::vector<std::string> args = {brdfgen, "emit", "--target", "hlsl,glsl,cpp", "-o", (dir / p.name).string() + "/"};
    args.insert(args.end(), p.extra.begin(), p.extra.end());
    std::filesystem::create_directories(dir / p.name);
    if (run_once(args) < 0) {  // warm-up (page cache, dynamic loader); also checks that the command works
      std::fprintf(stderr, "%s: `%s emit ...` failed\n", p.name, brdfgen.c_str());
      rc = 2;
      continue;
    }
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) {
      double t = run_once(args);
      if (t < 0) {
        std::fprintf(stderr, "%s: run %d failed\n", p.name, i);
        rc = 2;
        break;
      }
      ms.push_back(t);
    }
    if (ms.size() != static_cast<size_t>(runs)) continue;
    std::sort(ms.begin(), ms.end());
    double median = runs % 2 ? ms[runs / 2] : 0.5 * (ms[runs / 2 - 1] + ms[runs / 2]);
    bool pass = median <= kTargetMs;
    if (!pass && rc == 0) rc = 1;
    std::printf("%-8s %8.2f %8.2f %8.2f %8.1f  %s\n", p.name, ms.front(), median, ms.back(), kTargetMs,
                pass ? "pass" : "FAIL");
  }
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return rc;
}
