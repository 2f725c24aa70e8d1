// SPDX-License-Identifier: Apache-2.0
// Kernel throughput of every registered noise in every dimension, and of fractals of each: a
// 1920x1080 frame on each OpenCL device, the pattern's evaluation timed by OpenCL profiling
// events (shading the frame is not counted, as noise libraries only generate values).
// items/s = samples/s. Peers in the same run: libnoise's modules over the same grid, on every
// core, alternating frame by frame with noisefarm's pattern of the same noise, their ratio as a
// counter.
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <libnoise/noise.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "noisefarm/device.h"
#include "noisefarm/job.h"
#include "noisefarm/noise_registry.h"
#include "noisefarm/pattern.h"
#include "noisefarm/renderer.h"

namespace {

constexpr int kWidth = 1920, kHeight = 1080;
constexpr double kFrequency = 16.0;  // cells across the frame's width

// A job rendering the pattern whose [pattern] table is `pattern` on 1920x1080 frames.
noisefarm::Job benchJob(const std::string& pattern) {
  return noisefarm::parseJob(
      fmt::format("[output]\nwidth = {}\nheight = {}\n[pattern]\nfrequency = {}\n"
                  "velocity = [0, 0, 1, 1]\n{}",
                  kWidth, kHeight, kFrequency, pattern),
      "<bench>");
}

// Renders frames of the pattern whose [pattern] table is `pattern`, `lanes` pixels a work-item
// (RenderOptions::lanes; 0: the device's choice).
void renderFrames(benchmark::State& state, const noisefarm::Device& device,
                  const std::string& pattern, int lanes = 0) {
  const noisefarm::Job job = benchJob(pattern);
  noisefarm::FrameRenderer renderer(device, job, {.lanes = lanes});
  renderer.render(0);  // PoCL compiles the kernel again at its first launch
  std::int64_t frame = 1;
  for (auto _ : state) {
    renderer.render(frame++);
    state.SetIterationTime(renderer.lastTimings().pattern_seconds);
  }
  state.SetItemsProcessed(state.iterations() * kWidth * kHeight);
  state.counters["lanes"] = renderer.lanes();
}

// Registers the benchmark of `pattern` on `device` as `name`, and where the pattern renders
// over several lanes on it, the same one pixel a work-item as `name`/lanes:1 beside it.
void registerPattern(const std::string& name, const noisefarm::Device& device,
                     const std::string& pattern) {
  auto add = [&](const std::string& full_name, int lanes) {
    benchmark::RegisterBenchmark(full_name.c_str(),
                                 [device, pattern, lanes](benchmark::State& state) {
                                   renderFrames(state, device, pattern, lanes);
                                 })
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
  };
  const std::string suffix = fmt::format("/device:{}", device.info().id);
  add(name + suffix, 0);
  if (noisefarm::patternLanes(benchJob(pattern).pattern.root, device.info().lanes) > 1) {
    add(name + "/lanes:1" + suffix, 1);
  }
}

// A libnoise module (Debian's libnoise-dev) and the noisefarm pattern of the same kind of noise,
// 3D as the other libraries' figures (a 4D velocity would make the pattern 4D).
struct Peer {
  std::string name;     // benchmarked as peer/libnoise/<name>
  std::string pattern;  // noisefarm's [pattern] table
  // A module a thread: libnoise's modules are not safe to share between threads.
  std::function<std::unique_ptr<noise::module::Module>()> make;
};

template <typename Module>
std::function<std::unique_ptr<noise::module::Module>()> octaveModule(int octaves) {
  return [octaves] {
    auto module = std::make_unique<Module>();
    module->SetOctaveCount(octaves);
    module->SetFrequency(1.0);
    return module;
  };
}

std::string fractalOfPerlin(const std::string& fractal, int octaves) {
  return fmt::format(
      "type = \"{}\"\ndimensions = 3\noctaves = {}\n[pattern.noise]\ntype = \"perlin\"\n", fractal,
      octaves);
}

// libnoise's gradient noise with 1 and 8 octaves, its billow and ridged multifractal, and its
// Voronoi cells (their random values, without the distance: worley's cell-id).
std::vector<Peer> libnoisePeers() {
  return {
      {"perlin/3D/octaves:1", "type = \"perlin\"\ndimensions = 3\n",
       octaveModule<noise::module::Perlin>(1)},
      {"perlin/3D/octaves:8", fractalOfPerlin("fbm", 8), octaveModule<noise::module::Perlin>(8)},
      {"billow/3D/octaves:8", fractalOfPerlin("billow", 8), octaveModule<noise::module::Billow>(8)},
      {"ridgedmulti/3D/octaves:8", fractalOfPerlin("ridged", 8),
       octaveModule<noise::module::RidgedMulti>(8)},
      {"voronoi/3D", "type = \"worley\"\ndimensions = 3\noutput = \"cell-id\"\n",
       [] {
         auto module = std::make_unique<noise::module::Voronoi>();
         module->SetFrequency(1.0);
         return module;
       }},
  };
}

// `peer`'s module over the frame's grid at depth z, rows split across every hardware thread:
// the machine's whole throughput, like the OpenCL device's. Returns the wall time.
double libnoiseFrame(const Peer& peer, double z, std::vector<float>& out) {
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  const auto started = std::chrono::steady_clock::now();
  std::vector<std::thread> workers;
  for (unsigned t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      const std::unique_ptr<noise::module::Module> module = peer.make();
      for (int y = static_cast<int>(t); y < kHeight; y += static_cast<int>(threads)) {
        for (int x = 0; x < kWidth; ++x) {
          out[static_cast<std::size_t>(y) * kWidth + x] = static_cast<float>(module->GetValue(
              (x + 0.5) * kFrequency / kWidth, (y + 0.5) * kFrequency / kWidth, z));
        }
      }
    });
  }
  for (std::thread& worker : workers) worker.join();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

// libnoise against noisefarm's pattern of the same noise on `device`, frame for frame.
void libnoisePeer(benchmark::State& state, const noisefarm::Device& device, const Peer& peer) {
  noisefarm::FrameRenderer renderer(device, benchJob(peer.pattern));
  renderer.render(0);
  std::vector<float> values(static_cast<std::size_t>(kWidth) * kHeight);
  double noisefarm_seconds = 0, libnoise_seconds = 0;
  std::int64_t frame = 1;
  for (auto _ : state) {
    renderer.render(frame);
    noisefarm_seconds += renderer.lastTimings().pattern_seconds;
    const double seconds = libnoiseFrame(peer, static_cast<double>(frame++), values);
    libnoise_seconds += seconds;
    state.SetIterationTime(seconds);
    benchmark::DoNotOptimize(values.data());
  }
  state.SetItemsProcessed(state.iterations() * kWidth * kHeight);
  state.counters["noisefarm_speedup"] = libnoise_seconds / noisefarm_seconds;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  for (const noisefarm::Device& device : noisefarm::openDevices()) {
    // Seed 1, as the default job's: simplex at seed 0 is Gustavson's reference, through his
    // table (a gather a lane and corner), measured beside it as seed:0.
    for (const noisefarm::NoiseInfo& noise : noisefarm::noiseRegistry()) {
      for (int dims : noise.dimensions) {
        const bool gathers_at_seed_0 = noise.uses_permutation && !noise.lane_dimensions.empty();
        for (int seed : gathers_at_seed_0 ? std::vector<int>{1, 0} : std::vector<int>{1}) {
          registerPattern(
              fmt::format("noise/{}/{}D{}", noise.name, dims, seed == 0 ? "/seed:0" : ""), device,
              fmt::format("type = \"{}\"\ndimensions = {}\nseed = {}\n", noise.name, dims, seed));
        }
      }
    }
    // fbm and turbulence of every pointwise noise (3D, or its largest below): 1, 4 and 8
    // octaves, and those a 1920-pixel frame shows at frequency 16 (auto: 7).
    for (const char* fractal : {"fbm", "turbulence"}) {
      for (const noisefarm::NoiseInfo& noise : noisefarm::noiseRegistry()) {
        if (noise.wholeImage()) continue;
        const int dims = noise.supports(3) ? 3 : noise.dimensions.back();
        for (const std::string octaves : {"1", "4", "8", "\"auto\""}) {
          registerPattern(fmt::format("fractal/{}/{}/{}D/octaves:{}", fractal, noise.name, dims,
                                      octaves == "\"auto\"" ? "auto" : octaves),
                          device,
                          fmt::format("type = \"{}\"\ndimensions = {}\noctaves = {}\n"
                                      "[pattern.noise]\ntype = \"{}\"\nseed = 1\n",
                                      fractal, dims, octaves, noise.name));
        }
      }
    }
  }
  if (const std::vector<noisefarm::Device> devices = noisefarm::openDevices(); !devices.empty()) {
    for (const Peer& peer : libnoisePeers()) {
      benchmark::RegisterBenchmark(
          fmt::format("peer/libnoise/{}/device:{}", peer.name, devices.front().info().id).c_str(),
          [device = devices.front(), peer](benchmark::State& state) {
            libnoisePeer(state, device, peer);
          })
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
