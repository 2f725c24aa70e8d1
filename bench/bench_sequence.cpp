// SPDX-License-Identifier: Apache-2.0
// The default job (looping fire) at 1920x1080, RGBA half, 48 frames end to end through
// renderSequence and writeExr, per EXR compression, writer count and OpenEXR thread count:
// frames/s, where the time went (kernel, read-back, encode, write, device idle) and how close
// the wall time comes to the limit the cores set; and how frames/s scales with the sub-devices
// of one CPU sharing a sequence.
#include <ImfThreading.h>
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "noisefarm/device.h"
#include "noisefarm/job.h"
#include "noisefarm/output.h"
#include "noisefarm/renderer.h"
#include "noisefarm/sequence.h"

namespace {

constexpr int kFrames = 48;

double seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec; }

// CPU time of every thread of the process so far (PoCL's included).
double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

noisefarm::Job sequenceJob(const std::string& pattern, const std::string& compression) {
  std::vector<std::string> overrides = {"output.width=1920", "output.height=1080",
                                        "output.compression=" + compression};
  if (pattern != "fire") {
    // Drifting and evolving in 3D, as the fire does.
    overrides.insert(overrides.end(), {"pattern.type=" + pattern, "pattern.dimensions=3",
                                       "pattern.velocity=[0.25, 0.0, 0.5]"});
  }
  return noisefarm::parseJob(noisefarm::defaultJobFor(overrides), "<bench>", overrides);
}

// Frames 1 to `count`.
std::vector<std::int64_t> sequenceFrames(std::int64_t count = kFrames) {
  std::vector<std::int64_t> frames(static_cast<std::size_t>(count));
  for (std::int64_t i = 0; i < count; ++i) frames[static_cast<std::size_t>(i)] = i + 1;
  return frames;
}

// What the cores must spend on a sequence, measured apart: the kernels' CPU time for all its
// frames, written nowhere, and one thread's CPU time to encode and write one of its frames.
// The wall time can come no closer than their sum over the cores.
struct CoreWork {
  double kernel_cpu = 0;
  double encode_cpu_per_frame = 0;
};

CoreWork coreWork(const std::vector<noisefarm::Device>& devices, const std::string& pattern,
                  const std::string& compression) {
  static std::mutex mutex;
  static std::map<std::string, double> kernel_cpu;  // per pattern: the same for every compression
  std::lock_guard lock(mutex);
  const noisefarm::Job job = sequenceJob(pattern, compression);
  const std::vector<std::int64_t> frames = sequenceFrames();
  if (!kernel_cpu.contains(pattern)) {
    noisefarm::renderSequence(devices, job, std::vector<std::int64_t>{1, 2}, {});  // builds
    const double start = processCpuSeconds();
    noisefarm::renderSequence(devices, job, frames, {});
    kernel_cpu[pattern] = processCpuSeconds() - start;
  }
  noisefarm::FrameRenderer renderer(devices.front(), job);
  const noisefarm::FrameBuffer image = renderer.render(kFrames / 2);
  Imf::setGlobalThreadCount(0);
  const auto path = std::filesystem::temp_directory_path() / "noisefarm-bench-encode.exr";
  constexpr int kRepeats = 5;
  const double start = threadCpuSeconds();
  for (int i = 0; i < kRepeats; ++i) noisefarm::writeExr(path, image, job, kFrames / 2);
  const double encode = (threadCpuSeconds() - start) / kRepeats;
  std::filesystem::remove(path);
  return {kernel_cpu[pattern], encode};
}

// `pattern` (the default fire, or a noise of the default job's motion) at 1920x1080 for 48
// frames, each written as EXR and then removed, with `writers` writer threads and OpenEXR's
// global pool of `exr_threads` threads.
void sequence(benchmark::State& state, const std::vector<noisefarm::Device>& devices,
              const std::string& pattern, const std::string& compression, int writers,
              int exr_threads) {
  const CoreWork work = coreWork(devices, pattern, compression);
  const noisefarm::Job job = sequenceJob(pattern, compression);
  const std::vector<std::int64_t> frames = sequenceFrames();
  const auto folder = std::filesystem::temp_directory_path() / "noisefarm-bench-sequence";
  std::filesystem::create_directories(folder);
  Imf::setGlobalThreadCount(exr_threads);
  std::atomic<double> encode_cpu = 0, bytes = 0;
  noisefarm::SequenceOptions options;
  options.writers = writers;
  options.write = [&](std::int64_t frame, const noisefarm::FrameBuffer& image) {
    const auto path = folder / fmt::format("frame.{:04}.exr", frame);
    const double start = threadCpuSeconds();
    noisefarm::writeExr(path, image, job, frame);
    encode_cpu += threadCpuSeconds() - start;
    bytes += static_cast<double>(std::filesystem::file_size(path));
    std::filesystem::remove(path);
  };
  noisefarm::SequenceStats stats;
  for (auto _ : state) {
    stats = noisefarm::renderSequence(devices, job, frames, options);
    state.SetIterationTime(stats.wall_seconds);
  }
  Imf::setGlobalThreadCount(0);
  std::filesystem::remove_all(folder);
  double kernel = 0, read = 0, idle = 0;
  for (const noisefarm::DeviceStats& device : stats.devices) {
    kernel += device.kernel_seconds;
    read += device.read_seconds;
    idle += device.idle_seconds;
  }
  const double n = static_cast<double>(kFrames) * static_cast<double>(state.iterations());
  const double cores = std::thread::hardware_concurrency();
  const double limit = (work.kernel_cpu + work.encode_cpu_per_frame * kFrames) / cores;
  state.counters["frames_per_second"] = kFrames / stats.wall_seconds;
  state.counters["kernel_ms"] = 1e3 * kernel / kFrames;
  state.counters["read_ms"] = 1e3 * read / kFrames;
  // The writer threads' own CPU time (OpenEXR's pool threads excluded) and the rest of their
  // time, spent waiting for the disk or the pool.
  state.counters["encode_ms"] = 1e3 * encode_cpu / n;
  state.counters["write_ms"] =
      1e3 * (stats.write_seconds - encode_cpu / state.iterations()) / kFrames;
  state.counters["idle_ms"] = 1e3 * idle / kFrames;
  state.counters["MiB"] = bytes / n / (1 << 20);
  state.counters["kernel_cpu_ms"] = 1e3 * work.kernel_cpu / kFrames;
  state.counters["encode_cpu_ms"] = 1e3 * work.encode_cpu_per_frame;
  // Wall time over the cores' limit: the goal is <= 1.18.
  state.counters["wall_over_limit"] = stats.wall_seconds / limit;
}

// The default fire at 480x270 over `devices`, frames shared by renderSequence, written
// nowhere: how frames/s scales with sub-devices of one CPU in the steady state. A call's
// set-up (renderers, threads, the first frames in flight) took as long as 8 frames, so the time
// counted is what 36 frames take beyond 4: the set-up cancels out.
void shared(benchmark::State& state, const std::vector<noisefarm::Device>& devices) {
  const noisefarm::Job job =
      noisefarm::parseJob(noisefarm::defaultJobText(), "<bench>",
                          std::vector<std::string>{"output.width=480", "output.height=270"});
  constexpr std::int64_t kFew = 4, kMany = 36;
  // Builds the programs, and PoCL's first launches compile their kernels.
  noisefarm::renderSequence(devices, job, sequenceFrames(kFew), {});
  for (auto _ : state) {
    const double few =
        noisefarm::renderSequence(devices, job, sequenceFrames(kFew), {}).wall_seconds;
    const double many =
        noisefarm::renderSequence(devices, job, sequenceFrames(kMany), {}).wall_seconds;
    state.SetIterationTime(many - few);
  }
  state.counters["frames_per_second"] = benchmark::Counter(
      static_cast<double>((kMany - kFew) * state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const std::vector<noisefarm::Device> devices = noisefarm::openDevices();
  std::vector<std::string> compressions;
  for (const noisefarm::TableSpec& table : noisefarm::jobSchema()) {
    if (table.name == "output") compressions = table.find("compression")->choices;
  }
  // Each compression with the default writers and no OpenEXR threads, two writers, and, where
  // OpenEXR's general interface encodes it (PIZ, DWA: noisefarm deflates none/ZIP/ZIPS itself,
  // a chunk at a time), one writer with OpenEXR's pool on every core; then the same for a
  // pattern (perlin) whose kernel is fast beside its encoding, where the choice matters most.
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  struct Run {
    std::string pattern;
    std::string compression;
    int writers;
    int exr_threads;
  };
  std::vector<Run> runs;
  auto arrangements = [&](const std::string& pattern, const std::string& compression) {
    runs.push_back({pattern, compression, 1, 0});
    runs.push_back({pattern, compression, cores, 0});
    if (compression == "piz" || compression.starts_with("dwa")) {
      runs.push_back({pattern, compression, 1, cores});
    }
  };
  for (const std::string& compression : compressions) arrangements("fire", compression);
  arrangements("perlin", "zip");
  for (const Run& run : runs) {
    benchmark::RegisterBenchmark(
        fmt::format("sequence/{}/1920x1080/frames:{}/{}/writers:{}/exr-threads:{}", run.pattern,
                    kFrames, run.compression, run.writers, run.exr_threads)
            .c_str(),
        [devices, run](benchmark::State& state) {
          sequence(state, devices, run.pattern, run.compression, run.writers, run.exr_threads);
        })
        ->UseManualTime()
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  }
  // One CPU as sub-devices of one compute unit each: one of them alone, then all of them, and
  // the CPU undivided, which they should match.
  std::vector<noisefarm::Device> cpus;
  for (const noisefarm::Device& device : devices) {
    if (device.info().type == "cpu") cpus.push_back(device);
  }
  if (!cpus.empty() && cpus.front().info().compute_units >= 2) {
    benchmark::RegisterBenchmark(
        "sequence/default-fire/480x270/whole-cpu",
        [cpu = std::vector{cpus.front()}](benchmark::State& state) { shared(state, cpu); })
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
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
