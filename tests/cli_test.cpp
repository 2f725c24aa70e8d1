// SPDX-License-Identifier: Apache-2.0
// The `noisefarm` executable as users and scripts run it: help, devices, sample, validate and
// render, exit codes, and that a rejected job creates no file.
#include <ImfCompression.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "noisefarm/device.h"
#include "noisefarm/noise_registry.h"
#include "noisefarm/version.h"
#include "support/cli_runner.h"
#include "support/golden.h"
#include "support/png_reader.h"

using namespace noisefarm;
using Catch::Matchers::Contains;
using test::runCli;

namespace {

constexpr const char* kSmallJob = R"([output]
path = "frames/n.####.exr"
width = 48
height = 32
frames = "1-3"
[pattern]
type = "perlin-improved"
seed = 4
)";

using test::Png;
using test::readPng;

// The runs of consecutive rows y0 <= y < y1 with ink (a channel below 160) in columns
// x0 <= x < x1: the lines of text, or of ticks, a margin holds.
int inkRuns(const Png& png, int x0, int x1, int y0, int y1) {
  int runs = 0;
  bool previous = false;
  for (int y = y0; y < y1; ++y) {
    bool ink = false;
    for (int x = x0; x < x1 && !ink; ++x) {
      for (int c = 0; c < 3; ++c)
        ink = ink || png.rgb[(static_cast<std::size_t>(y) * png.width + x) * 3 + c] < 160;
    }
    runs += ink && !previous;
    previous = ink;
  }
  return runs;
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace

TEST_CASE("noisefarm --help lists commands, examples and the noise types", "[cli]") {
  const test::CliResult help = runCli({"--help"});
  CHECK(help.exit_code == 0);
  for (const char* text : {"render", "sample", "devices", "validate", "Examples:", "Exit codes"}) {
    CHECK_THAT(help.out, Contains(text));
  }
  for (const NoiseInfo& noise : noiseRegistry()) CHECK_THAT(help.out, Contains(noise.name));
  for (const char* command :
       {"render", "sample", "validate", "devices", "schema", "preview", "farm"}) {
    INFO(command);
    const test::CliResult sub = runCli({command, "--help"});
    CHECK(sub.exit_code == 0);
    CHECK_THAT(sub.out, Contains("noisefarm"));
  }
}

TEST_CASE("usage errors exit with code 2 as ERROR lines", "[cli]") {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{},
        {"frobnicate"},
        {"render", "--no-such-flag"},
        {"sample"},
        {"sample", "--noise", "perlin-improved", "--seed", "x"}}) {
    const test::CliResult result = runCli(args);
    CHECK(result.exit_code == 2);
    CHECK(result.err.starts_with("ERROR: "));  // as farm log parsers look for errors
  }
}

TEST_CASE("devices lists the OpenCL devices, also as JSON", "[cli]") {
  const test::CliResult table = runCli({"devices"});
  REQUIRE(table.exit_code == 0);
  CHECK_THAT(table.out, Contains("0:0"));
  const test::CliResult json = runCli({"devices", "--json"});
  REQUIRE(json.exit_code == 0);
  const nlohmann::json devices = nlohmann::json::parse(json.out);
  REQUIRE(devices.is_array());
  REQUIRE(!devices.empty());
  for (const char* key : {"id", "platform", "name", "type", "compute_units", "global_memory_bytes",
                          "max_allocation_bytes", "opencl_c_version", "lanes"}) {
    CHECK(devices[0].contains(key));
  }
  for (const nlohmann::json& device : devices) {  // what the kernels are written for
    const int lanes = device["lanes"];
    CHECK((lanes == 1 || lanes == 2 || lanes == 4 || lanes == 8 || lanes == 16));
    if (device["type"] == "gpu") CHECK(lanes == 1);
  }
  const test::CliResult unknown = runCli({"--device", "9:9", "devices"});
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Contains("--device: no device '9:9'"));
}

TEST_CASE("sample prints Perlin's reference values from stdin, in order", "[cli][golden]") {
  const test::GoldenTable golden = test::readGolden("perlin_improved_3d.csv");
  std::ostringstream input;
  input.precision(17);
  input << "# a comment\nx,y,z\n";
  for (std::size_t i = 0; i < golden.values.size(); ++i) {
    input << golden.points[3 * i] << "," << golden.points[3 * i + 1] << ","
          << golden.points[3 * i + 2] << "\n";
  }
  const test::CliResult result = runCli({"sample", "--noise", "perlin-improved"}, input.str());
  REQUIRE(result.exit_code == 0);
  std::istringstream lines(result.out);
  std::string line;
  std::size_t row = 0;
  while (std::getline(lines, line)) {
    REQUIRE(row < golden.values.size());
    INFO("row " << row + 1 << ": " << line);
    CHECK(std::fabs(std::stod(line) - golden.values[row]) <= 1e-5);
    ++row;
  }
  CHECK(row == golden.values.size());
}

TEST_CASE("sample rejects malformed input naming the line", "[cli]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"1,2,3\n4,5\n", "stdin:2"},
      {"1,2,3\n4,x,6\n", "stdin:2"},
      {"# c\n1,2,3\n\n1,2,nan\n", "stdin:4"},
      {"1,2,3,4,5\n", "stdin:1"},
  };
  for (const auto& [input, expected] : cases) {
    INFO(input);
    const test::CliResult result = runCli({"sample", "--noise", "white"}, input);
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Contains(expected));
    CHECK(result.out.empty());
  }
  const test::CliResult dims = runCli({"sample", "--noise", "simplex"}, "1\n");
  CHECK(dims.exit_code == 2);
  CHECK_THAT(dims.err, Contains("simplex noise has dimensions 2 | 3 | 4, got 1"));
  const test::CliResult noise = runCli({"sample", "--noise", "pink"}, "1\n");
  CHECK(noise.exit_code == 2);
  CHECK_THAT(noise.err, Contains("--noise: unknown noise 'pink': must be " + noiseNamesText()));
  const test::CliResult param = runCli({"sample", "--noise", "white", "--param", "a=1"}, "1\n");
  CHECK(param.exit_code == 2);
  CHECK_THAT(param.err, Contains("--param a"));
}

TEST_CASE("render writes the EXR sequence and its PNG, MP4 and GIF previews, nothing else",
          "[cli][render]") {
  test::TempDir dir;
  writeText(dir.path() / "job.toml", kSmallJob);
  const test::CliResult result = runCli({"render", "job.toml"}, "", dir.path());
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  CHECK(dir.files() == std::vector<std::string>{"frames/n.0001.exr", "frames/n.0001.png",
                                                "frames/n.0002.exr", "frames/n.0003.exr",
                                                "frames/n.gif", "frames/n.mp4", "job.toml"});
  // Not a terminal: one plain line per frame for farm logs.
  CHECK_THAT(result.out, Contains("Saved: 'frames/n.0002.exr' (frame 2, device 0:0"));
  CHECK_THAT(result.out, Contains("preview frames/n.mp4"));
  CHECK(test::runProgram("exrheader", {(dir.path() / "frames/n.0002.exr").string()}).exit_code ==
        0);
  // ffprobe sees three frames of the frame size (padded to even sizes for H.264).
  const test::CliResult probe =
      test::runProgram("ffprobe", {"-v", "error", "-count_frames", "-show_entries",
                                   "stream=nb_read_frames,width,height", "-of", "csv=p=0",
                                   (dir.path() / "frames/n.mp4").string()});
  CHECK(probe.out == "48,32,3\n");
  // Tagged BT.709 (matrix, primaries, transfer) in video range, as it was converted.
  const test::CliResult tags =
      test::runProgram("ffprobe", {"-v", "error", "-show_entries",
                                   "stream=color_space,color_primaries,color_transfer,color_range",
                                   "-of", "csv=p=0", (dir.path() / "frames/n.mp4").string()});
  CHECK(tags.out == "tv,bt709,bt709,bt709\n");
}

TEST_CASE("bench measures every device's patterns and every EXR compression", "[cli]") {
  test::TempDir dir;
  const test::CliResult result =
      runCli({"bench", "--json", "--frames", "1", "--width", "64", "--height", "36"}, "",
             dir.path(), {"TMPDIR=" + dir.path().string()});
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  const nlohmann::json bench = nlohmann::json::parse(result.out);
  CHECK(bench["width"] == 64);
  CHECK(bench["seed"] == 1);  // a hashed variant, not seed 0's reference one
  const nlohmann::json devices = nlohmann::json::parse(runCli({"devices", "--json"}).out);
  REQUIRE(bench["devices"].size() == devices.size());
  for (const nlohmann::json& device : bench["devices"]) {
    REQUIRE(device["patterns"].size() == 5);
    for (const nlohmann::json& pattern : device["patterns"]) {
      INFO(pattern.dump());
      CHECK(pattern["msamples_per_second"].get<double>() > 0);
      // The throughput is the frame's samples over its time.
      CHECK(pattern["msamples_per_second"].get<double>() ==
            Approx(64 * 36 / pattern["ms_per_frame"].get<double>() * 1e-3));
    }
  }
  std::vector<std::string> compressions;
  for (const nlohmann::json& exr : bench["exr"]) {
    compressions.push_back(exr["compression"]);
    CHECK(exr["mib"].get<double>() > 0);
  }
  CHECK(compressions == std::vector<std::string>{"none", "zip", "zips", "piz", "dwaa", "dwab"});
  CHECK(dir.files().empty());  // its temporary EXR (under $TMPDIR) is gone

  const test::CliResult bad = runCli({"bench", "--frames", "0"}, "", dir.path());
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Contains("--frames"));
}

TEST_CASE("render chooses previews by --preview; without ffmpeg there are no videos",
          "[cli][render]") {
  test::TempDir dir;
  writeText(dir.path() / "job.toml", kSmallJob);
  const test::CliResult none = runCli({"render", "job.toml", "--preview", "none"}, "", dir.path());
  REQUIRE(none.exit_code == 0);
  CHECK(dir.files() == std::vector<std::string>{"frames/n.0001.exr", "frames/n.0002.exr",
                                                "frames/n.0003.exr", "job.toml"});
  const test::CliResult gif = runCli({"render", "job.toml", "--preview", "gif"}, "", dir.path());
  REQUIRE(gif.exit_code == 0);
  CHECK(std::filesystem::exists(dir.path() / "frames/n.gif"));
  CHECK(!std::filesystem::exists(dir.path() / "frames/n.0001.png"));

  test::TempDir other;
  writeText(other.path() / "job.toml", kSmallJob);
  const test::CliResult bad =
      runCli({"render", "job.toml", "--preview", "png,avi"}, "", other.path());
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Contains("--preview") && Contains("png | mp4 | gif"));
  CHECK(other.files() == std::vector<std::string>{"job.toml"});
  // No ffmpeg: the frames and the PNG, and a note.
  const test::CliResult missing =
      runCli({"render", "job.toml"}, "", other.path(), {"NOISEFARM_FFMPEG=/nonexistent/ffmpeg"});
  CHECK(missing.exit_code == 0);
  CHECK_THAT(missing.err, Contains("ffmpeg not found"));
  // An ffmpeg that fails: exit code 3, and no partial video under any name.
  const test::CliResult failing =
      runCli({"render", "job.toml"}, "", other.path(), {"NOISEFARM_FFMPEG=false"});
  CHECK(failing.exit_code == 3);
  CHECK(other.files() == std::vector<std::string>{"frames/n.0001.exr", "frames/n.0001.png",
                                                  "frames/n.0002.exr", "frames/n.0003.exr",
                                                  "job.toml"});
}

TEST_CASE("previews show data as data: grey ramps without the sRGB curve, colours with it",
          "[cli][render]") {
  // A signed noise's values centre on the middle of the display range: mid grey as data.
  const auto meanCode = [](const std::vector<std::string>& settings) {
    test::TempDir dir;
    std::vector<std::string> args = {
        "render",    "examples/fbm.toml",
        "--frames",  "1",
        "--preview", "png",
        "--set",     "output.width=256",
        "--set",     "output.height=128",
        "--set",     "output.path=" + (dir.path() / "f.####.exr").string()};
    for (const std::string& setting : settings) args.insert(args.end(), {"--set", setting});
    const test::CliResult result = runCli(args, "", test::sourceDir());
    INFO(result.err);
    REQUIRE(result.exit_code == 0);
    const Png png = readPng(dir.path() / "f.0001.png");
    REQUIRE(!png.rgb.empty());
    double sum = 0;
    for (const std::uint8_t code : png.rgb) sum += code;
    return sum / static_cast<double>(png.rgb.size());
  };
  const double data = meanCode({"pattern.ramp=grey"});
  CHECK(data == Approx(128).margin(20));
  // Through sRGB (asked for, or by a colour ramp), the same values are brighter: 0.5 is 188.
  CHECK(meanCode({"pattern.ramp=grey", "preview.transfer=srgb"}) > data + 35);
  CHECK(meanCode({"pattern.ramp=marble"}) > data + 20);
}

TEST_CASE("render --frames and --set override the job", "[cli][render]") {
  test::TempDir dir;
  writeText(dir.path() / "job.toml", kSmallJob);
  // The job file after a --set is the job, not a second value of --set.
  const test::CliResult result =
      runCli({"--quiet", "render", "--frames", "7", "--set", "preview.png=false", "--set",
              "output.path=single.exr", "job.toml"},
             "", dir.path());
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  CHECK(result.out.empty());
  CHECK(dir.files() == std::vector<std::string>{"job.toml", "single.exr"});
}

TEST_CASE("a job needing more host memory than allowed is refused before rendering", "[cli]") {
  test::TempDir dir;
  const test::CliResult result = runCli({"render", "--frames", "1-3", "--set", "output.width=1920",
                                         "--set", "output.height=1080", "--max-memory", "64"},
                                        "", dir.path());
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Contains("--max-memory: 1920x1080 frames on 1 device(s) need about") &&
                             Contains("raise the limit with --max-memory"));
  CHECK(dir.files().empty());
  // The same job within its limit renders.
  const test::CliResult within =
      runCli({"render", "--frames", "1", "--preview", "none", "--output", "none", "--set",
              "output.width=1920", "--set", "output.height=1080", "--max-memory", "4096"},
             "", dir.path());
  CHECK(within.exit_code == 0);
}

TEST_CASE("the pixel limit names --max-pixels, which raises it within its bounds", "[cli][job]") {
  test::TempDir dir;
  const std::vector<std::string> large = {"--set", "output.width=20000", "--set",
                                          "output.height=20000"};
  std::vector<std::string> args = {"validate"};
  args.insert(args.end(), large.begin(), large.end());
  const test::CliResult refused = runCli(args, "", dir.path());
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.err, Contains("20000 x 20000 is more than the 268435456 pixels") &&
                              Contains("--max-pixels"));
  args.insert(args.end(), {"--max-pixels", "400000000"});
  CHECK(runCli(args, "", dir.path()).exit_code == 0);
  // Above what the kernels' 32-bit pixel indices allow, or below one pixel: the flag's error.
  for (const char* bad : {"2000000000", "0", "many"}) {
    const test::CliResult result =
        runCli({"render", "--max-pixels", bad, "--frames", "1"}, "", dir.path());
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Contains("--max-pixels"));
  }
  // A lowered limit is kept by the farm's tasks.
  const test::CliResult script =
      runCli({"farm", "slurm", "--chunks", "2", "--max-pixels", "5000000"}, "", dir.path());
  REQUIRE(script.exit_code == 0);
  CHECK_THAT(script.out, Contains("--max-pixels 5000000"));
  CHECK(dir.files().empty());
}

TEST_CASE("a job whose buffers exceed a device's memory is refused naming the limit", "[cli]") {
  // 1920 x 1080 values are 8 MiB a frame slot: more than a 4 MiB device holds, unless banded.
  const std::vector<std::string> args = {"render",
                                         "--set",
                                         "pattern.type=perlin-improved",
                                         "--set",
                                         "output.width=1920",
                                         "--set",
                                         "output.height=1080",
                                         "--frames",
                                         "1",
                                         "--preview",
                                         "none",
                                         "--csv"};
  test::TempDir small;
  const test::CliResult refused = runCli(args, "", small.path(), {"NOISEFARM_DEVICE_MEMORY_MIB=4"});
  CHECK(refused.exit_code == 1);
  CHECK_THAT(refused.err, Contains("has 4 MiB of memory") && Contains("--max-tile"));
  CHECK(small.files().empty());
  // In bands of 64 rows it fits, and renders the same frame.
  std::vector<std::string> banded_args = args;
  banded_args.insert(banded_args.end(), {"--max-tile", "122880"});
  const test::CliResult banded =
      runCli(banded_args, "", small.path(), {"NOISEFARM_DEVICE_MEMORY_MIB=4"});
  REQUIRE(banded.exit_code == 0);
  test::TempDir whole;
  REQUIRE(runCli(args, "", whole.path()).exit_code == 0);
  CHECK(test::readFile(small.path() / "out/noise.0001.csv") ==
        test::readFile(whole.path() / "out/noise.0001.csv"));
}

TEST_CASE("output paths are file names, never shell: metacharacters stay literal", "[cli]") {
  test::TempDir dir;
  const test::CliResult result =
      runCli({"render", "--frames", "1", "--preview", "none", "--set", "output.width=8", "--set",
              "output.height=8", "--set", "output.path=$(touch pwned);`touch pwned`/n.####.exr"},
             "", dir.path());
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  CHECK(dir.files() == std::vector<std::string>{"$(touch pwned);`touch pwned`/n.0001.exr"});
}

TEST_CASE("a bad job exits with code 2, names the key, and creates no file", "[cli][job]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[output]\nwidth = 0\n", "job.toml:2: output.width"},
      {"[output]\nfps = -24\n", "output.fps"},
      {"[output]\nfps = nan\n", "output.fps"},
      {"[output]\nwidth = 60000\nheight = 60000\n", "output.width"},
      {"[output]\nframes = \"5-1\"\n", "output.frames"},
      {"[output]\nframes = \"1-3\"\npath = \"frames/n.exr\"\n", "output.path"},
      {"[output]\npath = \"blocker/sub/n.####.exr\"\n", "output.path: cannot create the folder"},
      {"[output]\npath = \"taken/n.####.exr\"\n", "'taken/n.0001.exr' is a folder, not a file"},
      {"[output]\nnosuch = 1\n", "output.nosuch: unknown key"},
      {"[pattern]\nfrequency = 4\n", "pattern.type: missing"},
      {"[pattern]\ntype = \"nope\"\n", "pattern.type: must be"},
  };
  for (const auto& [text, expected] : cases) {
    INFO(text);
    test::TempDir dir;
    writeText(dir.path() / "blocker", "a file where a folder should be");
    std::filesystem::create_directories(dir.path() / "taken/n.0001.exr");  // where a frame goes
    const bool has_pattern = text.find("[pattern]") != std::string::npos;
    writeText(dir.path() / "job.toml", text + (has_pattern ? "" : "[pattern]\ntype = \"white\"\n"));
    for (const char* command : {"validate", "render"}) {
      const test::CliResult result = runCli({command, "job.toml"}, "", dir.path());
      CHECK(result.exit_code == 2);
      CHECK_THAT(result.err, Contains(expected));
      CHECK(dir.files() == std::vector<std::string>{"blocker", "job.toml"});
    }
  }
  test::TempDir dir;
  const test::CliResult missing = runCli({"render", "missing.toml"}, "", dir.path());
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Contains("missing.toml"));
  const test::CliResult set = runCli({"render", "--set", "output.width=-5"}, "", dir.path());
  CHECK(set.exit_code == 2);
  CHECK_THAT(set.err, Contains("--set: output.width"));
  CHECK(dir.files().empty());
}

TEST_CASE("validate accepts the default job and prints it resolved", "[cli][job]") {
  const test::CliResult result = runCli({"validate", "--print"});
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.out, Contains("[output]"));
  CHECK_THAT(result.out, Contains("type = \"fire\""));
  const test::CliResult summary = runCli({"validate"});
  CHECK(summary.exit_code == 0);
  CHECK_THAT(summary.out, Contains("valid"));
}

TEST_CASE("README's validate example prints what noisefarm prints, its job hash too",
          "[cli][docs]") {
  const test::CliResult validated =
      runCli({"validate", "examples/perlin.toml"}, "", test::sourceDir());
  REQUIRE(validated.exit_code == 0);
  INFO("README.md shows `noisefarm validate examples/perlin.toml` printing:\n" << validated.out);
  CHECK_THAT(test::readFile(test::sourceDir() / "README.md"), Contains(validated.out));
}

TEST_CASE("every example job the help and README name exists", "[cli][docs]") {
  const test::CliResult manual = runCli({"manpage"});
  REQUIRE(manual.exit_code == 0);
  const std::string text = manual.out + test::readFile(test::sourceDir() / "README.md");
  const std::regex example(R"(examples/[A-Za-z0-9_.-]+\.toml)");
  int named = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), example);
       it != std::sregex_iterator(); ++it, ++named) {
    INFO(it->str());
    CHECK(std::filesystem::is_regular_file(test::sourceDir() / it->str()));
  }
  CHECK(named > 5);
}

TEST_CASE("every source file carries the licence's SPDX identifier, and LICENSE is Apache-2.0",
          "[docs]") {
  // Code, kernels, scripts, build files and example jobs: the identifier on the first line, or
  // the second after a script's #! line.
  const std::string identifier = "SPDX-License-Identifier: Apache-2.0";
  const std::vector<std::string> extensions = {".cpp", ".h",  ".cl",    ".in",
                                               ".sh",  ".py", ".cmake", ".toml"};
  int checked = 0;
  for (const char* folder : {"runtime", "kernels", "cli", "python", "tests", "bench", "scripts",
                             "cmake", "docs", "examples", ".ci"}) {
    for (const auto& entry :
         std::filesystem::recursive_directory_iterator(test::sourceDir() / folder)) {
      const std::filesystem::path& path = entry.path();
      const bool source = std::find(extensions.begin(), extensions.end(),
                                    path.extension().string()) != extensions.end() ||
                          path.filename() == "CMakeLists.txt" || path.filename() == "run";
      // The fuzzers' corpora and kept inputs are data.
      const bool fuzz_data = path.string().find("/tests/fuzz/") != std::string::npos &&
                             path.extension() != ".cpp" && path.filename() != "CMakeLists.txt";
      if (!entry.is_regular_file() || !source || fuzz_data) continue;
      std::ifstream in(path);
      std::string first, second;
      std::getline(in, first);
      std::getline(in, second);
      INFO(path.string());
      CHECK((first.find(identifier) != std::string::npos ||
             (first.rfind("#!", 0) == 0 && second.find(identifier) != std::string::npos)));
      ++checked;
    }
  }
  CHECK(checked > 250);
  CHECK_THAT(test::readFile(test::sourceDir() / "LICENSE"),
             Contains("Apache License") && Contains("Version 2.0, January 2004"));
  CHECK_THAT(test::readFile(test::sourceDir() / "CMakeLists.txt"), Contains(identifier));
}

TEST_CASE("docs/jobs.md shows the schema noisefarm validates against", "[cli][docs]") {
  const test::CliResult schema = runCli({"schema", "--markdown"});
  REQUIRE(schema.exit_code == 0);
  const std::string docs = test::readFile(test::sourceDir() / "docs/jobs.md");
  INFO("regenerate with: noisefarm schema --markdown, into docs/jobs.md");
  CHECK_THAT(docs, Contains(schema.out));
}

TEST_CASE("the same job renders byte-identical files in two processes", "[cli][render]") {
  // SOURCE_DATE_EPOCH fixes the capture date, the one attribute that changes between runs.
  const std::vector<std::string> environment = {"SOURCE_DATE_EPOCH=1700000000"};
  test::TempDir a, b;
  for (const test::TempDir* dir : {&a, &b}) {
    writeText(dir->path() / "job.toml", kSmallJob);
    REQUIRE(runCli({"render", "job.toml"}, "", dir->path(), environment).exit_code == 0);
  }
  for (const char* name : {"frames/n.0001.exr", "frames/n.0003.exr", "frames/n.0001.png"}) {
    INFO(name);
    const std::string first = test::readFile(a.path() / name);
    CHECK(!first.empty());
    CHECK(first == test::readFile(b.path() / name));
  }
}

TEST_CASE(
    "render --fast deflates at level 1 unless --set names a level, and --writers changes no pixel",
    "[cli][render]") {
  const std::vector<std::string> environment = {"SOURCE_DATE_EPOCH=1700000000"};
  test::TempDir fast;
  writeText(fast.path() / "job.toml", kSmallJob);
  REQUIRE(runCli({"render", "job.toml", "--fast"}, "", fast.path(), environment).exit_code == 0);
  CHECK(Imf::InputFile((fast.path() / "frames/n.0002.exr").c_str()).header().compression() ==
        Imf::ZIP_COMPRESSION);
  CHECK_THAT(runCli({"validate", "--print", "--fast"}).out, Contains("zip_level = 1"));
  CHECK_THAT(runCli({"validate", "--print", "--fast", "--set", "output.zip_level=7"}).out,
             Contains("zip_level = 7"));

  // Three writers and one write the same files (the job, output path included, is in each).
  test::TempDir one, three;
  for (const auto& [dir, count] : {std::pair{&one, "1"}, {&three, "3"}}) {
    INFO("--writers " << count);
    writeText(dir->path() / "job.toml", kSmallJob);
    REQUIRE(runCli({"render", "job.toml", "--writers", count}, "", dir->path(), environment)
                .exit_code == 0);
  }
  for (const char* name : {"frames/n.0001.exr", "frames/n.0002.exr", "frames/n.0003.exr"}) {
    INFO(name);
    const std::string first = test::readFile(one.path() / name);
    CHECK(!first.empty());
    CHECK(first == test::readFile(three.path() / name));
  }
  test::TempDir refused;
  const test::CliResult zero = runCli({"render", "--writers", "0"}, "", refused.path());
  CHECK(zero.exit_code == 2);
  CHECK_THAT(zero.err, Contains("--writers"));
  CHECK(refused.files().empty());
}

TEST_CASE("a kernel that does not build is reported with its file:line and options", "[cli]") {
  // A copy of the kernels with an error in noise/white.cl, loaded through NOISEFARM_KERNEL_DIR.
  test::TempDir dir;
  const std::filesystem::path kernels = dir.path() / "kernels";
  std::filesystem::copy(test::sourceDir() / "kernels", kernels,
                        std::filesystem::copy_options::recursive);
  const std::string text = test::readFile(kernels / "noise" / "white.cl");
  writeText(kernels / "noise" / "white.cl", text + "\nthis is not OpenCL C;\n");
  const int broken_line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 2;
  const test::CliResult result = runCli({"sample", "--noise", "white"}, "1,2\n", {},
                                        {"NOISEFARM_KERNEL_DIR=" + kernels.string()});
  CHECK(result.exit_code == 1);
  CHECK_THAT(result.err, Contains("did not build on device"));
  CHECK_THAT(result.err, Contains("-cl-std=CL1.2"));
  CHECK_THAT(result.err, Contains("noise/white.cl:" + std::to_string(broken_line)));
}

TEST_CASE("every example job validates and renders", "[cli][examples]") {
  std::size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::sourceDir() / "examples")) {
    if (entry.path().extension() != ".toml") continue;
    ++count;
    INFO(entry.path());
    const test::CliResult result = runCli({"validate", entry.path().string()});
    CHECK(result.exit_code == 0);
    CHECK(result.err.empty());
    // Its first frame, small.
    test::TempDir dir;
    const test::CliResult render =
        runCli({"render", entry.path().string(), "--frames", "1", "--set", "output.width=64",
                "--set", "output.height=36", "--set", "output.path=f.####.exr", "--quiet"},
               "", dir.path());
    CHECK(render.exit_code == 0);
    CHECK(std::filesystem::exists(dir.path() / "f.0001.exr"));
  }
  CHECK(count >= 2);
}

TEST_CASE("render writes derivative channels when the job asks", "[cli][render]") {
  test::TempDir dir;
  writeText(dir.path() / "job.toml", kSmallJob);
  const test::CliResult result =
      runCli({"-q", "render", "job.toml", "--frames", "2", "--set", "output.derivatives=true"}, "",
             dir.path());
  REQUIRE(result.exit_code == 0);
  const test::CliResult header =
      test::runProgram("exrheader", {(dir.path() / "frames/n.0002.exr").string()});
  for (const char* channel : {"dx, 16-bit", "dy, 16-bit", "dz, 16-bit", "R, 16-bit"}) {
    CHECK_THAT(header.out, Contains(channel));
  }
  CHECK_THAT(header.out, !Contains("dw,"));
}

TEST_CASE("values a half cannot hold are clamped, said in a warning and counted in --stats",
          "[cli][render]") {
  test::TempDir dir;
  // A steep fBm's derivatives (gain 2, lacunarity 3.5, 16 octaves) pass 65504 everywhere.
  const test::CliResult result = runCli({"render",
                                         "--set",
                                         "pattern.type=fbm",
                                         "--set",
                                         "pattern.gain=2",
                                         "--set",
                                         "pattern.lacunarity=3.5",
                                         "--set",
                                         "pattern.octaves=16",
                                         "--set",
                                         "output.derivatives=true",
                                         "--set",
                                         "output.width=32",
                                         "--set",
                                         "output.height=16",
                                         "--frames",
                                         "1",
                                         "--preview",
                                         "none",
                                         "--stats",
                                         "stats.json"},
                                        "", dir.path());
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.err, Contains("WARNING: frame 1: ") &&
                             Contains("value(s) beyond what half holds stored as +-65504"));
  const nlohmann::json stats = nlohmann::json::parse(test::readFile(dir.path() / "stats.json"));
  CHECK(stats["out_of_range"]["clamped"].get<std::uint64_t>() > 0);
  CHECK(stats["out_of_range"]["nan"].get<std::uint64_t>() == 0);
}

TEST_CASE("plot draws render --csv signals into a PNG; bad CSV exits with 2", "[cli][plot]") {
  test::TempDir dir;
  writeText(dir.path() / "a.csv", "x,value\n0,0.5\n1,-0.25\n2,1\n");
  writeText(dir.path() / "b.csv", "x,value\n0,1\n2,0\n");
  const test::CliResult plot =
      runCli({"plot", "a.csv", "b.csv", "-o", "p.png", "--width", "200", "--height", "100"}, "",
             dir.path());
  CHECK(plot.exit_code == 0);
  const Png png = readPng(dir.path() / "p.png");
  CHECK(png.width == 200);
  CHECK(png.height == 100);
  // White paper with lines on it.
  const auto ink = std::count_if(png.rgb.begin(), png.rgb.end(), [](int c) { return c < 200; });
  CHECK(ink > 200);
  CHECK(ink < static_cast<long>(png.rgb.size()) / 10);

  // Axes: the value ticks' labels are lines of text in the left margin (the signals stay right
  // of the axis), the x ticks' a line below it, and the legend a line of text for each file.
  const test::CliResult large =
      runCli({"plot", "a.csv", "b.csv", "-o", "large.png", "--width", "640", "--height", "400"}, "",
             dir.path());
  REQUIRE(large.exit_code == 0);
  const Png axes = readPng(dir.path() / "large.png");
  CHECK(inkRuns(axes, 24, 56, 46, 358) >= 3);    // tick labels, each a run of rows
  CHECK(inkRuns(axes, 70, 620, 366, 382) == 1);  // the x ticks' labels, one line
  CHECK(inkRuns(axes, 100, 300, 0, 40) == 2);    // the legend: a.csv and b.csv

  writeText(dir.path() / "bad.csv", "x,value\n0,zero\n");
  const test::CliResult bad = runCli({"plot", "bad.csv", "-o", "q.png"}, "", dir.path());
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Contains("bad.csv:2"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "q.png"));
  CHECK(runCli({"plot", "missing.csv"}, "", dir.path()).exit_code == 2);
}

TEST_CASE("sample --job evaluates a job's whole pattern tree", "[cli][sample]") {
  test::TempDir dir;
  writeText(dir.path() / "noise.toml", "[pattern]\ntype = \"simplex\"\nseed = 3\n");
  writeText(dir.path() / "fbm.toml",
            "[pattern]\ntype = \"fbm\"\nseed = 3\noctaves = 1\n[pattern.noise]\ntype = "
            "\"simplex\"\n");
  const std::string points = "0.5,1.25,3\n-7,2.5,0.125\n";
  const test::CliResult noise = runCli({"sample", "--noise", "simplex", "--seed", "3"}, points);
  REQUIRE(noise.exit_code == 0);
  CHECK(runCli({"sample", "--job", "noise.toml"}, points, dir.path()).out == noise.out);
  // One octave of a fractal is its basis noise.
  CHECK(runCli({"sample", "--job", "fbm.toml"}, points, dir.path()).out == noise.out);
  const test::CliResult four =
      runCli({"sample", "--job", "fbm.toml", "--set", "pattern.octaves=4"}, points, dir.path());
  CHECK(four.exit_code == 0);
  CHECK(four.out != noise.out);

  const test::CliResult automatic =
      runCli({"sample", "--job", "fbm.toml", "--set", "pattern.octaves=auto"}, points, dir.path());
  CHECK(automatic.exit_code == 2);
  CHECK_THAT(automatic.err, Contains("pattern.octaves") && Contains("needs a frame"));
  CHECK(runCli({"sample", "--job", "noise.toml"}, "0.5,1\n", dir.path()).exit_code == 2);
  CHECK(
      runCli({"sample", "--job", "noise.toml", "--noise", "white"}, points, dir.path()).exit_code ==
      2);
}

TEST_CASE("completion bash completes subcommands, options, noise names and job keys", "[cli]") {
  test::TempDir dir;
  const test::CliResult script = runCli({"completion", "bash"});
  REQUIRE(script.exit_code == 0);
  writeText(dir.path() / "noisefarm.bash", script.out);
  // Each line: what is typed before Tab. Split into COMP_WORDS as bash does, at blanks and at
  // '=' and ':' (COMP_WORDBREAKS: "a=b" is a, =, b); prints the line as the completions would
  // make it, readline replacing only the last word's piece after its last break.
  writeText(dir.path() / "complete.sh",
            "[[ -n $2 ]] && source \"$2\"\n"
            "source \"$1\"\n"
            "while IFS= read -r line; do\n"
            "  read -r -a spaced <<< \"$line\"; COMP_WORDS=()\n"
            "  for w in \"${spaced[@]}\"; do\n"
            "    while [[ $w =~ ^([^=:]*)([=:])(.*)$ ]]; do\n"
            "      [[ -n ${BASH_REMATCH[1]} ]] && COMP_WORDS+=(\"${BASH_REMATCH[1]}\")\n"
            "      COMP_WORDS+=(\"${BASH_REMATCH[2]}\"); w=${BASH_REMATCH[3]}\n"
            "    done\n"
            "    [[ -n $w ]] && COMP_WORDS+=(\"$w\")\n"
            "  done\n"
            "  [[ $line == *' ' ]] && COMP_WORDS+=('')\n"
            "  COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 )); COMP_LINE=$line; COMP_POINT=${#line}\n"
            "  COMPREPLY=(); _noisefarm\n"
            "  piece=${COMP_WORDS[COMP_CWORD]}; [[ $piece == [=:] ]] && piece=''\n"
            "  out=(); for r in \"${COMPREPLY[@]}\"; do out+=(\"${line%\"$piece\"}$r\"); done\n"
            "  echo \"${out[*]}\"\n"
            "done\n");
  const std::string typed =
      "noisefarm ren\n"
      "noisefarm sample --noise perlin-c\n"
      "noisefarm render --set pattern.octa\n"
      "noisefarm render --set output.compression=pi\n"
      "noisefarm render --set output.pixel=\n"
      "noisefarm render --fa\n"
      "noisefarm farm slurm --chu\n"
      "noisefarm --devi\n";
  const std::string expected =
      "noisefarm render\n"
      "noisefarm sample --noise perlin-classic\n"
      "noisefarm render --set pattern.octaves= noisefarm render --set pattern.octaves=auto\n"
      "noisefarm render --set output.compression=piz\n"
      "noisefarm render --set output.pixel=float noisefarm render --set output.pixel=half\n"
      "noisefarm render --fast\n"
      "noisefarm farm slurm --chunks\n"
      "noisefarm --device noisefarm --devices\n";
  // Without bash-completion, and with it loaded first (Debian's default for interactive shells).
  const std::string script_path = (dir.path() / "complete.sh").string();
  const std::string completion_path = (dir.path() / "noisefarm.bash").string();
  const test::CliResult plain = test::runProgram("bash", {script_path, completion_path}, typed);
  REQUIRE(plain.exit_code == 0);
  CHECK(plain.out == expected);
  const std::filesystem::path bash_completion = "/usr/share/bash-completion/bash_completion";
  if (std::filesystem::exists(bash_completion)) {
    const test::CliResult loaded =
        test::runProgram("bash", {script_path, completion_path, bash_completion.string()}, typed);
    REQUIRE(loaded.exit_code == 0);
    CHECK(loaded.out == expected);
  } else {
    WARN("bash-completion is not installed: completion checked without it only");
  }
  CHECK(runCli({"completion", "zsh"}).exit_code == 2);
}

TEST_CASE("manpage documents every subcommand and every option --help lists", "[cli]") {
  const test::CliResult man = runCli({"manpage"});
  REQUIRE(man.exit_code == 0);
  CHECK(man.out.starts_with(".\\\" noisefarm(1)"));
  CHECK_THAT(man.out, Contains(".TH NOISEFARM 1"));
  // roff writes a '-' as "\-".
  auto roff = [](std::string text) {
    for (std::size_t at = text.find('-'); at != std::string::npos; at = text.find('-', at + 2)) {
      text.replace(at, 1, "\\-");
    }
    return text;
  };
  const std::string help = runCli({"--help"}).out;
  std::istringstream lines(help.substr(help.find("Subcommands:")));
  std::string line;
  std::getline(lines, line);
  int subcommands = 0;
  while (std::getline(lines, line) && line.starts_with("  ")) {
    const std::string name = line.substr(2, line.find(' ', 2) - 2);
    CAPTURE(name);
    CHECK_THAT(man.out, Contains(".SS \"noisefarm " + name + "\""));
    ++subcommands;
    // Every long option of the subcommand's own --help.
    std::istringstream options(runCli({name, "--help"}).out);
    std::string option_line;
    while (std::getline(options, option_line)) {
      const std::size_t at = option_line.find("--");
      if (!option_line.starts_with("  -") || at == std::string::npos) continue;
      const std::string option = option_line.substr(at, option_line.find_first_of(" ,", at) - at);
      if (option == "--help") continue;
      CAPTURE(option);
      CHECK_THAT(man.out, Contains(roff(option)));
    }
  }
  CHECK(subcommands >= 10);
}

TEST_CASE("every environment variable the sources read is in --help and the manual's ENVIRONMENT",
          "[cli][docs]") {
  const std::string help = runCli({"--help"}).out;
  const std::string man = runCli({"manpage"}).out;
  for (const char* section : {".SH EXIT STATUS", ".SH ENVIRONMENT", ".SH FILES"}) {
    CHECK_THAT(man, Contains(section));
  }
  const std::size_t environment = man.find(".SH ENVIRONMENT");
  const std::string man_environment =
      man.substr(environment, man.find(".SH", environment + 1) - environment);
  // Every getenv("NAME") of the library and the CLI (the sources, not the table, so a
  // variable read without a line in the table fails here).
  const std::regex getenv_call(R"re(getenv\("([A-Z_]+)"\))re");
  int variables = 0;
  for (const char* folder : {"runtime", "cli"}) {
    for (const auto& entry :
         std::filesystem::recursive_directory_iterator(test::sourceDir() / folder)) {
      if (!entry.is_regular_file() || entry.path().extension() != ".cpp") continue;
      std::ifstream in(entry.path());
      const std::string text((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
      for (auto match = std::sregex_iterator(text.begin(), text.end(), getenv_call);
           match != std::sregex_iterator(); ++match) {
        const std::string name = (*match)[1];
        CAPTURE(entry.path().string(), name);
        CHECK_THAT(help.substr(help.find("Environment:")), Contains(name));
        CHECK_THAT(man_environment, Contains(name));
        ++variables;
      }
    }
  }
  CHECK(variables >= 10);
  CHECK_THAT(help, Contains("Files:"));
  CHECK_THAT(help, Contains(".nflock"));
}

TEST_CASE(
    "noisefarm --version names the commit, OpenEXR and every OpenCL platform with its version",
    "[cli]") {
  const test::CliResult version = runCli({"--version"});
  REQUIRE(version.exit_code == 0);
  std::istringstream lines(version.out);
  std::string line;
  std::getline(lines, line);
  CHECK(line == std::string("noisefarm ") + noisefarm::kVersion);
  std::getline(lines, line);
  CHECK(std::regex_match(line,
                         std::regex("commit ([0-9a-f]{12}(-dirty)?|.+-g[0-9a-f]{12}.*|unknown)")));
  std::getline(lines, line);
  CHECK(std::regex_match(line, std::regex(R"(OpenEXR 3\.\d+\.\d+.*)")));
  std::getline(lines, line);
  CHECK(std::regex_match(line, std::regex(R"(OpenColorIO (2\.\d+\.\d+.*|none))")));
  const std::vector<noisefarm::DeviceInfo> devices = noisefarm::listDevices();
  if (devices.empty()) {
    CHECK_THAT(version.out, Contains("OpenCL: no platform found"));
  } else {
    CHECK_THAT(version.out, Contains("OpenCL platform 0: " + devices.front().platform + " (" +
                                     devices.front().platform_version + ")"));
  }
}

TEST_CASE("analyze measures a job's frames or EXR files, as a table, JSON or Markdown, and draws",
          "[cli][analyze]") {
  test::TempDir dir;
  writeText(dir.path() / "job.toml", kSmallJob);
  const test::CliResult json =
      runCli({"analyze", "job.toml", "--json", "-o", "a.png"}, "", dir.path());
  INFO(json.err);
  REQUIRE(json.exit_code == 0);
  const nlohmann::json a = nlohmann::json::parse(json.out);
  CHECK(a["width"] == 48);
  CHECK(a["height"] == 32);
  CHECK(a["frames"] == nlohmann::json::array({1, 2}));  // the first two of 1-3
  CHECK(a["samples"] == 2 * 48 * 32);
  CHECK(a["temporal_correlation"]["pairs"].size() == 1);
  CHECK(a["seam"].is_null());  // no period
  CHECK(a["range"]["min"] >= a["documented_range"]["min"]);
  CHECK(a["range"]["max"] <= a["documented_range"]["max"]);
  CHECK(a["spectrum"]["slope"].is_number());
  CHECK(a["histogram"]["counts"].size() == 64);
  const Png figure = readPng(dir.path() / "a.png");
  CHECK(figure.width == 968);
  CHECK(figure.height == 748);
  // Each panel has a title above it and ticks with labels left of and below it: the histogram's
  // (top right, its data area at x 548..948, y 30..330) fraction ticks, a line of text each.
  CHECK(inkRuns(figure, 506, 540, 34, 336) >= 4);
  CHECK(inkRuns(figure, 548, 948, 0, 26) == 1);     // its title
  CHECK(inkRuns(figure, 548, 948, 336, 352) == 1);  // its value ticks' labels
  CHECK(inkRuns(figure, 64, 464, 380, 400) == 1);   // the 2D spectrum's title

  const test::CliResult table = runCli({"analyze", "job.toml", "--frames", "1-3", "--bins", "8",
                                        "--fit", "0.05,0.5", "--figure", "none"},
                                       "", dir.path());
  CHECK(table.exit_code == 0);
  CHECK_THAT(table.out, Contains("48x32, 3 frames"));
  CHECK_THAT(table.out, Contains("over 0.05 .. 0.5"));
  CHECK_THAT(table.out, Contains("over 2 pairs of frames"));
  const test::CliResult markdown =
      runCli({"analyze", "--noise", "white", "--set", "output.width=64", "--set",
              "output.height=64", "--set", "pattern.period=[16, 16, 16]", "--set",
              "pattern.frequency=16", "--markdown", "--figure", "none"},
             "", dir.path());
  CHECK(markdown.exit_code == 0);
  CHECK_THAT(markdown.out, Contains("| range | mean |"));
  // The row's seams column (the 7th) holds numbers: the pattern has a period.
  const std::string row =
      markdown.out.substr(markdown.out.rfind("\n|", markdown.out.size() - 2) + 1);
  std::vector<std::string> columns;
  std::stringstream cells(row);
  for (std::string cell; std::getline(cells, cell, '|');) columns.push_back(cell);
  REQUIRE(columns.size() >= 9);  // "" then 8 columns
  CHECK_THAT(columns[7], Contains(","));
  CHECK_THAT(columns[7], !Contains("—"));

  // EXR frames, read as a sequence.
  REQUIRE(runCli({"render", "job.toml", "--preview", "none"}, "", dir.path()).exit_code == 0);
  const test::CliResult files = runCli({"analyze", "frames/n.0001.exr", "frames/n.0002.exr",
                                        "--channel", "r", "--json", "-o", "none"},
                                       "", dir.path());
  INFO(files.err);
  REQUIRE(files.exit_code == 0);
  const nlohmann::json f = nlohmann::json::parse(files.out);
  CHECK(f["frames"].size() == 2);
  CHECK(f["seam"].is_object());  // nothing known of a file: measured
}

TEST_CASE("analyze refuses bad arguments with exit code 2 before any work, and writes nothing",
          "[cli][analyze]") {
  test::TempDir dir;
  writeText(dir.path() / "job.toml", kSmallJob);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"job.toml", "--fit", "0.3,0.2"}, "--fit"},
      {{"job.toml", "--fit", "0.25,0.26"}, "--fit"},  // no two bins of a 48x32 frame
      {{"--noise", "no-such-noise"}, "pattern.type"},
      {{"job.toml", "--set", "pattern.octaves=x"}, "pattern"},
      {{"job.toml", "frame.exr"}, "frame.exr"},
      {{"frame.exr", "--set", "output.width=8"}, "--set"},
      {{"job.toml", "--bins", "0"}, "--bins"},
      {{"job.toml", "--channel", "q"}, "--channel"},
      {{"job.toml", "--figure", "no/such/folder/a.png"}, "--figure"},
      {{"job.toml", "--set", "output.width=1", "--set", "output.height=1"}, "2 pixels"},
  };
  for (const auto& [args, named] : cases) {
    std::vector<std::string> command = {"analyze"};
    std::string shown;
    for (const std::string& arg : args) shown += arg + " ";
    if (shown.find("--figure") == std::string::npos)
      command.insert(command.end(), {"-o", "fig.png"});
    command.insert(command.end(), args.begin(), args.end());
    const test::CliResult result = runCli(command, "", dir.path());
    INFO(shown << "\n" << result.err);
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Contains(named));
    CHECK(dir.files() == std::vector<std::string>{"job.toml"});
  }
}

TEST_CASE("built programs are kept in noisefarm's cache; damaged entries are built again",
          "[cli][cache]") {
  test::TempDir dir;
  writeText(dir.path() / "job.toml", kSmallJob);
  const std::string cache = (dir.path() / "cache").string();
  // The same job and date each time, so that equal pixels are equal files.
  auto render = [&](std::vector<std::string> environment) {
    environment.emplace_back("SOURCE_DATE_EPOCH=0");
    const test::CliResult result =
        runCli({"--quiet", "render", "job.toml", "--frames", "1", "--preview", "none"}, "",
               dir.path(), environment);
    INFO(result.err);
    REQUIRE(result.exit_code == 0);
    return test::readFile(dir.path() / "frames/n.0001.exr");
  };
  auto entries = [&](const std::string& extension) {
    std::vector<std::filesystem::path> files;
    if (std::filesystem::exists(cache + "/programs")) {
      for (const auto& entry : std::filesystem::directory_iterator(cache + "/programs")) {
        if (entry.path().extension() == extension) files.push_back(entry.path());
      }
    }
    return files;
  };
  const std::string uncached = render({"NOISEFARM_CACHE_DIR=off"});
  CHECK_FALSE(std::filesystem::exists(cache));
  // Built once: only marked. Built again: stored, the mark gone.
  CHECK(render({"NOISEFARM_CACHE_DIR=" + cache}) == uncached);
  CHECK(entries(".bin").empty());
  CHECK(entries(".built").size() == 1);
  CHECK(render({"NOISEFARM_CACHE_DIR=" + cache}) == uncached);
  CHECK(entries(".built").empty());
  REQUIRE(entries(".bin").size() == 1);
  const std::filesystem::path entry = entries(".bin").front();
  const std::string stored = test::readFile(entry);
  CHECK(stored.rfind("noisefarm-program 2\n", 0) == 0);
  // Served from the cache: the same pixels, the entry untouched.
  CHECK(render({"NOISEFARM_CACHE_DIR=" + cache}) == uncached);
  CHECK(test::readFile(entry) == stored);
  // Truncated, or one payload byte changed: caught by the entry's size and hash, built again.
  for (const std::string& damaged :
       {stored.substr(0, stored.size() / 2), stored.substr(0, stored.size() - 1) + "x"}) {
    writeText(entry, damaged);
    CHECK(render({"NOISEFARM_CACHE_DIR=" + cache}) == uncached);
    CHECK(test::readFile(entry) == stored);
  }
  // Beyond its size, the least recently used entries go: an old 8 MiB one, not the new one.
  std::filesystem::remove(entry);
  const std::filesystem::path old = cache + "/programs/0000000000000000.bin";
  writeText(old, std::string(8 << 20, 'x'));
  std::filesystem::last_write_time(
      old, std::filesystem::file_time_type::clock::now() - std::chrono::hours(24));
  for (int build = 0; build < 2; ++build) {
    render({"NOISEFARM_CACHE_DIR=" + cache, "NOISEFARM_CACHE_MIB=4"});
  }
  CHECK_FALSE(std::filesystem::exists(old));
  CHECK(test::readFile(entry) == stored);
  // Without NOISEFARM_CACHE_DIR: under $XDG_CACHE_HOME.
  render({"XDG_CACHE_HOME=" + (dir.path() / "xdg").string()});
  std::filesystem::path mark = dir.path() / "xdg/noisefarm/programs" / entry.filename();
  CHECK(std::filesystem::exists(mark.replace_extension(".built")));
}

TEST_CASE("warm fills both caches so that a render compiles nothing and a bad job warms nothing",
          "[cli][cache]") {
  test::TempDir dir;
  writeText(dir.path() / "job.toml", kSmallJob);
  const std::filesystem::path ours = dir.path() / "cache", pocl = dir.path() / "pocl";
  const std::vector<std::string> environment = {"NOISEFARM_CACHE_DIR=" + ours.string(),
                                                "POCL_CACHE_DIR=" + pocl.string()};
  // What the caches hold: every file but PoCL's per-process temporary and access times.
  auto held = [&] {
    std::set<std::string> files;
    for (const std::filesystem::path& root : {ours, pocl}) {
      if (!std::filesystem::exists(root)) continue;
      for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
        const std::string name = entry.path().filename().string();
        if (entry.is_regular_file() && !name.starts_with("tempfile_") && name != "last_accessed")
          files.insert(std::filesystem::relative(entry.path(), dir.path()).string());
      }
    }
    return files;
  };
  const test::CliResult refused = runCli(
      {"warm", "job.toml", "--set", "pattern.type=perlin-improvd"}, "", dir.path(), environment);
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.err, Contains("pattern.type"));
  CHECK(held().empty());
  CHECK_FALSE(std::filesystem::exists(ours));

  const test::CliResult warmed = runCli({"warm", "job.toml"}, "", dir.path(), environment);
  INFO(warmed.err);
  REQUIRE(warmed.exit_code == 0);
  CHECK_THAT(warmed.out, Contains("warmed job.toml on "));
  const std::set<std::string> after_warm = held();
  // The program stored at once, not merely marked for its second build; PoCL's kernels built.
  auto any = [&](const std::string& ending) {
    return std::any_of(after_warm.begin(), after_warm.end(),
                       [&](const std::string& file) { return file.ends_with(ending); });
  };
  CHECK(any(".bin"));
  CHECK_FALSE(any(".built"));
  CHECK(any("nf_render.so"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "frames"));  // its frame went nowhere

  const test::CliResult rendered =
      runCli({"--quiet", "render", "job.toml", "--preview", "none"}, "", dir.path(), environment);
  INFO(rendered.err);
  REQUIRE(rendered.exit_code == 0);
  CHECK(held() == after_warm);

  // Warms take turns: one started while another process holds the cache's lock waits for it.
  const std::string script =
      "flock \"$1\" sleep 2 & sleep 0.3\n"
      "start=$(date +%s%N); \"$0\" --quiet warm job.toml || exit 9; end=$(date +%s%N)\n"
      "echo \"waited $(( (end - start) / 1000000 )) ms\"";
  const test::CliResult waited = test::runProgram(
      "bash", {"-c", script, test::executablePath(), (ours / "programs/warm.lock").string()}, "",
      dir.path(), environment);
  INFO(waited.err);
  REQUIRE(waited.exit_code == 0);
  const std::size_t at = waited.out.find("waited ");
  REQUIRE(at != std::string::npos);
  CHECK(std::stoi(waited.out.substr(at + 7)) >= 1500);
}
