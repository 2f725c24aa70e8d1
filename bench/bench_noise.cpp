// Kernel throughput of every registered noise in every dimension, and of fractals of each: a
// 1920x1080 frame on each OpenCL device, timed by OpenCL profiling events. items/s = samples/s.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "noisefarm/device.h"
#include "noisefarm/job.h"
#include "noisefarm/noise_registry.h"
#include "noisefarm/renderer.h"

namespace {

// Renders 1920x1080 frames of the pattern whose [pattern] table is `pattern`.
void renderFrames(benchmark::State& state, const noisefarm::Device& device,
                  const std::string& pattern) {
  const noisefarm::Job job = noisefarm::parseJob(
      "[output]\nwidth = 1920\nheight = 1080\n[pattern]\nfrequency = 16.0\n"
      "velocity = [0, 0, 1, 1]\n" +
          pattern,
      "<bench>");
  noisefarm::FrameRenderer renderer(device, job);
  renderer.render(0);  // PoCL compiles the kernel again at its first launch
  std::int64_t frame = 1;
  for (auto _ : state) {
    renderer.render(frame++);
    state.SetIterationTime(renderer.lastTimings().kernel_seconds);
  }
  state.SetItemsProcessed(state.iterations() * 1920 * 1080);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  for (const noisefarm::Device& device : noisefarm::openDevices()) {
    for (const noisefarm::NoiseInfo& noise : noisefarm::noiseRegistry()) {
      for (int dims : noise.dimensions) {
        benchmark::RegisterBenchmark(
            fmt::format("noise/{}/{}D/device:{}", noise.name, dims, device.info().id).c_str(),
            [device, pattern = fmt::format("type = \"{}\"\ndimensions = {}\n", noise.name, dims)](
                benchmark::State& state) { renderFrames(state, device, pattern); })
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
      }
    }
    // fbm and turbulence of every pointwise noise (3D, or its largest below): 1, 4 and 8
    // octaves, and those a 1920-pixel frame shows at frequency 16 (auto: 7).
    for (const char* fractal : {"fbm", "turbulence"}) {
      for (const noisefarm::NoiseInfo& noise : noisefarm::noiseRegistry()) {
        if (noise.wholeImage()) continue;
        const int dims = noise.supports(3) ? 3 : noise.dimensions.back();
        for (const std::string octaves : {"1", "4", "8", "\"auto\""}) {
          benchmark::RegisterBenchmark(
              fmt::format("fractal/{}/{}/{}D/octaves:{}/device:{}", fractal, noise.name, dims,
                          octaves == "\"auto\"" ? "auto" : octaves, device.info().id)
                  .c_str(),
              [device, pattern = fmt::format("type = \"{}\"\ndimensions = {}\noctaves = {}\n"
                                             "[pattern.noise]\ntype = \"{}\"\n",
                                             fractal, dims, octaves, noise.name)](
                  benchmark::State& state) { renderFrames(state, device, pattern); })
              ->UseManualTime()
              ->Unit(benchmark::kMillisecond);
        }
      }
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
