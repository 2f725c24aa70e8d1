// SPDX-License-Identifier: Apache-2.0
// $NOISEFARM_DEVICE_FORM, through the CLI: every device in a discrete GPU's form (a pixel a
// work-item, frames read back from device memory) or a CPU's (16 lanes), the same pixels as in
// the device's own form, and no other value accepted. CTest also runs the rendering tests
// whole in the GPU's form (tests/CMakeLists.txt).
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include <string>
#include <vector>

#include "noisefarm/output.h"
#include "support/cli_runner.h"

using Catch::Matchers::Contains;
using noisefarm::test::runCli;

TEST_CASE("NOISEFARM_DEVICE_FORM gives every device a GPU's or a CPU's form, and no other",
          "[cli]") {
  const noisefarm::test::CliResult gpu =
      runCli({"devices", "--json"}, "", {}, {"NOISEFARM_DEVICE_FORM=gpu"});
  REQUIRE(gpu.exit_code == 0);
  for (const nlohmann::json& device : nlohmann::json::parse(gpu.out)) {
    CHECK(device["lanes"] == 1);
    CHECK(device["host_unified_memory"] == false);
  }
  const noisefarm::test::CliResult cpu =
      runCli({"devices", "--json"}, "", {}, {"NOISEFARM_DEVICE_FORM=cpu"});
  REQUIRE(cpu.exit_code == 0);
  for (const nlohmann::json& device : nlohmann::json::parse(cpu.out)) CHECK(device["lanes"] == 16);
  const noisefarm::test::CliResult bad =
      runCli({"devices"}, "", {}, {"NOISEFARM_DEVICE_FORM=side\nways"});
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err,
             Contains("NOISEFARM_DEVICE_FORM: must be auto | gpu | cpu, got \"side\\nways\""));
}

TEST_CASE("a GPU's form and a CPU's render the same pixels as the device's own", "[cli][render]") {
  // Lane forms (fbm), fire's flow, a warp, and a whole-image noise's stage.
  const std::vector<std::vector<std::string>> jobs = {
      {(noisefarm::test::sourceDir() / "examples/fbm.toml").string()},
      {(noisefarm::test::sourceDir() / "examples/fire.toml").string()},
      {(noisefarm::test::sourceDir() / "examples/warp-swirl.toml").string()},
      {"--set", "pattern.type=convolution"}};
  for (const std::vector<std::string>& job : jobs) {
    INFO(job.back());
    std::vector<noisefarm::HostFloats> frames;
    for (const char* form : {"auto", "gpu", "cpu"}) {
      INFO(form);
      const noisefarm::test::TempDir dir;
      std::vector<std::string> args = {"render"};
      args.insert(args.end(), job.begin(), job.end());
      args.insert(args.end(), {"--frames", "2", "--preview", "none", "--set", "output.width=64",
                               "--set", "output.height=36", "--set", "output.pixel=float", "--set",
                               "output.path=frame.####.exr"});
      const noisefarm::test::CliResult render =
          runCli(args, "", dir.path(), {fmt::format("NOISEFARM_DEVICE_FORM={}", form)});
      REQUIRE(render.exit_code == 0);
      frames.push_back(noisefarm::readExr(dir.path() / "frame.0002.exr").rgba);
    }
    CHECK(frames[1] == frames[0]);
    CHECK(frames[2] == frames[0]);
  }
}
