// SPDX-License-Identifier: Apache-2.0
// EXR encoding and writing of one 1920x1080 RGBA frame per compression and pixel type: the cost
// that bounds a render when the kernels are fast.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "noisefarm/job.h"
#include "noisefarm/output.h"

namespace {

void writeFrame(benchmark::State& state, const std::string& compression, const std::string& pixel,
                int zip_level) {
  const noisefarm::Job job = noisefarm::parseJob(
      "[pattern]\ntype = \"white\"\n", "<bench>",
      std::vector<std::string>{"output.compression=" + compression, "output.pixel=" + pixel,
                               "output.zip_level=" + std::to_string(zip_level)});
  noisefarm::FrameBuffer image{1920, 1080, 1920, noisefarm::HostFloats(1920 * 1080 * 4)};
  // Smooth content, as noise frames are: compressors behave very differently on random data.
  for (int y = 0; y < 1080; ++y) {
    for (int x = 0; x < 1920; ++x) {
      float* p = image.rgba.data() + (y * 1920 + x) * 4;
      p[0] = 0.5f + 0.5f * std::sin(x * 0.01f) * std::cos(y * 0.013f);
      p[1] = p[0] * 0.7f;
      p[2] = p[0] * 0.2f;
      p[3] = 1.0f;
    }
  }
  const auto path = std::filesystem::temp_directory_path() / "noisefarm-bench-exr.exr";
  for (auto _ : state) noisefarm::writeExr(path, image, job, 1);
  state.counters["MiB"] = static_cast<double>(std::filesystem::file_size(path)) / (1 << 20);
  std::filesystem::remove(path);
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  for (const char* pixel : {"half", "float"}) {
    for (const char* compression : {"none", "zip", "zips", "piz", "dwaa", "dwab"}) {
      // zip and zips also at zlib's fastest level beside OpenEXR's 4 (output.zip_level).
      const bool deflates = std::string_view(compression).starts_with("zip");
      for (int zip_level : deflates ? std::vector<int>{4, 1} : std::vector<int>{4}) {
        benchmark::RegisterBenchmark(
            fmt::format("exr/{}{}/{}", compression,
                        zip_level == 4 ? "" : fmt::format(":{}", zip_level), pixel)
                .c_str(),
            [=](benchmark::State& state) { writeFrame(state, compression, pixel, zip_level); })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
