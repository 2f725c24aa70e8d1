// Kernel throughput of every registered noise in every dimension: a 1920x1080 frame on each
// OpenCL device, timed by OpenCL profiling events. items/s = samples/s.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "noisefarm/device.h"
#include "noisefarm/job.h"
#include "noisefarm/noise_registry.h"
#include "noisefarm/renderer.h"

namespace {

void renderFrames(benchmark::State& state, const noisefarm::Device& device,
                  const std::string& noise, int dimensions) {
  const noisefarm::Job job = noisefarm::parseJob(
      fmt::format("[output]\nwidth = 1920\nheight = 1080\n[pattern]\ntype = \"{}\"\n"
                  "dimensions = {}\nfrequency = 16.0\nvelocity = [0, 0, 1, 1]\n",
                  noise, dimensions),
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
            [device, name = noise.name, dims](benchmark::State& state) {
              renderFrames(state, device, name, dims);
            })
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
      }
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
