// SPDX-License-Identifier: Apache-2.0
// Hostile input, through the CLI as a farm runs it: job text past the parser's limits, files
// that are not regular where a job or an output is expected, sample lines that do not parse,
// and strings that would forge a log line. Each case exits with its code and a message that
// names the limit or the file, and leaves nothing behind (docs/reliability.md, "Limits").
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "noisefarm/error.h"
#include "support/cli_runner.h"
#include "support/test_images.h"

// GCC says so by a macro, clang by a feature.
#if defined(__SANITIZE_ADDRESS__)
#define NOISEFARM_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define NOISEFARM_TEST_ASAN 1
#endif
#endif

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
namespace test = noisefarm::test;

namespace {

std::string repeated(const std::string& text, int times) {
  std::string out;
  for (int i = 0; i < times; ++i) out += text;
  return out;
}

// `validate` and `render` of the job `text`, written to job.toml in a fresh folder: both exit 2
// with `message` (and file:line), and the folder holds the job alone afterwards.
void requireRefused(const std::string& text, const std::string& message) {
  for (const char* command : {"validate", "render"}) {
    INFO(command);
    const test::TempDir dir;
    std::ofstream(dir.path() / "job.toml") << text;
    const test::CliResult result = test::runCli({command, "job.toml"}, "", dir.path());
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Contains("ERROR: job.toml:") && Contains(message));
    CHECK(dir.files() == std::vector<std::string>{"job.toml"});
  }
}

constexpr const char* kJobStart = "[pattern]\ntype = \"perlin\"\n";

}  // namespace

TEST_CASE("job text past the parser's limits is refused with the limit named, never parsed",
          "[cli][hostile]") {
  // Thousands deep crashed toml11's recursive parser (a stack overflow) before the limits.
  requireRefused(kJobStart + std::string("offset = ") + repeated("[", 6000) + repeated("]", 6000),
                 "nest deeper than 32");
  requireRefused(
      kJobStart + std::string("offset = ") + repeated("{a = ", 5000) + "1" + repeated("}", 5000),
      "nest deeper than 32");
  // The limit itself: 32 levels parse (and fail later, as any wrong value does), 33 do not.
  const test::TempDir dir;
  std::ofstream(dir.path() / "job.toml")
      << kJobStart << "offset = " << repeated("[", 32) << repeated("]", 32) << "\n";
  const test::CliResult at_limit = test::runCli({"validate", "job.toml"}, "", dir.path());
  CHECK(at_limit.exit_code == 2);
  CHECK_THAT(at_limit.err, !Contains("nest deeper"));
  requireRefused(kJobStart + std::string("offset = ") + repeated("[", 33) + repeated("]", 33),
                 "nest deeper than 32");
  // Brackets in strings and comments count for nothing.
  std::ofstream(dir.path() / "quoted.toml")
      << kJobStart << "# " << repeated("[", 100) << "\n[output]\npath = \"" << repeated("[", 100)
      << ".####.exr\"\n";
  CHECK(test::runCli({"validate", "quoted.toml"}, "", dir.path()).exit_code == 0);
  // Long arrays parse in quadratic time; a large file takes memory and time.
  std::string items = "1";
  for (int i = 0; i < 5000; ++i) items += ",1";
  requireRefused(kJobStart + std::string("offset = [") + items + "]", "more than 4096 items");
  requireRefused(std::string(kJobStart) + "# " + std::string(std::size_t{1} << 20, 'x') + "\n",
                 "more than 1048576 bytes");
}

TEST_CASE("a --set value past the limits is refused like a job's", "[cli][hostile]") {
  const test::TempDir dir;
  const test::CliResult result =
      test::runCli({"validate", "--set", "pattern.offset=" + repeated("[", 6000)}, "", dir.path());
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Contains("ERROR: --set:1: TOML: arrays and inline tables nest deeper"));
}

TEST_CASE("a file to read that is not a regular file is refused before it is read",
          "[cli][hostile]") {
  const test::TempDir dir;
  for (const char* fifo : {"fifo.toml", "fifo.exr", "fifo.csv", "fifo.png"}) {
    REQUIRE(::mkfifo((dir.path() / fifo).c_str(), 0600) == 0);
  }
  // A FIFO without a writer, read, would block for ever; /dev/zero would fill memory.
  for (const std::string file : {"/dev/zero", "fifo.toml"}) {
    INFO(file);
    const test::CliResult result = test::runCli({"validate", file}, "", dir.path());
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Contains("a job file must be a regular file: this one is a"));
  }
  // A frame to analyze, a signal to plot, an input image.
  const std::vector<std::pair<std::vector<std::string>, std::string>> readers = {
      {{"analyze", "fifo.exr"}, "'fifo.exr' as OpenEXR: is a FIFO"},
      {{"plot", "fifo.csv"}, "fifo.csv: the file is a FIFO"},
      {{"plot", "/dev/zero"}, "/dev/zero: the file is a device"},
      {{"validate", "--set", "pattern.type=image", "--set", "pattern.path=fifo.png"},
       "'fifo.png' is not a regular file"}};
  for (const auto& [args, message] : readers) {
    INFO(args.front() << ' ' << args.back());
    const test::CliResult result = test::runCli(args, "", dir.path());
    CHECK(result.exit_code != 0);
    CHECK_THAT(result.err, Contains(message));
  }
}

TEST_CASE("outputs replace regular files only, and what they cannot replace is refused first",
          "[cli][hostile]") {
  const std::vector<std::string> small = {
      "--set", "output.width=16", "--set", "output.height=8", "--frames",
      "1-2",   "--preview",       "none"};
  // A frame's name, and that of the file whose locks claim the frames for a run.
  for (const auto& [kind, name] :
       {std::pair{"link", "f.0002.exr"}, std::pair{"fifo", "f.0002.exr"},
        std::pair{"link", ".f.nflock"}, std::pair{"fifo", ".f.nflock"}}) {
    INFO(kind << ' ' << name);
    const test::TempDir dir;
    const std::filesystem::path frame = dir.path() / name;
    if (std::string(kind) == "link") {
      std::filesystem::create_symlink("/dev/null", frame);
    } else {
      REQUIRE(::mkfifo(frame.c_str(), 0600) == 0);
    }
    // Rendering, resuming (which reads frames to check them) and making previews from them.
    for (const std::string command : {"render", "render --resume", "preview"}) {
      INFO(command);
      std::vector<std::string> args = {command.substr(0, command.find(' ')), "--set",
                                       "output.path=f.####.exr"};
      args.insert(args.end(), small.begin(), small.end());
      if (command.ends_with("--resume")) args.emplace_back("--resume");
      if (command == "preview") args.erase(args.end() - 2, args.end());  // no --preview none
      const test::CliResult result = test::runCli(args, "", dir.path());
      CHECK(result.exit_code == 2);
      CHECK_THAT(result.err, Contains(fmt::format("{}': is a", name)) &&
                                 Contains("noisefarm replaces only regular files"));
      CHECK_FALSE(std::filesystem::exists(dir.path() / "f.0001.exr"));  // refused before
    }
  }
  const test::TempDir dir;
  std::vector<std::string> args = {"render", "--stats", "/dev/null"};
  args.insert(args.end(), small.begin(), small.end());
  const test::CliResult stats = test::runCli(args, "", dir.path());
  CHECK(stats.exit_code == 2);
  CHECK_THAT(stats.err, Contains("--stats: cannot write '/dev/null': is a device"));
  CHECK(dir.files().empty());
}

TEST_CASE("video previews are written into files noisefarm makes, never through a name",
          "[cli][hostile]") {
  const test::TempDir dir;
  // A stand-in for ffmpeg that tells what it was given: its log (stderr) and the files it is
  // to write, which must exist already (made exclusively, under names no one can guess).
  std::ofstream(dir.path() / "ffmpeg") << "#!/bin/sh\n"
                                          "for last; do :; done\n"
                                          "readlink /proc/$$/fd/2 > given.txt\n"
                                          "stat -c %F \"$last\" >> given.txt\n"
                                          "echo \"$last\" >> given.txt\n"
                                          "cat > /dev/null; echo 'no encoder' >&2; exit 1\n";
  std::filesystem::permissions(dir.path() / "ffmpeg", std::filesystem::perms::owner_all);
  const std::vector<std::string> job = {"render",
                                        "--frames",
                                        "1-2",
                                        "--set",
                                        "output.width=16",
                                        "--set",
                                        "output.height=8",
                                        "--set",
                                        "output.path=v.####.exr",
                                        "--preview",
                                        "gif"};
  const test::CliResult failed =
      test::runCli(job, "", dir.path(), {"NOISEFARM_FFMPEG=" + (dir.path() / "ffmpeg").string()});
  CHECK(failed.exit_code == 3);
  CHECK_THAT(failed.err, Contains("v.gif': ffmpeg failed: no encoder"));
  const std::string given = test::readFile(dir.path() / "given.txt");
  INFO(given);
  CHECK_THAT(given, Contains("/noisefarm-ffmpeg-") && Contains("regular empty file") &&
                        Contains("\n.v.gif.nftmp-"));
  CHECK_THAT(given, !Contains(fmt::format("noisefarm-ffmpeg-{}", ::getpid())));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "v.gif"));
  for (const std::string& file : dir.files()) CHECK(file.find("nftmp") == std::string::npos);
  // A link at a preview's name is refused before any work, as a frame's is.
  std::filesystem::create_symlink("/dev/null", dir.path() / "v.gif");
  const test::CliResult linked = test::runCli(job, "", dir.path());
  CHECK(linked.exit_code == 2);
  CHECK_THAT(linked.err, Contains("v.gif': is a symbolic link"));
  CHECK(std::filesystem::is_symlink(dir.path() / "v.gif"));
}

TEST_CASE("sample reports every line it cannot read, and skips a header of names only",
          "[cli][hostile]") {
  for (const std::string& line :
       {std::string("1e309"), std::string("1e-400"), std::string("0x10"), std::string("1\t2"),
        std::string("1;2"), std::string("nan"), std::string("inf,1"), std::string("1\0", 2)}) {
    INFO(line);
    const test::CliResult result = test::runCli({"sample", "--noise", "perlin"}, line + "\n1\n");
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Contains("ERROR: stdin:1: point:"));
    CHECK(result.out.empty());
  }
  const test::CliResult header = test::runCli({"sample", "--noise", "perlin"}, "x, y\n0.5,1\n");
  CHECK(header.exit_code == 0);
  CHECK(header.out.find('\n') == header.out.size() - 1);  // one value for one point
}

TEST_CASE("sample's input is bounded: a line's length and the points' count", "[cli][hostile]") {
  // A line without end (`tr '\0' 1 < /dev/zero` would be one) is refused at its limit, quoted
  // only in part.
  const test::CliResult long_line =
      test::runCli({"sample", "--noise", "perlin"}, "0.5\n" + std::string(1 << 20, '1'));
  CHECK(long_line.exit_code == 2);
  CHECK_THAT(long_line.err, Contains("ERROR: stdin:2: point: '111") &&
                                Contains("...' is longer than the 4096 bytes"));
  CHECK(long_line.err.size() < 300);
  std::string points;
  for (int point = 0; point <= 1 << 24; ++point) points += "0\n";
  const test::CliResult many = test::runCli({"sample", "--noise", "white"}, points);
  CHECK(many.exit_code == 2);
  CHECK_THAT(many.err, Contains("stdin:16777217: point: more than 16777216 points"));
}

TEST_CASE("strings from a job are escaped in logs, so that none forges a line", "[cli][hostile]") {
  const test::TempDir dir;
  const test::CliResult saved = test::runCli(
      {"render", "--set", "output.path=a\nERROR: forged\x1b[2K.####.exr", "--set", "output.width=8",
       "--set", "output.height=4", "--frames", "1", "--preview", "none"},
      "", dir.path());
  CHECK(saved.exit_code == 0);
  CHECK_THAT(saved.out, Contains("Saved: 'a\\nERROR: forged\\x1b[2K.0001.exr'"));
  CHECK_THAT(saved.out + saved.err, !Contains("\nERROR: forged"));
  std::ofstream(dir.path() / "job.toml") << kJobStart << "\"x\\nProgress: 100%\\u001b[2K\" = 1\n";
  const test::CliResult refused = test::runCli({"validate", "job.toml"}, "", dir.path());
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.err, Contains("x\\nProgress: 100%\\x1b[2K"));
  CHECK_THAT(refused.err, !Contains("\nProgress:"));
}

TEST_CASE("cache entries that are FIFOs, links or damaged are never read, and rebuilt",
          "[cli][hostile]") {
  const test::TempDir dir;
  const std::string cache = "NOISEFARM_CACHE_DIR=" + (dir.path() / "cache").string();
  const std::vector<std::string> args = {
      "render",    "--set", "output.width=16", "--set", "output.height=8", "--frames", "1",
      "--preview", "none",  "--output",        "none"};
  // A program is stored the second time it is built (the first leaves a mark).
  REQUIRE(test::runCli(args, "", dir.path(), {cache}).exit_code == 0);
  REQUIRE(test::runCli(args, "", dir.path(), {cache}).exit_code == 0);
  std::vector<std::filesystem::path> entries;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path() / "cache/programs"))
    if (entry.path().extension() == ".bin") entries.push_back(entry.path());
  REQUIRE(!entries.empty());
  const std::filesystem::path outside = dir.path() / "outside";
  std::ofstream(outside) << "not the cache's";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    std::filesystem::remove(entries[i]);
    if (i % 3 == 0) REQUIRE(::mkfifo(entries[i].c_str(), 0600) == 0);
    if (i % 3 == 1) std::filesystem::create_symlink(outside, entries[i]);
    // A header claiming a huge payload: no allocation of that size, just a rebuild.
    if (i % 3 == 2) std::ofstream(entries[i]) << "noisefarm-program 2\n" << std::string(24, '\xff');
  }
  const test::CliResult result = test::runCli(args, "", dir.path(), {cache});
  CHECK(result.exit_code == 0);
  CHECK(test::readFile(outside) == "not the cache's");
}

TEST_CASE("a cache entry copied over another's, or writable by others, is never used",
          "[cli][hostile]") {
  const test::TempDir dir;
  const std::string cache = "NOISEFARM_CACHE_DIR=" + (dir.path() / "cache").string();
  auto render = [&](const std::string& type) {
    const test::CliResult result =
        test::runCli({"render", "--set", "pattern.type=" + type, "--set", "output.width=16",
                      "--set", "output.height=8", "--set", "output.pixel=float", "--set",
                      "output.path=" + type + ".exr", "--frames", "1", "--preview", "none"},
                     "", dir.path(), {cache, "SOURCE_DATE_EPOCH=0"});
    REQUIRE(result.exit_code == 0);
    return test::readFile(dir.path() / (type + ".exr"));
  };
  auto entries = [&] {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path() / "cache/programs"))
      if (entry.path().extension() == ".bin") files.push_back(entry.path());
    return files;
  };
  const std::string value = render("value");
  REQUIRE(render("value") == value);  // now stored
  const std::filesystem::path value_entry = entries().front();
  const std::string worley = render("worley");
  REQUIRE(render("worley") == worley);
  REQUIRE(entries().size() == 2);
  const std::filesystem::path worley_entry =
      entries()[0] == value_entry ? entries()[1] : entries()[0];
  // Worley's program under value's name: its own hash is right, its key is not.
  std::filesystem::copy_file(worley_entry, value_entry,
                             std::filesystem::copy_options::overwrite_existing);
  CHECK(render("value") == value);
  CHECK(test::readFile(value_entry) != test::readFile(worley_entry));  // replaced
  // Writable by the group: anyone in it could have put anything there.
  std::filesystem::copy_file(worley_entry, value_entry,
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::permissions(worley_entry, std::filesystem::perms::group_write,
                               std::filesystem::perm_options::add);
  CHECK(render("worley") == worley);
  CHECK((std::filesystem::status(worley_entry).permissions() &
         std::filesystem::perms::group_write) == std::filesystem::perms::none);  // replaced
}

TEST_CASE("output names the system would refuse are refused before any folder is made",
          "[cli][hostile]") {
  const test::TempDir dir;
  std::filesystem::create_symlink(dir.path() / "nowhere", dir.path() / "dangling");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"output.path=\"out/a\\u0000b.####.exr\"", "holds a NUL character"},
      // 255 bytes a name on Linux, the temporary's decoration (14 bytes) included.
      {"output.path=out/" + std::string(236, 'n') + ".####.exr", "is longer than the 241 bytes"},
      {"output.path=out/" + std::string(256, 'd') + "/f.####.exr", "is longer than the 255 bytes"},
      {"output.path=dangling/f.####.exr", "is a link to nothing"}};
  for (const auto& [assignment, message] : cases) {
    INFO(assignment);
    const test::CliResult result =
        test::runCli({"render", "--set", assignment, "--frames", "1", "--set", "output.width=8",
                      "--set", "output.height=4", "--preview", "none"},
                     "", dir.path());
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, StartsWith("ERROR: --set: output.path: ") && Contains(message));
    CHECK_FALSE(std::filesystem::exists(dir.path() / "out"));
  }
  std::ofstream(dir.path() / "job.toml")
      << "[output]\npath = \"dangling/f.####.exr\"\n[pattern]\ntype = \"perlin\"\n";
  CHECK_THAT(test::runCli({"render", "job.toml"}, "", dir.path()).err,
             Contains("ERROR: job.toml:2: output.path: cannot create the folder"));
}

namespace {

// A PNG of `width` x `height` 8-bit RGBA whose data is one deflated row: a header that claims
// what its bytes cannot hold (a decompression bomb's shape).
std::string claimingPng(std::uint32_t width, std::uint32_t height) {
  auto big_endian = [](std::uint32_t value) {
    return std::string{char(value >> 24), char(value >> 16), char(value >> 8), char(value)};
  };
  auto chunk = [&](const std::string& type, const std::string& data) {
    const std::string body = type + data;
    const auto crc =
        std::uint32_t(::crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size())));
    return big_endian(std::uint32_t(data.size())) + body + big_endian(crc);
  };
  const std::string row(1 + 4 * std::size_t{width}, '\0');
  std::string deflated(::compressBound(uLong(row.size())), '\0');
  uLongf deflated_size = uLongf(deflated.size());
  ::compress(reinterpret_cast<Bytef*>(deflated.data()), &deflated_size,
             reinterpret_cast<const Bytef*>(row.data()), uLong(row.size()));
  deflated.resize(deflated_size);
  return std::string("\x89PNG\r\n\x1a\n", 8) +
         chunk("IHDR", big_endian(width) + big_endian(height) + std::string("\x08\x06\0\0\0", 5)) +
         chunk("IDAT", deflated) + chunk("IEND", "");
}

}  // namespace

TEST_CASE("an input image's header claiming more than its file holds is refused unallocated",
          "[cli][hostile]") {
  const test::TempDir dir;
  std::ofstream(dir.path() / "bomb.png", std::ios::binary) << claimingPng(16000, 16000);
  const test::CliResult result =
      test::runCli({"validate", "--set", "pattern.type=image", "--set", "pattern.path=bomb.png"},
                   "", dir.path());
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Contains("pattern.path") && Contains("claims 16000x16000 pixels"));
  // The same shape at its true size reads.
  std::ofstream(dir.path() / "row.png", std::ios::binary) << claimingPng(64, 1);
  CHECK(test::runCli({"validate", "--set", "pattern.type=image", "--set", "pattern.path=row.png"},
                     "", dir.path())
            .exit_code == 0);
}

TEST_CASE("render's and analyze's memory checks count the process's own limits (ulimit -v, -d)",
          "[cli][hostile]") {
#ifdef NOISEFARM_TEST_ASAN
  WARN("AddressSanitizer reserves terabytes of address space: no ulimit -v here");
  return;
#endif
  const test::TempDir dir;
  for (const char* limit : {"-v 3000000", "-d 3000000"}) {
    for (const char* command : {"render --preview none", "analyze"}) {
      INFO(limit << ", " << command);
      // 8192 x 8192 frames need about 10 GiB in flight: more than 3 GB allow, whatever is free.
      const std::string script = fmt::format(
          "ulimit {}; exec \"$0\" {} --set output.width=8192 --set output.height=8192 --frames 1",
          limit, command);
      const test::CliResult result =
          test::runProgram("bash", {"-c", script, test::executablePath()}, "", dir.path());
      CHECK(result.exit_code == 2);
      CHECK_THAT(result.err, Contains("of host memory in flight, more than the"));
      CHECK(dir.files().empty());
    }
  }
}

TEST_CASE("settings from the environment and flags are validated, never ignored",
          "[cli][hostile]") {
  const test::TempDir dir;
  for (const char* value : {"abc", "-1", "12x", "99999999999"}) {
    INFO(value);
    const test::CliResult result =
        test::runCli({"render", "--set", "output.width=8", "--set", "output.height=4", "--frames",
                      "1", "--preview", "none"},
                     "", dir.path(), {std::string("NOISEFARM_CACHE_MIB=") + value});
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Contains("NOISEFARM_CACHE_MIB: must be a whole number of MiB"));
    CHECK(dir.files().empty());
  }
  const test::CliResult throttle =
      test::runCli({"farm", "slurm", "--chunks", "2", "--throttle", "0"}, "", dir.path());
  CHECK(throttle.exit_code == 2);
  CHECK_THAT(throttle.err, Contains("--throttle"));
}

namespace {

// A job of `levels` warps, each the `slot` (source or displacement) of the one before.
std::string nestedWarps(int levels, const std::string& slot) {
  std::string text = "[pattern]\ntype = \"warp\"\n";
  std::string path = "pattern";
  for (int level = 1; level <= levels; ++level) {
    path += "." + slot;
    text += fmt::format("[{}]\ntype = \"{}\"\n", path, level < levels ? "warp" : "perlin");
  }
  return text;
}

}  // namespace

TEST_CASE("a pattern's cost is bounded: nested warps and fractals multiply it", "[cli][hostile]") {
  // Each warp evaluates its displacement three times (once an axis): 20 deep is 10^10 a sample.
  requireRefused(nestedWarps(20, "displacement"), "nodes a sample");
  // Deeper than the tables one header may name, whatever the slot.
  requireRefused(nestedWarps(40, "source"), "nest tables deeper than 32");
  // Every example is far within it, and so is a chain that costs only its length.
  const test::TempDir dir;
  std::ofstream(dir.path() / "chain.toml") << nestedWarps(8, "source");
  CHECK(test::runCli({"validate", "chain.toml"}, "", dir.path()).exit_code == 0);
}

TEST_CASE("README, docs/farm.md and docs/reliability.md show the program's exit codes",
          "[cli][docs]") {
  const std::string table = noisefarm::exitCodesMarkdown();
  for (const char* doc : {"README.md", "docs/farm.md", "docs/reliability.md"}) {
    INFO(doc);
    CHECK_THAT(test::readFile(test::sourceDir() / doc), Contains(table));
  }
  const test::CliResult help = test::runCli({"render", "--help"});
  CHECK_THAT(help.out, Contains(noisefarm::exitCodesText()));
  const test::CliResult manual = test::runCli({"manpage"});
  CHECK_THAT(manual.out, Contains(".SH EXIT STATUS"));
}

TEST_CASE("an input image's file name cannot inject code into the OpenCL program",
          "[cli][hostile]") {
  const test::TempDir dir;
  // A legal file name that, written raw into the generated source's comment, would end it.
  const std::string name = "a\n#error injected through a file name\n.png";
  REQUIRE(test::writeTestPng(dir.path() / name, 2, 2, PNG_FORMAT_GRAY, {0, 64, 128, 255}));
  for (const char* type : {"image", "fire"}) {
    INFO(type);
    const std::string key = std::string(type) == "image" ? "pattern.path" : "pattern.mask";
    std::vector<std::string> args = {"render",
                                     "--set",
                                     std::string("pattern.type=") + type,
                                     "--set",
                                     key +
                                         "=\"a\\n#error injected through a file "
                                         "name\\n.png\"",
                                     "--frames",
                                     "1",
                                     "--set",
                                     "output.width=8",
                                     "--set",
                                     "output.height=4",
                                     "--preview",
                                     "none",
                                     "--output",
                                     "none"};
    if (std::string(type) == "fire") {
      args.insert(args.begin() + 3, {"--set", "pattern.base=mask"});
    }
    const test::CliResult result = test::runCli(args, "", dir.path());
    CHECK(result.exit_code == 0);
    CHECK_THAT(result.err, !Contains("injected"));
  }
}
