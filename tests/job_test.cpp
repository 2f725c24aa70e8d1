// SPDX-License-Identifier: Apache-2.0
// Job parsing, overrides, validation messages, canonical text and hash; frame specifications.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "noisefarm/error.h"
#include "noisefarm/job.h"
#include "noisefarm/noise_registry.h"
#include "support/cli_runner.h"

using namespace noisefarm;
using Catch::Matchers::Contains;

namespace {

// The message of the JobError that parsing `text` with `overrides` throws.
std::string errorOf(const std::string& text, std::vector<std::string> overrides = {}) {
  try {
    parseJob(text, "job.toml", overrides);
  } catch (const JobError& error) {
    return error.what();
  }
  FAIL("no JobError for:\n" << text);
  return "";
}

const std::string kMinimal = "[pattern]\ntype = \"white\"\n";

}  // namespace

TEST_CASE("the built-in default job is a looping fire sequence", "[job]") {
  const Job job = parseJob(defaultJobText(), "<default>");
  CHECK(job.output.frames.size() == 48);
  CHECK(job.output.framePath(7) == "out/fire.0007.exr");
  CHECK(job.pattern.root.type() == "fire");
  CHECK(job.pattern.root.params.at("loop") == Value(std::int64_t{48}));
  CHECK(job.output.channels == Channels::kRgba);
  CHECK(job.output.pixel == PixelType::kHalf);
  CHECK(job.hash.size() == 16);
}

TEST_CASE("defaults fill every key a job leaves out", "[job]") {
  const Job job = parseJob(kMinimal, "job.toml");
  CHECK(job.output.width == 960);
  CHECK(job.output.compression == Compression::kZip);
  CHECK(job.pattern.root.noise.dimensions == 3);
  CHECK(job.pattern.offset == std::array<double, 4>{0, 0, 0, 0});
  CHECK_THAT(job.canonical, Contains("compression = \"zip\""));
}

TEST_CASE("the frame number's tokens of the field's tools: ####, @@@@, %04d, $F4, $F", "[job]") {
  const auto path = [](const std::string& output) {
    return parseJob(kMinimal, "job.toml", std::vector<std::string>{"output.path=" + output})
        .output.framePath(12)
        .string();
  };
  CHECK(path("out/x.####.exr") == "out/x.0012.exr");
  CHECK(path("out/x.@@@@.exr") == "out/x.0012.exr");
  CHECK(path("out/x.%04d.exr") == "out/x.0012.exr");
  CHECK(path("out/x.$F4.exr") == "out/x.0012.exr");
  CHECK(path("out/x.$F.exr") == "out/x.12.exr");
  CHECK(path("out/x_@@@.exr") == "out/x_012.exr");
  // '@' and '$' in a folder's name are characters ('#' there is refused, as before).
  CHECK(path("out/v2@final/x.$F4.exr") == "out/v2@final/x.0012.exr");
  CHECK(path("out/$FOLDER/x.@@@@.exr") == "out/$FOLDER/x.0012.exr");
  // "$FOO" is another variable, not a token: a sequence needs one.
  CHECK_THAT(errorOf(kMinimal, {"output.path=out/$FOO.exr", "output.frames=\"1-2\""}),
             Contains("no frame placeholder"));
  CHECK_THAT(errorOf(kMinimal, {"output.path=out/x.@@.$F4.exr"}),
             Contains("more than one frame placeholder"));
  // A width too long to hold is too wide, not a crash.
  CHECK_THAT(errorOf(kMinimal, {"output.path=out/x.%99999999999d.exr"}),
             Contains("output.path") && Contains("at most 12 digits"));
  CHECK_THAT(errorOf(kMinimal, {"output.path=out/x.@@@@@@@@@@@@@.exr"}),
             Contains("at most 12 digits"));
}

TEST_CASE("overrides from --set get the same validation", "[job]") {
  const Job job = parseJob(kMinimal, "job.toml",
                           std::vector<std::string>{"output.width=1920", "pattern.seed=7",
                                                    "output.path=out/x.%04d.exr"});
  CHECK(job.output.width == 1920);
  CHECK(job.pattern.root.noise.seed == 7);
  CHECK(job.output.framePath(12) == "out/x.0012.exr");
  CHECK_THAT(errorOf(kMinimal, {"output.width=0"}), Contains("--set: output.width"));
  CHECK_THAT(errorOf(kMinimal, {"output.widht=5"}), Contains("output.widht: unknown key"));
  CHECK_THAT(errorOf(kMinimal, {"outptu.width=5"}), Contains("unknown table"));
  CHECK_THAT(errorOf(kMinimal, {"width"}), Contains("expected table.key=value"));
  CHECK_THAT(errorOf(kMinimal, {"pattern.type=image"}), Contains("--set: pattern.path: missing"));
}

namespace {

std::vector<std::string> split(std::string_view text, std::string_view separator) {
  std::vector<std::string> parts;
  for (std::size_t at = 0;;) {
    const std::size_t next = text.find(separator, at);
    parts.emplace_back(text.substr(at, next - at));
    if (next == std::string_view::npos) return parts;
    at = next + separator.size();
  }
}

// The sections of docs/jobs.md whose headings name pattern type `type` (`type = "fire"`, or
// among `(type = fbm | turbulence)`), and the [pattern] table's.
std::string sectionsFor(const std::string& docs, const std::string& type) {
  std::string sections;
  for (std::size_t start = docs.find("\n## "); start != std::string::npos;) {
    const std::size_t next = docs.find("\n## ", start + 1);
    const std::string section = docs.substr(start, next - start);
    const std::string heading = section.substr(0, section.find('\n', 1));
    const std::size_t list = heading.find("(type = ");
    std::vector<std::string> listed;
    if (list != std::string::npos) {
      const std::size_t end = heading.find(')', list);
      listed = split(heading.substr(list + 8, end - list - 8), " | ");
    }
    if (heading.starts_with("\n## [pattern]: ") ||
        heading.find("type = \"" + type + "\"") != std::string::npos ||
        std::find(listed.begin(), listed.end(), type) != listed.end()) {
      sections += section;
    }
    start = next;
  }
  return sections;
}

}  // namespace

TEST_CASE("every key each pattern type takes is in docs/jobs.md, under the type or for all",
          "[job][docs]") {
  const std::string docs = test::readFile(test::sourceDir() / "docs/jobs.md");
  REQUIRE(!docs.empty());
  // What the reader takes, from its own errors: the types an unknown type is told, and the
  // keys an unknown key is told.
  const std::string types = errorOf("[pattern]\ntype = \"none-such\"\n");
  std::string listed = types.substr(types.find("must be ") + 8);
  listed = listed.substr(0, listed.find(", got"));
  const std::vector<std::string> names = split(listed, " | ");
  REQUIRE(names.size() > 30);
  for (const std::string& type : names) {
    const std::string error = errorOf("[pattern]\ntype = \"" + type + "\"\nnone_such = 1\n");
    const std::size_t from = error.find("takes ");
    INFO(error);
    REQUIRE(from != std::string::npos);
    std::string keys = error.substr(from + 6);
    keys = keys.substr(0, keys.find(" and ["));
    const std::string sections = sectionsFor(docs, type);
    for (const std::string& key : split(keys, " | ")) {
      INFO(type << ": " << key);
      CHECK(sections.find("| `" + key + "` |") != std::string::npos);
    }
  }
}

TEST_CASE("the hash names what a frame shows, not where it goes", "[job]") {
  const Job base = parseJob(kMinimal, "a.toml");
  CHECK(parseJob(kMinimal, "b.toml", std::vector<std::string>{"output.frames=\"5-9\""}).hash ==
        base.hash);
  CHECK(parseJob(kMinimal, "b.toml", std::vector<std::string>{"output.path=o/n.####.exr"}).hash ==
        base.hash);
  CHECK(parseJob(kMinimal, "b.toml", std::vector<std::string>{"pattern.seed=1"}).hash != base.hash);
  CHECK(parseJob(kMinimal, "b.toml", std::vector<std::string>{"pattern.offset=[0, 0]"}).hash ==
        base.hash);
}

TEST_CASE("every bad key is reported with file:line, the key and the allowed values", "[job]") {
  struct Bad {
    std::string text;
    std::string expected;
  };
  const std::vector<Bad> cases = {
      {"[output]\nwidth = 0\n" + kMinimal,
       "job.toml:2: output.width: must be an integer in [1, 65536]"},
      {"[output]\nfps = -1\n" + kMinimal, "job.toml:2: output.fps"},
      {"[output]\nfps = nan\n" + kMinimal, "output.fps: must be a finite number"},
      {"[output]\nwidth = \"wide\"\n" + kMinimal, "output.width: must be an integer"},
      {"[output]\nwidth = 65536\nheight = 65536\n" + kMinimal, "output.width"},
      {"[output]\nframes = \"10-1\"\n" + kMinimal, "output.frames: '10-1' runs backwards"},
      {"[output]\nframes = \"1-x\"\n" + kMinimal, "output.frames"},
      {"[output]\nframes = \"1-9\"\npath = \"out/a.exr\"\n" + kMinimal, "output.path: renders 9"},
      {"[output]\npath = \"out/a.####.png\"\n" + kMinimal, "output.path: must end in .exr"},
      {"[output]\npath = \"out/####/a.exr\"\n" + kMinimal,
       "output.path: has its frame placeholder in a folder's name"},
      {"[output]\ncompression = \"lzw\"\n" + kMinimal, "none | zip | zips | piz | dwaa | dwab"},
      {"[output]\npixel = \"double\"\n" + kMinimal, "output.pixel: must be half | float"},
      {"[output]\nchannels = \"rg\"\n" + kMinimal, "output.channels: must be y | rgb | rgba"},
      {"[output]\ncolour = 1\n" + kMinimal, "output.colour: unknown key; [output] takes path |"},
      {"[pattern]\ntype = \"flame\"\n", "pattern.type: must be " + noiseNamesText()},
      {"[pattern]\nseed = 1\n", "pattern.type: missing"},
      {"[pattern]\ntype = \"simplex\"\ndimensions = 1\n",
       "job.toml:3: pattern.dimensions: simplex noise has dimensions 2 | 3 | 4, got 1"},
      {"[pattern]\ntype = \"simplex\"\nperiod = [4, 4]\n",
       "pattern.period: simplex noise cannot tile"},
      {kMinimal + "period = [4, 4.5]\n", "pattern.period: must be a list of at most 4 integers"},
      {kMinimal + "period = [4, -1]\n", "pattern.period"},
      {kMinimal + "dimensions = 2\nperiod = [4, 4, 4]\n", "pattern.period: 3 entries for 2D"},
      {kMinimal + "seed = -1\n", "job.toml:3: pattern.seed: must be an integer in [0, 4294967295]"},
      // Numbers the parser cannot hold are shown as written, not as it saturates them.
      {kMinimal + "seed = 99999999999999999999\n",
       "job.toml:3: pattern.seed: must be an integer in [0, 4294967295], got 99999999999999999999, "
       "beyond what a 64-bit integer holds"},
      {kMinimal + "seed = -9_223_372_036_854_775_809\n", "got -9_223_372_036_854_775_809, beyond"},
      {kMinimal + "frequency = 1e999\n", "got 1e999, beyond what a double holds"},
      {kMinimal + "offset = [0, -1e999]\n", "pattern.offset: must be a list"},
      {kMinimal + "seed = 0x7fffffffffffffff\n", "got 9223372036854775807"},  // held exactly
      // A key a type needs, missing, is blamed on the type's line.
      {"[output]\nfps = 24\n[pattern]\ntype = \"image\"\n", "job.toml:4: pattern.path: missing"},
      {kMinimal + "frequency = 0\n", "pattern.frequency"},
      {kMinimal + "offset = [1, 2, 3, 4, 5]\n", "pattern.offset: must be a list of at most 4"},
      {kMinimal + "offset = [1, \"a\"]\n", "pattern.offset"},
      {"[render]\nx = 1\n" + kMinimal, "render: unknown table or key"},
      {"[output\n", "job.toml:1: TOML"},
  };
  for (const Bad& bad : cases) {
    INFO(bad.text);
    CHECK_THAT(errorOf(bad.text), Contains(bad.expected));
  }
}

TEST_CASE("job files must be UTF-8; inputs that once crashed the parser are job errors", "[job]") {
  for (const std::string& bad : {std::string("# caf\xe9\n"), std::string("x = 'a\xff'\n"),
                                 std::string("x = \"\xc0\xaf\"\n"),      // overlong '/'
                                 std::string("x = \"\xed\xa0\x80\"\n"),  // a surrogate
                                 std::string("# \xf4\x90\x80\x80\n"),    // beyond U+10FFFF
                                 std::string("\n\n# \xe2\x82")}) {       // cut short
    INFO(bad);
    CHECK_THAT(errorOf(bad), Contains("is not UTF-8"));
  }
  CHECK_THAT(errorOf("\n\n# \xe2\x82"), Contains("job.toml:3"));
  CHECK_NOTHROW(parseJob("# caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x94\xa5\n" + kMinimal, "j"));
  // What the fuzzer found (tests/fuzz/regressions/job/): an error, not a crash.
  for (const auto& entry :
       std::filesystem::directory_iterator(test::sourceDir() / "tests/fuzz/regressions/job")) {
    INFO(entry.path());
    std::string canonical;
    try {
      canonical = parseJob(test::readFile(entry.path()), "regression.toml").canonical;
    } catch (const JobError&) {
      continue;
    }
    // A job that validates must parse again from its canonical text, which frames store.
    std::string again;
    CHECK_NOTHROW(again = parseJob(canonical, "canonical.toml").canonical);
    CHECK(again == canonical);
  }
}

TEST_CASE("frame specs: single frames, ranges, steps and lists", "[job][frames]") {
  using Frames = std::vector<std::int64_t>;
  CHECK(FrameSet::parse("7").frames() == Frames{7});
  CHECK(FrameSet::parse("1-4").frames() == Frames{1, 2, 3, 4});
  CHECK(FrameSet::parse("1-9x3").frames() == Frames{1, 4, 7});
  CHECK(FrameSet::parse("1-9:4").frames() == Frames{1, 5, 9});
  CHECK(FrameSet::parse("1,5,10-12").frames() == Frames{1, 5, 10, 11, 12});
  CHECK(FrameSet::parse("3-5,4-6").frames() == Frames{3, 4, 5, 6});
  CHECK(FrameSet::parse("-2-1").frames() == Frames{-2, -1, 0, 1});
  CHECK(FrameSet::parse("1001-1003").frames() == Frames{1001, 1002, 1003});
  // Blender's ranges: A..B, negative ends too.
  CHECK(FrameSet::parse("1..5").frames() == Frames{1, 2, 3, 4, 5});
  CHECK(FrameSet::parse("-3..-1, 10..14x2").frames() == Frames{-3, -2, -1, 10, 12, 14});
  for (const char* bad : {"", "a", "5-1", "1-", "1-5x0", "1-5x-1", "1,,2", "1-2000000000",
                          "0-1000000", "5..1", "1..", "..3", "1...3", "1..2..3"}) {
    INFO(bad);
    CHECK_THROWS_AS(FrameSet::parse(bad), std::invalid_argument);
  }
}

TEST_CASE("chunks cover every frame exactly once, contiguous and near-equal", "[job][frames]") {
  for (const char* spec : {"1", "1-48", "1001-1100x3", "1-7", "-5-5,20-30:2", "1-97"}) {
    const FrameSet frames = FrameSet::parse(spec);
    for (std::int64_t count = 1; count <= 12; ++count) {
      INFO(spec << " in " << count << " chunks");
      std::vector<std::int64_t> joined;
      std::size_t smallest = frames.size(), largest = 0;
      for (std::int64_t index = 1; index <= count; ++index) {
        const FrameSet chunk = frames.chunk(index, count);
        joined.insert(joined.end(), chunk.frames().begin(), chunk.frames().end());
        smallest = std::min(smallest, chunk.size());
        largest = std::max(largest, chunk.size());
      }
      // In order and complete: contiguous chunks, every frame once, the last on the last.
      CHECK(joined == frames.frames());
      CHECK(largest - smallest <= 1);
      CHECK(frames.chunk(count, count).frames().back() == frames.frames().back());
    }
  }
  // More chunks than frames: some chunks are empty, none is beyond the range.
  CHECK(FrameSet::parse("1-3").chunk(2, 8).empty());
  CHECK(FrameSet::parse("1-3").chunk(8, 8).frames() == std::vector<std::int64_t>{3});
  CHECK_THROWS_AS(FrameSet::parse("1-3").chunk(0, 2), std::invalid_argument);
  CHECK_THROWS_AS(FrameSet::parse("1-3").chunk(3, 2), std::invalid_argument);
}

TEST_CASE("chunk specs are I/N with 1 <= I <= N", "[job][frames]") {
  CHECK(ChunkSpec::parse("3/8").index == 3);
  CHECK(ChunkSpec::parse("3/8").count == 8);
  CHECK(ChunkSpec::parse(" 1/1 ").count == 1);
  for (const char* bad :
       {"", "3", "/8", "3/", "0/8", "9/8", "-1/8", "3/0", "a/b", "3/8/2", "1/2000000"}) {
    INFO(bad);
    CHECK_THROWS_AS(ChunkSpec::parse(bad), std::invalid_argument);
  }
}

TEST_CASE("matrix values: TOML arrays of rows, on the command line too", "[job]") {
  const std::string convolution = "[pattern]\ntype = \"convolution\"\nfilter = \"custom\"\n";
  const Job job = parseJob(convolution + "weights = [[0, 1, 0], [1, 4.5, 1], [0, 1, 0]]\n", "j");
  const Matrix expected = {{0, 1, 0}, {1, 4.5, 1}, {0, 1, 0}};
  CHECK(std::get<Matrix>(job.pattern.root.noise.params.at("weights")) == expected);
  CHECK_THAT(job.canonical, Contains("weights = [[0, 1, 0], [1, 4.5, 1], [0, 1, 0]]"));
  // The canonical text is a job that parses to the same job.
  CHECK(parseJob(job.canonical, "canonical").hash == job.hash);

  const std::vector<std::string> set = {"pattern.weights=[[1, 2, 1]]"};
  CHECK(std::get<Matrix>(parseJob(convolution, "j", set).pattern.root.noise.params.at("weights")) ==
        Matrix{{1, 2, 1}});

  const KeySpec spec{.name = "m", .type = ValueType::kNumberMatrix, .max_length = 3};
  CHECK(std::get<Matrix>(parseValueText(spec, "1,2;3,4", "m", "")) == Matrix{{1, 2}, {3, 4}});
  CHECK(std::get<Matrix>(parseValueText(spec, "[[1, 2], [3, 4]]", "m", "")) ==
        Matrix{{1, 2}, {3, 4}});
  CHECK_THROWS_AS(parseValueText(spec, "1,2;3", "m", ""), JobError);    // ragged
  CHECK_THROWS_AS(parseValueText(spec, "1,2,3,4", "m", ""), JobError);  // too wide
  CHECK_THROWS_AS(parseValueText(spec, "1,x;3,4", "m", ""), JobError);  // not a number
  CHECK_THAT(errorOf(convolution + "weights = [1, 2, 1]\n"),
             Contains("job.toml:4") && Contains("pattern.weights") && Contains("row 1 is"));
  CHECK_THAT(errorOf(convolution + "weights = [[1, 2, 1], [1, 2]]\n"),
             Contains("pattern.weights") && Contains("equally long rows"));
}
