// SPDX-License-Identifier: Apache-2.0
// The multi-device scheduler, through the CLI on two PoCL CPU devices: every frame written
// once and identical to a one-device render, the faster device rendering more, a failing
// device's frames re-rendered elsewhere, every device failing, and measuring without output.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "noisefarm/output.h"
#include "support/cli_runner.h"

using Catch::Matchers::Contains;

namespace {

const std::string kTwoDevices = "POCL_DEVICES=pthread pthread";

// Renders 12 small frames of the default fire into `dir` with `args` and `environment`.
noisefarm::test::CliResult renderTwelve(const noisefarm::test::TempDir& dir,
                                        std::vector<std::string> args,
                                        std::vector<std::string> environment) {
  std::vector<std::string> all = {"render",
                                  "--frames",
                                  "1-12",
                                  "--preview",
                                  "none",
                                  "--set",
                                  "output.width=64",
                                  "--set",
                                  "output.height=36",
                                  "--stats",
                                  (dir.path() / "stats.json").string()};
  all.insert(all.begin(), args.begin(), args.end());
  return noisefarm::test::runCli(all, "", dir.path(), environment);
}

nlohmann::json statsOf(const noisefarm::test::TempDir& dir) {
  return nlohmann::json::parse(std::ifstream(dir.path() / "stats.json"));
}

std::vector<std::string> frameFiles() {
  std::vector<std::string> files;
  for (int frame = 1; frame <= 12; ++frame) {
    files.push_back(fmt::format("out/fire.{:04d}.exr", frame));
  }
  files.push_back("stats.json");
  return files;
}

// Every frame of `dir` has the pixels of the same frame of `reference`.
void checkSameFrames(const noisefarm::test::TempDir& dir,
                     const noisefarm::test::TempDir& reference) {
  for (int frame = 1; frame <= 12; ++frame) {
    const std::string name = fmt::format("out/fire.{:04d}.exr", frame);
    INFO(name);
    CHECK(std::ranges::equal(noisefarm::readExr(dir.path() / name).rgba,
                             noisefarm::readExr(reference.path() / name).rgba));
  }
}

}  // namespace

TEST_CASE("two devices share a sequence; the faster renders more", "[sequence][cli]") {
  noisefarm::test::TempDir single, shared;
  REQUIRE(renderTwelve(single, {"--device", "0:0"}, {kTwoDevices}).exit_code == 0);
  // Slowed well past what sharing two cores among two devices can blur (at 4x, one run in ten
  // on a loaded machine split the frames 6:6).
  const noisefarm::test::CliResult result =
      renderTwelve(shared, {}, {kTwoDevices, "NOISEFARM_FAULT=0:1:slow=20"});
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  CHECK(shared.files() == frameFiles());
  checkSameFrames(shared, single);
  const nlohmann::json stats = statsOf(shared);
  REQUIRE(stats["devices"].size() == 2);
  const int fast = stats["devices"][0]["frames"], slow = stats["devices"][1]["frames"];
  CHECK(fast + slow == 12);
  CHECK(fast > slow);
  CHECK(slow >= 1);
  CHECK(stats["wall_seconds"].get<double>() > 0);
  CHECK(stats["write_seconds"].get<double>() > 0);
  // The log says which device rendered each frame.
  CHECK_THAT(result.out, Contains("device 0:0") && Contains("device 0:1"));
}

TEST_CASE("a device that fails leaves the job and the others finish it", "[sequence][cli]") {
  noisefarm::test::TempDir single, survived;
  REQUIRE(renderTwelve(single, {"--device", "0:0"}, {kTwoDevices}).exit_code == 0);
  // Device 0:0 slowed, so that 0:1 certainly starts a third frame, however fast the kernels.
  const noisefarm::test::CliResult result =
      renderTwelve(survived, {}, {kTwoDevices, "NOISEFARM_FAULT=0:1:fail-after=2,0:0:slow=4"});
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.err, Contains("device 0:1 failed") && Contains("CL_OUT_OF_RESOURCES"));
  CHECK(survived.files() == frameFiles());
  checkSameFrames(survived, single);
  const nlohmann::json stats = statsOf(survived);
  CHECK(stats["devices"][1]["frames"] == 2);
  CHECK(stats["devices"][0]["frames"] == 10);
  CHECK_THAT(stats["devices"][1]["failure"].get<std::string>(), Contains("injected"));
}

TEST_CASE("a failure at any OpenCL call site takes only that device out of the job",
          "[sequence][cli]") {
  noisefarm::test::TempDir single;
  REQUIRE(renderTwelve(single, {"--device", "0:0"}, {kTwoDevices}).exit_code == 0);
  const std::vector<std::pair<std::string, std::string>> sites = {
      {"build", "the device rejects the program"},
      {"allocate", "CL_MEM_OBJECT_ALLOCATION_FAILURE"},
      {"enqueue", "CL_OUT_OF_RESOURCES"},
      {"map", "CL_MAP_FAILURE"},
      {"read", "CL_EXEC_STATUS_ERROR_FOR_EVENTS_IN_WAIT_LIST"}};
  for (const auto& [site, status] : sites) {
    INFO(site);
    noisefarm::test::TempDir survived, alone;
    const noisefarm::test::CliResult result =
        renderTwelve(survived, {}, {kTwoDevices, "NOISEFARM_FAULT=0:1:fail-at=" + site});
    CHECK(result.exit_code == 0);
    CHECK_THAT(result.err, Contains("WARNING: device 0:1") && Contains(status));
    CHECK(survived.files() == frameFiles());
    checkSameFrames(survived, single);
    // The only device failing there: the job's error, exit code 1.
    const noisefarm::test::CliResult failed =
        renderTwelve(alone, {"--device", "0:0"}, {"NOISEFARM_FAULT=0:0:fail-at=" + site});
    CHECK(failed.exit_code == 1);
    CHECK_THAT(failed.err, Contains("ERROR: ") && Contains(status));
  }
}

TEST_CASE("a driver that gives no profiling info renders every frame all the same",
          "[sequence][cli]") {
  noisefarm::test::TempDir reference, unprofiled;
  REQUIRE(renderTwelve(reference, {"--device", "0:0"}, {kTwoDevices}).exit_code == 0);
  const noisefarm::test::CliResult result = renderTwelve(
      unprofiled, {"--device", "0:0"}, {kTwoDevices, "NOISEFARM_FAULT=0:0:fail-at=profile"});
  CHECK(result.exit_code == 0);
  CHECK(result.err.find("WARNING") == std::string::npos);
  CHECK(unprofiled.files() == frameFiles());
  checkSameFrames(unprofiled, reference);
  // No device time to report, rather than a made-up one.
  const nlohmann::json stats = statsOf(unprofiled);
  CHECK(stats["devices"][0]["frames"] == 12);
  CHECK(stats["devices"][0]["kernel_seconds"] == 0.0);
  // bench times whole frames on the host instead, and says so.
  const noisefarm::test::CliResult bench = noisefarm::test::runCli(
      {"bench", "--json", "--frames", "2", "--width", "64", "--height", "36"}, "",
      unprofiled.path(),
      {kTwoDevices, "NOISEFARM_FAULT=0:0:fail-at=profile", "TMPDIR=" + unprofiled.path().string()});
  REQUIRE(bench.exit_code == 0);
  const nlohmann::json measured = nlohmann::json::parse(bench.out);
  for (const nlohmann::json& device : measured["devices"]) {
    for (const nlohmann::json& pattern : device["patterns"]) {
      INFO(device["id"] << " " << pattern.dump());
      CHECK(pattern["timed"] == (device["id"] == "0:0" ? "host" : "device"));
      CHECK(pattern["ms_per_frame"].get<double>() > 0);
    }
  }
}

TEST_CASE("when every device fails the job stops with exit code 1, its frames valid",
          "[sequence][cli]") {
  noisefarm::test::TempDir dir;
  const noisefarm::test::CliResult result =
      renderTwelve(dir, {}, {kTwoDevices, "NOISEFARM_FAULT=0:0:fail-after=1,0:1:fail-after=2"});
  CHECK(result.exit_code == 1);
  CHECK_THAT(result.err, Contains("every device failed") && Contains("9 frames not rendered"));
  // The first to fail (either) hands its frames to the other; the last has no one to.
  const auto count = [&](const std::string& text) {
    std::size_t n = 0;
    for (std::size_t at = result.err.find(text); at != std::string::npos;
         at = result.err.find(text, at + 1)) {
      ++n;
    }
    return n;
  };
  CHECK(count("failed and left the job; its frames go to the others: ") == 1);
  CHECK(count("failed and left the job: ") == 1);
  std::size_t written = 0;
  for (const std::string& file : dir.files()) {
    if (!file.ends_with(".exr")) continue;
    INFO(file);
    CHECK(noisefarm::readExr(dir.path() / file).width == 64);  // complete and readable
    ++written;
  }
  CHECK(written == 3);
}

TEST_CASE("render --output none renders and reads back but writes no frame", "[sequence][cli]") {
  noisefarm::test::TempDir dir;
  const noisefarm::test::CliResult result =
      noisefarm::test::runCli({"render", "--frames", "1-6", "--output", "none", "--stats", "s.json",
                               "--set", "output.width=64", "--set", "output.height=36"},
                              "", dir.path(), {kTwoDevices});
  REQUIRE(result.exit_code == 0);
  CHECK(dir.files() == std::vector<std::string>{"s.json"});
  const nlohmann::json stats = nlohmann::json::parse(std::ifstream(dir.path() / "s.json"));
  CHECK(stats["devices"][0]["frames"].get<int>() + stats["devices"][1]["frames"].get<int>() == 6);
  // Each device that rendered frames timed its kernels (the scheduler may give one device all
  // six, the other none).
  for (const nlohmann::json& device : stats["devices"]) {
    if (device["frames"].get<int>() > 0) CHECK(device["kernel_seconds"].get<double>() > 0);
  }
  const noisefarm::test::CliResult bad =
      noisefarm::test::runCli({"render", "--output", "nowhere"}, "", dir.path());
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Contains("--output"));
}

// Runs `noisefarm -v render` in the background from bash, its stderr in `log`, and sends it
// `signals` (shell commands using $pid) once `ready` (a shell condition) holds, or after 30 s.
noisefarm::test::CliResult renderSignalled(const noisefarm::test::TempDir& dir,
                                           const std::string& ready, const std::string& signals,
                                           std::vector<std::string> environment) {
  const std::string script = fmt::format(
      "\"$0\" -v render --frames 1-400 --set output.width=160 --set output.height=90 2>log &\n"
      "pid=$!\n"
      "for i in $(seq 600); do ({}) || ! kill -0 $pid 2>/dev/null && break; sleep 0.05; done\n"
      "{}\n"
      "wait $pid; status=$?; cat log >&2; exit $status",
      ready, signals);
  environment.push_back(kTwoDevices);
  return noisefarm::test::runProgram("bash", {"-c", script, noisefarm::test::executablePath()}, "",
                                     dir.path(), environment);
}

TEST_CASE("SIGTERM and SIGHUP stop a render cleanly: exit 143 and 129, every file whole",
          "[sequence][cli]") {
  for (const auto& [name, exit_code] : {std::pair{"TERM", 143}, std::pair{"HUP", 129}}) {
    INFO(name);
    noisefarm::test::TempDir dir;
    // Twice at once, as `timeout` and farm schedulers send it (to the process, then its
    // group): still one clean stop.
    const noisefarm::test::CliResult result =
        renderSignalled(dir, "ls out/*.0002.exr >/dev/null 2>&1",
                        fmt::format("kill -{0} $pid; kill -{0} $pid", name), {});
    CHECK(result.exit_code == exit_code);
    CHECK_THAT(result.err, Contains(fmt::format("ERROR: stopped by SIG{}", name)));
    const std::vector<std::string> files = dir.files();
    CHECK(files.size() < 400);
    for (const std::string& file : files) {
      INFO(file);
      CHECK(file.find("nftmp") == std::string::npos);  // no temporary left behind
      if (file.ends_with(".exr")) CHECK(noisefarm::readExr(dir.path() / file).width == 160);
    }
  }
}

TEST_CASE("a stop signal ends the render within a second, even while a frame takes hours",
          "[sequence][cli]") {
  noisefarm::test::TempDir dir;
  // Device 0:1 takes hours a frame, so a clean stop would wait for it (as for a kernel build).
  // The signal goes once 0:0 has written a frame and half a second more: 0:1 started its frame.
  const auto started = std::chrono::steady_clock::now();
  const noisefarm::test::CliResult result =
      renderSignalled(dir, "ls out/*.exr >/dev/null 2>&1 && sleep 0.5",
                      // Not gone 10 s after the signal: killed, and the exit code says so.
                      "kill -INT $pid\n"
                      "for i in $(seq 100); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done\n"
                      "kill -KILL $pid 2>/dev/null",
                      {"NOISEFARM_FAULT=0:1:slow=1e7"});
  CHECK(result.exit_code == 130);
  CHECK_THAT(result.err, Contains("ERROR: stopped by SIGINT: ended 1 s later"));
  CHECK(std::chrono::steady_clock::now() - started < std::chrono::seconds(30));
  for (const std::string& file : dir.files()) {
    INFO(file);
    CHECK(file.find("nftmp") == std::string::npos);
    if (file.ends_with(".exr")) CHECK(noisefarm::readExr(dir.path() / file).width == 160);
  }
}

TEST_CASE("a stop signal during a program build ends the render within a second",
          "[sequence][cli]") {
  noisefarm::test::TempDir dir;
  // Eight warps, each by 16 octaves of turbulence: PoCL takes tens of seconds to build it, with
  // no cache (PoCL's own emptied).
  std::string job = "[pattern]\ntype = \"warp\"\n";
  std::string path = "pattern";  // each warp's, its source the next one
  for (int level = 1; level <= 8; ++level) {
    job += fmt::format(
        "[{0}.displacement]\ntype = \"turbulence\"\noctaves = 16\n"
        "[{0}.source]\ntype = \"{1}\"\n",
        path, level < 8 ? "warp" : "perlin");
    path += ".source";
  }
  std::ofstream(dir.path() / "job.toml") << job;
  const std::string script =
      "\"$0\" render job.toml --frames 1-4 --set output.width=16 --set output.height=8 2>log &\n"
      "pid=$!; sleep 0.5; kill -TERM $pid\n"
      "start=$(date +%s%N); wait $pid; status=$?; end=$(date +%s%N)\n"
      "cat log >&2; echo \"stopped after $(( (end - start) / 1000000 )) ms\" >&2; exit $status";
  const noisefarm::test::CliResult result = noisefarm::test::runProgram(
      "bash", {"-c", script, noisefarm::test::executablePath()}, "", dir.path(),
      {"NOISEFARM_CACHE_DIR=off", "POCL_CACHE_DIR=" + (dir.path() / "pocl-cache").string()});
  INFO(result.err);
  CHECK(result.exit_code == 143);
  CHECK_THAT(result.err, Contains("ERROR: stopped by SIGTERM: ended 1 s later"));
  const std::size_t at = result.err.find("stopped after ");
  REQUIRE(at != std::string::npos);
  CHECK(std::stoi(result.err.substr(at + 14)) < 3000);
  for (const std::string& file : dir.files()) CHECK(file.find("nftmp") == std::string::npos);
}

TEST_CASE("a CPU split by --cpu-units into sub-devices shares the frames", "[sequence][cli]") {
  noisefarm::test::TempDir whole, split;
  REQUIRE(renderTwelve(whole, {}, {}).exit_code == 0);
  const noisefarm::test::CliResult result = renderTwelve(split, {"--cpu-units", "1"}, {});
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  checkSameFrames(split, whole);
  const nlohmann::json stats = statsOf(split);
  // One sub-device a compute unit (the test machines' CPUs have 2 or more).
  REQUIRE(stats["devices"].size() >= 2);
  int frames = 0;
  for (std::size_t i = 0; i < stats["devices"].size(); ++i) {
    CHECK(stats["devices"][i]["id"] == fmt::format("0:0.{}", i));
    frames += stats["devices"][i]["frames"].get<int>();
  }
  CHECK(frames == 12);
  // --device names one of them.
  noisefarm::test::TempDir one;
  REQUIRE(renderTwelve(one, {"--cpu-units", "1", "--device", "0:0.1"}, {}).exit_code == 0);
  const nlohmann::json alone = statsOf(one);
  REQUIRE(alone["devices"].size() == 1);
  CHECK(alone["devices"][0]["id"] == "0:0.1");
  CHECK(alone["devices"][0]["frames"] == 12);
  const noisefarm::test::CliResult unknown =
      noisefarm::test::runCli({"--cpu-units", "1", "--device", "0:0.99", "devices"});
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Contains("--device") && Contains("0:0.99"));
}
