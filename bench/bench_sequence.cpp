// A frame of the default job (looping fire) at 1920x1080, RGBA half ZIP, end to end, with the
// split that decides where time goes: kernels, read-back, EXR encoding and writing; and how
// frames/s scales with the sub-devices of one CPU sharing a sequence.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "noisefarm/device.h"
#include "noisefarm/job.h"
#include "noisefarm/output.h"
#include "noisefarm/renderer.h"
#include "noisefarm/sequence.h"

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Writes `bytes` to `path` and syncs them, as AtomicFile's commit does: the disk's share.
void writeBytes(const std::filesystem::path& path, const std::vector<char>& bytes) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0 || write(fd, bytes.data(), bytes.size()) != static_cast<ssize_t>(bytes.size()) ||
      fsync(fd) != 0) {
    throw std::runtime_error("cannot write " + path.string());
  }
  close(fd);
}

void defaultFire(benchmark::State& state, const noisefarm::Device& device) {
  const noisefarm::Job job =
      noisefarm::parseJob(noisefarm::defaultJobText(), "<bench>",
                          std::vector<std::string>{"output.width=1920", "output.height=1080"});
  noisefarm::FrameRenderer renderer(device, job);
  renderer.render(1);  // PoCL compiles the kernel again at its first launch
  const auto folder = std::filesystem::temp_directory_path();
  const auto path = folder / "noisefarm-bench-fire.exr";
  double kernel = 0, read = 0, encode_write = 0, total = 0;
  std::int64_t frame = 2;
  for (auto _ : state) {
    const Clock::time_point start = Clock::now();
    const noisefarm::Image image = renderer.render(frame);
    const Clock::time_point rendered = Clock::now();
    noisefarm::writeExr(path, image, job, frame);
    encode_write += secondsSince(rendered);
    kernel += renderer.lastTimings().kernel_seconds;
    read += renderer.lastTimings().read_seconds;
    state.SetIterationTime(secondsSince(start));
    total += secondsSince(start);
    ++frame;
  }
  std::ifstream encoded(path, std::ios::binary);
  const std::vector<char> bytes{std::istreambuf_iterator<char>(encoded), {}};
  const Clock::time_point start = Clock::now();
  writeBytes(folder / "noisefarm-bench-fire.raw", bytes);
  const double disk = secondsSince(start);
  const double n = static_cast<double>(state.iterations());
  state.counters["kernel_ms"] = 1e3 * kernel / n;
  state.counters["read_ms"] = 1e3 * read / n;
  state.counters["encode_write_ms"] = 1e3 * encode_write / n;
  state.counters["write_ms"] = 1e3 * disk;
  state.counters["MiB"] = static_cast<double>(bytes.size()) / (1 << 20);
  state.counters["frames_per_second"] = n / total;
  std::filesystem::remove(path);
  std::filesystem::remove(folder / "noisefarm-bench-fire.raw");
}

// The default fire at 480x270 over `devices`, frames shared by renderSequence, written
// nowhere: how frames/s scales with sub-devices of one CPU.
void shared(benchmark::State& state, const std::vector<noisefarm::Device>& devices) {
  const noisefarm::Job job =
      noisefarm::parseJob(noisefarm::defaultJobText(), "<bench>",
                          std::vector<std::string>{"output.width=480", "output.height=270"});
  const std::vector<std::int64_t> frames = {1, 2, 3, 4, 5, 6, 7, 8};
  noisefarm::renderSequence(devices, job, frames, {});  // builds, and PoCL's first launches
  for (auto _ : state) {
    const noisefarm::SequenceStats stats = noisefarm::renderSequence(devices, job, frames, {});
    state.SetIterationTime(stats.wall_seconds);
  }
  state.counters["frames_per_second"] = benchmark::Counter(
      static_cast<double>(frames.size() * state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  for (const noisefarm::Device& device : noisefarm::openDevices()) {
    benchmark::RegisterBenchmark(
        fmt::format("sequence/default-fire/1920x1080/device:{}", device.info().id).c_str(),
        [device](benchmark::State& state) { defaultFire(state, device); })
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
  }
  // One CPU as sub-devices of one compute unit each: one of them alone, then all of them.
  std::vector<noisefarm::Device> cpus;
  for (const noisefarm::Device& device : noisefarm::openDevices()) {
    if (device.info().type == "cpu") cpus.push_back(device);
  }
  if (!cpus.empty() && cpus.front().info().compute_units >= 2) {
    const std::vector<noisefarm::Device> units = noisefarm::splitCpuDevices({cpus.front()}, 1);
    for (std::size_t count : {std::size_t{1}, units.size()}) {
      benchmark::RegisterBenchmark(
          fmt::format("sequence/default-fire/480x270/cpu-units:1/sub-devices:{}", count).c_str(),
          [devices =
               std::vector(units.begin(), units.begin() + static_cast<std::ptrdiff_t>(count))](
              benchmark::State& state) { shared(state, devices); })
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
