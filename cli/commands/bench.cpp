// SPDX-License-Identifier: Apache-2.0
// `noisefarm bench`: a short measure of this machine for noisefarm. Each device's throughput on
// the common noises and a fractal at a hashed seed (the pattern's evaluation, from OpenCL
// profiling events, as bench/bench_noise measures it), and what encoding a frame costs with each
// EXR compression.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <utility>

#include "commands/commands.h"
#include "noisefarm/job.h"
#include "noisefarm/output.h"
#include "noisefarm/renderer.h"

namespace noisefarm::cli {
namespace {

struct BenchPattern {
  const char* name;
  const char* table;  // the job's [pattern] keys
};

// What users render most, and one fractal: FastNoise2's and libnoise's benchmarks measure these.
constexpr BenchPattern kPatterns[] = {
    {"perlin 3D", "type = \"perlin\"\ndimensions = 3\n"},
    {"simplex 3D", "type = \"simplex\"\ndimensions = 3\n"},
    {"value 3D", "type = \"value\"\ndimensions = 3\n"},
    {"worley f1 3D", "type = \"worley\"\ndimensions = 3\n"},
    {"fbm-8 perlin 3D",
     "type = \"fbm\"\ndimensions = 3\noctaves = 8\n[pattern.noise]\ntype = \"perlin\"\n"},
};

struct BenchSettings {
  int width = 1920;
  int height = 1080;
  int frames = 5;
  // A hashed variant, as users render: seed 0 is each noise's reference variant (Perlin's
  // table, Gustavson's values), which runs at a speed of its own (fBm-8 +17%, simplex -35%).
  std::int64_t seed = 1;
};

Job benchJob(const BenchSettings& settings, const std::string& pattern,
             const std::string& compression = "zip") {
  return parseJob(fmt::format("[output]\nwidth = {}\nheight = {}\ncompression = \"{}\"\n"
                              "[pattern]\nfrequency = 16.0\nvelocity = [0, 0, 1, 1]\nseed = {}\n{}",
                              settings.width, settings.height, compression, settings.seed, pattern),
                  "<bench>");
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The device's figures; `last` receives the last frame rendered (for the EXR measurements).
nlohmann::json benchDevice(const Device& device, const BenchSettings& settings, FrameBuffer& last) {
  nlohmann::json result = {{"id", device.info().id}, {"name", device.info().name}};
  nlohmann::json patterns = nlohmann::json::array();
  for (const BenchPattern& pattern : kPatterns) {
    const auto started = std::chrono::steady_clock::now();
    FrameRenderer renderer(device, benchJob(settings, pattern.table));
    renderer.render(0);  // PoCL compiles the kernel again at its first launch
    const double first_frame = secondsSince(started);
    std::vector<double> seconds;
    bool profiled = true;
    for (int frame = 1; frame <= settings.frames; ++frame) {
      const auto rendering = std::chrono::steady_clock::now();
      last = renderer.render(frame, std::move(last));
      // The pattern's kernel by the device's clock; where the driver gives no profiling info,
      // the whole frame by the host's.
      const FrameTimings& timings = renderer.lastTimings();
      seconds.push_back(timings.profiled ? timings.pattern_seconds : secondsSince(rendering));
      profiled = profiled && timings.profiled;
    }
    const double per_frame = median(seconds);
    patterns.push_back(
        {{"name", pattern.name},
         {"timed", profiled ? "device" : "host"},
         {"ms_per_frame", per_frame * 1e3},
         {"msamples_per_second", settings.width * settings.height / per_frame * 1e-6},
         {"first_frame_seconds", first_frame}});
  }
  result["patterns"] = patterns;
  return result;
}

// Writing `image` as EXR with each compression the job schema offers, one thread each.
nlohmann::json benchExr(const BenchSettings& settings, const FrameBuffer& image) {
  std::vector<std::string> compressions;
  for (const TableSpec& table : jobSchema()) {
    if (table.name == "output") compressions = table.find("compression")->choices;
  }
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / fmt::format("noisefarm-bench-{}.exr", getpid());
  nlohmann::json result = nlohmann::json::array();
  for (const std::string& compression : compressions) {
    const Job job = benchJob(settings, "type = \"perlin\"\n", compression);
    std::vector<double> seconds;
    for (int i = 0; i < std::max(3, settings.frames); ++i) {
      const auto started = std::chrono::steady_clock::now();
      writeExr(path, image, job, 1);
      seconds.push_back(secondsSince(started));
    }
    result.push_back({{"compression", compression},
                      {"ms", median(seconds) * 1e3},
                      {"mib", static_cast<double>(std::filesystem::file_size(path)) / (1 << 20)}});
  }
  std::filesystem::remove(path);
  return result;
}

}  // namespace

Command addBenchCommand(CLI::App& parent, const GlobalOptions& global) {
  auto json = std::make_shared<bool>(false);
  auto settings = std::make_shared<BenchSettings>();
  CLI::App* app = parent.add_subcommand(
      "bench", "Measure this machine: noise throughput per device and EXR encoding cost");
  app->add_flag("--json", *json, "print JSON instead of a table");
  app->add_option("--frames", settings->frames, "frames timed per pattern (the median counts)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app->add_option("--width", settings->width, "frame width")
      ->check(CLI::Range(1, 65536))
      ->capture_default_str();
  app->add_option("--height", settings->height, "frame height")
      ->check(CLI::Range(1, 65536))
      ->capture_default_str();
  app->add_option("--seed", settings->seed,
                  "the patterns' seed: any but 0 is a hashed variant, as users render; 0 is "
                  "each noise's reference variant, which runs at a speed of its own")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{4294967295}))
      ->capture_default_str();
  app->footer(
      "\nThe pattern's evaluation is timed on the device (OpenCL profiling events), shading and "
      "read-back excluded; EXR encoding on one thread of this host, RGBA half.\n"
      "Examples:\n"
      "  noisefarm bench\n"
      "  noisefarm --device 0:0 bench --json | jq '.devices[0].patterns'");
  return {
      app, [json, settings, &global] {
        const std::vector<Device> devices = global.openChosenDevices();
        nlohmann::json result = {{"width", settings->width},
                                 {"height", settings->height},
                                 {"frames", settings->frames},
                                 {"seed", settings->seed}};
        nlohmann::json device_results = nlohmann::json::array();
        FrameBuffer last;
        for (const Device& device : devices) {
          if (!global.quiet && !*json) {
            fmt::print(stderr, "measuring device {} ({})...\n", device.info().id,
                       device.info().name);
          }
          device_results.push_back(benchDevice(device, *settings, last));
        }
        result["devices"] = device_results;
        result["exr"] = benchExr(*settings, last);
        if (*json) {
          fmt::print("{}\n", result.dump(2));
          return 0;
        }
        fmt::print("{}x{}, median of {} frames; the pattern's evaluation only; seed {}{}\n",
                   settings->width, settings->height, settings->frames, settings->seed,
                   settings->seed == 0 ? " (each noise's reference variant)" : " (hashed)");
        for (const nlohmann::json& device : device_results) {
          fmt::print("\ndevice {} ({})\n", device["id"].get<std::string>(),
                     device["name"].get<std::string>());
          for (const nlohmann::json& pattern : device["patterns"]) {
            // Without the driver's profiling info a frame is timed whole, on the host.
            fmt::print(
                "  {:<18} {:>9.1f} Msamples/s {:>9.2f} ms a frame  (first frame "
                "{:.2f} s){}\n",
                pattern["name"].get<std::string>(), pattern["msamples_per_second"].get<double>(),
                pattern["ms_per_frame"].get<double>(), pattern["first_frame_seconds"].get<double>(),
                pattern["timed"] == "host" ? "  whole frames, timed on the host" : "");
          }
        }
        fmt::print("\nEXR, RGBA half, one thread: ms to encode and write a frame, its size\n");
        for (const nlohmann::json& exr : result["exr"]) {
          fmt::print("  {:<6} {:>8.1f} ms {:>8.2f} MiB\n", exr["compression"].get<std::string>(),
                     exr["ms"].get<double>(), exr["mib"].get<double>());
        }
        return 0;
      }};
}

}  // namespace noisefarm::cli
