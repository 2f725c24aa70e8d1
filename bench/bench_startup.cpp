// SPDX-License-Identifier: Apache-2.0
// Start-up: from launching `noisefarm render` to its first kernel, with PoCL's kernel cache and
// noisefarm's program cache empty (cold: the program is compiled), both filled by earlier runs
// (warm), and PoCL's alone (warm, driver cache only: noisefarm's off, as before it had
// one). Each iteration is a fresh process, as a farm task is; the time is what `noisefarm -v`
// reports for the first kernel's launch, counted from main (the process's whole life is a
// counter beside it).
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <stdexcept>
#include <string>

namespace {

struct Launch {
  double first_kernel_ms;
  double process_ms;
};

// Runs the default job's first frame, small, written nowhere, with the caches under `cache`
// (noisefarm's only when `own_cache`).
Launch launch(const std::filesystem::path& cache, bool own_cache) {
  const std::string command = fmt::format(
      "POCL_CACHE_DIR='{}/pocl' NOISEFARM_CACHE_DIR='{}' '{}' -v render --frames 1 "
      "--set output.width=256 --set output.height=144 --output none --preview none 2>&1",
      cache.string(), own_cache ? (cache / "noisefarm").string() : "off", NOISEFARM_EXECUTABLE);
  const auto start = std::chrono::steady_clock::now();
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run " + command);
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  const int status = pclose(pipe);
  const double process_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::smatch match;
  static const std::regex kFirstKernel(R"(first kernel launched at ([0-9.]+) ms)");
  if (status != 0 || !std::regex_search(output, match, kFirstKernel)) {
    throw std::runtime_error("unexpected output of " + command + ":\n" + output);
  }
  return {std::stod(match[1].str()), process_ms};
}

void startup(benchmark::State& state, bool warm, bool own_cache) {
  const auto root = std::filesystem::temp_directory_path() / "noisefarm-bench-startup";
  const auto warm_cache = root / "warm";
  std::filesystem::create_directories(warm_cache);
  if (warm) {  // fills the caches: noisefarm's stores a program built a second time
    for (int fill = 0; fill < 2; ++fill) launch(warm_cache, own_cache);
  }
  double process_ms = 0;
  int cold = 0;
  for (auto _ : state) {
    const std::filesystem::path cache = warm ? warm_cache : root / fmt::format("cold-{}", cold++);
    const Launch result = launch(cache, own_cache);
    state.SetIterationTime(result.first_kernel_ms / 1e3);
    process_ms += result.process_ms;
    if (!warm) std::filesystem::remove_all(cache);
  }
  state.counters["process_ms"] = process_ms / static_cast<double>(state.iterations());
  std::filesystem::remove_all(root);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  struct Case {
    const char* name;
    bool warm, own_cache;
  };
  for (const Case c : {Case{"startup/first-kernel/cold", false, true},
                       Case{"startup/first-kernel/warm", true, true},
                       Case{"startup/first-kernel/warm-driver-cache-only", true, false}}) {
    benchmark::RegisterBenchmark(
        c.name, [c](benchmark::State& state) { startup(state, c.warm, c.own_cache); })
        ->UseManualTime()
        ->Iterations(c.warm ? 10 : 3)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
