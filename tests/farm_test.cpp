// SPDX-License-Identifier: Apache-2.0
// Rendering as farm tasks do, through the CLI: frame ranges and chunks, --resume after damage
// and after kill -9, the log lines farm software parses, and the Slurm script run task by task
// (its tasks' commands, without a cluster; tests/farm/slurm_cluster_test.sh runs it on one), and
// runs of the same frames kept apart.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "noisefarm/frame_set.h"
#include "noisefarm/output.h"
#include "support/cli_runner.h"

using namespace noisefarm;
using Catch::Matchers::Contains;

namespace {

// A small perlin job writing out/n.####.exr.
const std::vector<std::string> kSmall = {"--set",     "pattern.type=perlin-improved",
                                         "--set",     "output.width=48",
                                         "--set",     "output.height=24",
                                         "--set",     "output.path=out/n.####.exr",
                                         "--preview", "none"};

test::CliResult render(const test::TempDir& dir, std::vector<std::string> args,
                       const std::vector<std::string>& environment = {}) {
  args.insert(args.begin(), kSmall.begin(), kSmall.end());  // later --set keys override
  args.insert(args.begin(), "render");
  return test::runCli(args, "", dir.path(), environment);
}

std::string frameName(std::int64_t frame) { return fmt::format("out/n.{:04d}.exr", frame); }

// Whether every frame of `frames` in `dir` has the pixels of the same frame in `reference`.
bool sameFrames(const test::TempDir& dir, const test::TempDir& reference,
                const std::vector<std::int64_t>& frames) {
  return std::all_of(frames.begin(), frames.end(), [&](std::int64_t frame) {
    return std::ranges::equal(readExr(dir.path() / frameName(frame)).rgba,
                              readExr(reference.path() / frameName(frame)).rgba);
  });
}

std::vector<std::int64_t> range(std::int64_t first, std::int64_t last) {
  std::vector<std::int64_t> frames;
  for (std::int64_t frame = first; frame <= last; ++frame) frames.push_back(frame);
  return frames;
}

}  // namespace

TEST_CASE("frames by --start/--end/--step and --chunk, chunks making the whole sequence",
          "[farm][cli]") {
  test::TempDir whole, chunked, stepped;
  REQUIRE(render(whole, {"--frames", "1001-1010"}).exit_code == 0);
  for (int index = 1; index <= 3; ++index) {
    const test::CliResult result = render(
        chunked, {"--start", "1001", "--end", "1010", "--chunk", fmt::format("{}/3", index)});
    INFO(result.err);
    REQUIRE(result.exit_code == 0);
  }
  CHECK(chunked.files() == whole.files());
  CHECK(sameFrames(chunked, whole, range(1001, 1010)));

  REQUIRE(render(stepped, {"--start", "1001", "--end", "1010", "--step", "4"}).exit_code == 0);
  CHECK(stepped.files() ==
        std::vector<std::string>{frameName(1001), frameName(1005), frameName(1009)});
  // The last of more chunks than frames is the last frame, and an empty chunk is no error.
  test::TempDir last, empty;
  REQUIRE(render(last, {"--frames", "1-3", "--chunk", "8/8"}).exit_code == 0);
  CHECK(last.files() == std::vector<std::string>{frameName(3)});
  const test::CliResult nothing = render(empty, {"--frames", "1-3", "--chunk", "2/8"});
  CHECK(nothing.exit_code == 0);
  CHECK_THAT(nothing.out, Contains("nothing to render"));
  CHECK(empty.files().empty());
}

TEST_CASE("bad frame and chunk flags are refused with exit code 2, nothing written",
          "[farm][cli]") {
  struct Bad {
    std::vector<std::string> args;
    std::string expected;
  };
  const std::vector<Bad> cases = {
      {{"--chunk", "0/4"}, "--chunk: '0/4' is not a chunk: write I/N"},
      {{"--chunk", "5/4"}, "--chunk: '5/4'"},
      {{"--chunk", "two"}, "--chunk: 'two'"},
      {{"--start", "1"}, "--end: --start, --end and --step go together"},
      {{"--step", "2"}, "--start: --start, --end and --step go together"},
      {{"--start", "1", "--end", "4", "--step", "0"}, "--step: must be an integer >= 1"},
      {{"--frames", "1-4", "--start", "1", "--end", "4"}, "--frames: give either --frames or"},
      {{"--start", "9", "--end", "4"}, "runs backwards"},
      {{"--frames", "1-90000000"}, "more than 1000000 frames"},
      {{"--resume", "--output", "none"}, "--resume: needs --output files"},
  };
  for (const Bad& bad : cases) {
    test::TempDir dir;
    const test::CliResult result = render(dir, bad.args);
    INFO(fmt::format("{}", fmt::join(bad.args, " ")));
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Contains("ERROR: ") && Contains(bad.expected));
    CHECK(dir.files().empty());
  }
}

TEST_CASE("a second run never removes the temporary file of a run still writing it",
          "[farm][cli]") {
  test::TempDir dir;
  REQUIRE(render(dir, {"--frames", "1-2"}).exit_code == 0);
  // A live writer's temporary (AtomicFile holds a lock on it while it writes) and a dead one's.
  const std::filesystem::path live = dir.path() / "out/.n.0002.exr.nftmp-live01";
  const std::filesystem::path dead = dir.path() / "out/.n.0002.exr.nftmp-dead01";
  std::ofstream(dead) << "partial";
  const int fd = ::open(live.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX) == 0);
  const test::CliResult result = render(dir, {"--frames", "1-2", "--resume"});
  INFO(result.err);
  CHECK(result.exit_code == 0);
  CHECK(std::filesystem::exists(live));
  CHECK_FALSE(std::filesystem::exists(dead));
  ::close(fd);  // the writer is gone: the next run cleans up after it
  REQUIRE(render(dir, {"--frames", "1-2", "--resume"}).exit_code == 0);
  CHECK_FALSE(std::filesystem::exists(live));
}

// Holds frames `first`..`last` of out/n.####.exr in `dir` as a live run does (an
// open-file-description lock on their bytes of out/.n.nflock) until the object goes.
class FramesHeld {
 public:
  FramesHeld(const test::TempDir& dir, std::int64_t first, std::int64_t last)
      : fd_(::open((dir.path() / "out/.n.nflock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    REQUIRE(fd_ >= 0);
    struct flock lock {};
    lock.l_type = F_WRLCK;
    lock.l_whence = SEEK_SET;
    lock.l_start = first + kMaxFrameNumber;  // the byte of frame 0 is kMaxFrameNumber's
    lock.l_len = last - first + 1;
    REQUIRE(::fcntl(fd_, F_OFD_SETLK, &lock) == 0);
  }
  ~FramesHeld() { ::close(fd_); }
  FramesHeld(const FramesHeld&) = delete;
  FramesHeld& operator=(const FramesHeld&) = delete;

 private:
  int fd_;
};

TEST_CASE("frames another run is rendering are refused with exit code 3, other frames not",
          "[farm][cli]") {
  test::TempDir dir;
  std::filesystem::create_directory(dir.path() / "out");
  {
    const FramesHeld held(dir, 3, 4);
    for (const auto& frames : {"1-6", "4", "4-9"}) {
      INFO(frames);
      const test::CliResult refused = render(dir, {"--frames", frames, "--resume"});
      CHECK(refused.exit_code == 3);
      CHECK_THAT(refused.err, Contains("being rendered by another run") &&
                                  Contains("out/.n.nflock") && Contains("ERROR:"));
      CHECK(dir.files() == std::vector<std::string>{"out/.n.nflock"});  // nothing rendered
    }
    CHECK_THAT(render(dir, {"--frames", "1-6"}).err, Contains("frames 3-4 are"));
    CHECK_THAT(render(dir, {"--frames", "2,4"}).err, Contains("frame 4 is"));
    // Other frames of the sequence are another chunk's: rendered while the run holds its own.
    const test::CliResult chunk = render(dir, {"--frames", "1-2,5-6"});
    INFO(chunk.err);
    CHECK(chunk.exit_code == 0);
    CHECK(std::filesystem::exists(dir.path() / "out/.n.nflock"));  // still the other run's
  }
  // The other run gone (however it went, its lock with it): its frames are free, and the last
  // run to end removes the lock file.
  const test::CliResult resumed = render(dir, {"--frames", "1-6", "--resume"});
  INFO(resumed.err);
  CHECK(resumed.exit_code == 0);
  CHECK(dir.files() == std::vector<std::string>{frameName(1), frameName(2), frameName(3),
                                                frameName(4), frameName(5), frameName(6)});
}

TEST_CASE("a retry started while the first run still renders is refused, the first unharmed",
          "[farm][cli]") {
  const std::vector<std::string> frames = {"--frames",         "1-20",  "--set",
                                           "output.width=320", "--set", "output.height=180"};
  test::TempDir reference, dir;
  REQUIRE(render(reference, frames).exit_code == 0);
  // The first run, slowed, in the background; the retry once it has written a frame.
  std::string command = "\"$0\" render";
  for (const std::vector<std::string>* args : {&kSmall, &frames}) {
    for (const std::string& arg : *args) command += " '" + arg + "'";
  }
  const std::string script = "NOISEFARM_FAULT=0:0:slow=100 " + command +
                             " 2>first.log & pid=$!\n"
                             "until ls out/*.exr >/dev/null 2>&1; do sleep 0.05; done\n" +
                             command +
                             " --resume 2>retry.log; echo \"retry $?\"\n"
                             "wait $pid; echo \"first $?\"";
  const test::CliResult result =
      test::runProgram("bash", {"-c", script, test::executablePath()}, "", dir.path());
  INFO(result.out << test::readFile(dir.path() / "first.log")
                  << test::readFile(dir.path() / "retry.log"));
  CHECK_THAT(result.out, Contains("retry 3") && Contains("first 0"));
  CHECK_THAT(test::readFile(dir.path() / "retry.log"), Contains("being rendered by another run"));
  std::filesystem::remove(dir.path() / "first.log");
  std::filesystem::remove(dir.path() / "retry.log");
  CHECK(dir.files() == reference.files());
  CHECK(sameFrames(dir, reference, range(1, 20)));
}

TEST_CASE("resuming keeps whole frames and renders missing, truncated, foreign and stale ones",
          "[farm][cli]") {
  test::TempDir reference, dir;
  REQUIRE(render(reference, {"--frames", "1-6"}).exit_code == 0);
  REQUIRE(render(dir, {"--frames", "1-6"}).exit_code == 0);
  const auto kept = std::filesystem::last_write_time(dir.path() / frameName(1));
  // Damage: a truncated frame, a frame holding another frame's pixels, a missing frame,
  // another job's frame, and a killed run's temporary file.
  std::filesystem::resize_file(dir.path() / frameName(2),
                               std::filesystem::file_size(dir.path() / frameName(2)) / 2);
  std::filesystem::copy_file(dir.path() / frameName(1), dir.path() / frameName(3),
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(dir.path() / frameName(4));
  test::TempDir other;
  REQUIRE(render(other, {"--frames", "5", "--set", "pattern.seed=9"}).exit_code == 0);
  std::filesystem::copy_file(other.path() / frameName(5), dir.path() / frameName(5),
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir.path() / "out/.n.0006.exr.nftmp-abc123") << "partial";

  const test::CliResult result = render(dir, {"--frames", "1-6", "--resume"});
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.out, Contains("resume: 2 of 6 frames already written, 4 to render"));
  CHECK_THAT(result.err,
             Contains(frameName(2) + " is unreadable") || Contains(frameName(2) + " is truncated"));
  CHECK_THAT(result.err, Contains(frameName(3) + " is frame 1's pixels"));
  CHECK_THAT(result.err, Contains(frameName(5) + " is another job's"));
  CHECK(dir.files() == reference.files());  // the temporary file is gone
  CHECK(sameFrames(dir, reference, range(1, 6)));
  CHECK(std::filesystem::last_write_time(dir.path() / frameName(1)) == kept);
}

TEST_CASE("killed with SIGKILL mid-render, --resume completes the same sequence", "[farm][cli]") {
  // Frames big enough for the injected slowdown (a multiple of the kernel's time) to make 30
  // of them take many seconds: the kill lands mid-sequence.
  const std::vector<std::string> frames = {"--frames",         "1-30",  "--set",
                                           "output.width=320", "--set", "output.height=180"};
  test::TempDir reference, dir;
  REQUIRE(render(reference, frames).exit_code == 0);
  std::vector<std::string> args = {"-s", "KILL", "1.5", test::executablePath(), "render"};
  args.insert(args.end(), kSmall.begin(), kSmall.end());
  args.insert(args.end(), frames.begin(), frames.end());
  const test::CliResult killed =
      test::runProgram("timeout", args, "", dir.path(), {"NOISEFARM_FAULT=0:0:slow=300"});
  REQUIRE(killed.exit_code == 137);
  const std::vector<std::string> left = dir.files();
  CHECK(left.size() < 30);
  for (const std::string& file : left) {
    INFO(file);
    if (file.ends_with(".exr")) CHECK_NOTHROW(readExr(dir.path() / file));  // a frame is whole
  }
  std::vector<std::string> resume = frames;
  resume.push_back("--resume");
  const test::CliResult resumed = render(dir, resume);
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  CHECK(dir.files() == reference.files());
  CHECK(sameFrames(dir, reference, range(1, 30)));
}

TEST_CASE("logs for farms: Saved and Progress lines, ALF_PROGRESS, errors as ERROR:",
          "[farm][cli]") {
  test::TempDir dir;
  const test::CliResult result = render(dir, {"--frames", "1-4", "--alf-progress"});
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.out, Contains("Saved: '" + frameName(2) + "'") &&
                             Contains("Progress: 50% (2/4 frames)") &&
                             Contains("ALF_PROGRESS 100%"));
  CHECK(result.out.find('\r') == std::string::npos);
  const test::CliResult bad = render(dir, {"--set", "output.width=0"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.starts_with("ERROR: "));
}

TEST_CASE("farm slurm writes an array script whose tasks render the sequence chunk by chunk",
          "[farm][cli]") {
  test::TempDir reference, dir;
  REQUIRE(render(reference, {"--frames", "1-10"}).exit_code == 0);
  std::vector<std::string> args = {"farm",        "slurm",  "--chunks", "4",          "--frames",
                                   "1-10",        "--time", "0:10:00",  "--throttle", "2",
                                   "--partition", "render", "-o",       "job.sbatch"};
  args.insert(args.end(), kSmall.begin(), kSmall.end());
  const test::CliResult written = test::runCli(args, "", dir.path());
  INFO(written.err);
  REQUIRE(written.exit_code == 0);
  const std::string script = test::readFile(dir.path() / "job.sbatch");
  CHECK_THAT(script, Contains("#SBATCH --array=1-4%2\n") && Contains("#SBATCH --time=0:10:00\n") &&
                         Contains("#SBATCH --partition=render\n") &&
                         Contains("--chunk \"${SLURM_ARRAY_TASK_ID}/4\" --resume"));
  // Each task warms its node before it renders (`noisefarm warm` takes turns there).
  const std::size_t warm = script.find(" warm "), rendering = script.find(" render ");
  CHECK(warm != std::string::npos);
  CHECK(warm < rendering);
  // Run as Slurm would, one array task after another (#SBATCH lines are comments to bash).
  for (int task = 1; task <= 4; ++task) {
    const test::CliResult ran = test::runProgram("bash", {"job.sbatch"}, "", dir.path(),
                                                 {fmt::format("SLURM_ARRAY_TASK_ID={}", task)});
    INFO(ran.err);
    REQUIRE(ran.exit_code == 0);
  }
  std::vector<std::string> frames = dir.files();
  std::erase(frames, "job.sbatch");
  CHECK(frames == reference.files());
  CHECK(sameFrames(dir, reference, range(1, 10)));

  for (const std::vector<std::string>& bad :
       std::vector<std::vector<std::string>>{{"--chunks", "11"},
                                             {"--chunks", "0"},
                                             {"--chunks", "2", "--time", "soon"},
                                             {"--chunks", "2", "--mem", "4 G"},
                                             {"--chunks", "2", "--account", "a b"},
                                             {"--chunks", "2", "--qos", "q#1"},
                                             {"--chunks", "2", "--constraint", "a100'"},
                                             {"--chunks", "2", "--gpus-per-task", "0"}}) {
    std::vector<std::string> refused = {"farm", "slurm", "--frames", "1-10", "-o", "x.sbatch"};
    refused.insert(refused.end(), bad.begin(), bad.end());
    test::TempDir empty;
    const test::CliResult result = test::runCli(refused, "", empty.path());
    INFO(fmt::format("{}", fmt::join(bad, " ")));
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Contains(bad[bad.size() - 2] + ":"));
    CHECK(empty.files().empty());
  }
}

namespace {

// The value of the first `#SBATCH --NAME=` directive of `script`, read as sbatch reads one (an
// independent reading of Slurm's _get_argument): a backslash takes the next character as it
// is, quotes (' or ") group, white space or an unquoted '#' ends it.
std::string directive(const std::string& script, const std::string& name) {
  const std::string start = "#SBATCH --" + name + "=";
  std::size_t at = script.find(start);
  REQUIRE(at != std::string::npos);
  std::string value;
  char quote = 0;
  for (at += start.size(); at < script.size() && script[at] != '\n'; ++at) {
    const char c = script[at];
    if (c == '\\' && at + 1 < script.size()) {
      value += script[++at];
    } else if (quote != 0 && c == quote) {
      quote = 0;
    } else if (quote == 0 && (c == '\'' || c == '"')) {
      quote = c;
    } else if (quote == 0 && (c == ' ' || c == '\t' || c == '#')) {
      break;
    } else {
      value += c;
    }
  }
  return value;
}

}  // namespace

namespace {

// An executable shell script at `path`.
void writeScript(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  std::filesystem::permissions(path, std::filesystem::perms::owner_all);
}

}  // namespace

TEST_CASE("farm slurm asks for the tasks' resources and requeues what a retry can mend",
          "[farm][cli]") {
  test::TempDir dir;
  // The noisefarm the nodes run: exits with $STATUS; scontrol records what it was asked.
  const std::filesystem::path bin = dir.path() / "bin";
  std::filesystem::create_directory(bin);
  writeScript(bin / "noisefarm", "#!/bin/sh\nexit \"$STATUS\"\n");
  writeScript(bin / "scontrol", "#!/bin/sh\necho \"$@\" >> scontrol.calls\n");
  std::vector<std::string> args = {"farm",
                                   "slurm",
                                   "--chunks",
                                   "2",
                                   "--frames",
                                   "1-4",
                                   "--gpus-per-task",
                                   "1",
                                   "--cpus-per-task",
                                   "8",
                                   "--mem",
                                   "16G",
                                   "--account",
                                   "vfx",
                                   "--qos",
                                   "high",
                                   "--constraint",
                                   "a100|h100",
                                   "--partition",
                                   "gpu",
                                   "--executable",
                                   (bin / "noisefarm").string(),
                                   "-o",
                                   "job.sbatch"};
  const test::CliResult written = test::runCli(args, "", dir.path());
  INFO(written.err);
  REQUIRE(written.exit_code == 0);
  const std::string script = test::readFile(dir.path() / "job.sbatch");
  for (const char* line :
       {"#SBATCH --gpus-per-task=1\n", "#SBATCH --cpus-per-task=8\n", "#SBATCH --mem=16G\n",
        "#SBATCH --account=vfx\n", "#SBATCH --qos=high\n", "#SBATCH --constraint=a100|h100\n",
        "#SBATCH --partition=gpu\n", "#SBATCH --requeue\n", "#SBATCH --open-mode=append\n"}) {
    CHECK_THAT(script, Contains(line));
  }
  // Run as a task would: 1 and 143 are requeued while restarts are left, and the status is
  // passed on; 2 and 3 fail at once; 0 is done.
  const std::string path = "PATH=" + bin.string() + ":/usr/bin:/bin";
  auto task = [&](int status, int restarts) {
    std::filesystem::remove(dir.path() / "scontrol.calls");
    const test::CliResult ran = test::runProgram(
        "bash", {"job.sbatch"}, "", dir.path(),
        {path, "SLURM_ARRAY_TASK_ID=1", "SLURM_JOB_ID=77",
         fmt::format("SLURM_RESTART_COUNT={}", restarts), fmt::format("STATUS={}", status)});
    CHECK(ran.exit_code == status);
    return std::filesystem::exists(dir.path() / "scontrol.calls")
               ? test::readFile(dir.path() / "scontrol.calls")
               : std::string();
  };
  CHECK(task(1, 0) == "requeue 77\n");
  CHECK(task(143, 1) == "requeue 77\n");
  CHECK(task(1, 2).empty());  // the third run failed too: --retries 2 spent
  CHECK(task(2, 0).empty());
  CHECK(task(3, 0).empty());
  CHECK(task(0, 0).empty());

  args.insert(args.end() - 2, {"--retries", "0"});
  REQUIRE(test::runCli(args, "", dir.path()).exit_code == 0);
  CHECK_THAT(test::readFile(dir.path() / "job.sbatch"), !Contains("--requeue"));
  CHECK(task(1, 0).empty());
}

TEST_CASE("a farm script carries any folder and job name safely, and refuses line breaks",
          "[farm][cli]") {
  test::TempDir dir;
  // A folder and a job file whose names hold what shells and sbatch take for syntax.
  const std::filesystem::path folder = dir.path() / "shot 12 #a'b\"c\\d";
  std::filesystem::create_directory(folder);
  const std::string job = "fire $(touch PWNED) 'x'.toml";
  std::ofstream(folder / job) << "[output]\nwidth = 16\nheight = 8\nframes = \"1-2\"\n"
                                 "path = \"out/f.####.exr\"\n[pattern]\ntype = \"perlin\"\n";
  const test::CliResult written =
      test::runCli({"farm", "slurm", job, "--chunks", "2", "-o", "job.sbatch"}, "", folder);
  INFO(written.err);
  REQUIRE(written.exit_code == 0);
  const std::string script = test::readFile(folder / "job.sbatch");
  INFO(script);
  CHECK(directive(script, "chdir") == folder.string());
  const test::CliResult ran =
      test::runProgram("bash", {"job.sbatch"}, "", folder, {"SLURM_ARRAY_TASK_ID=2"});
  INFO(ran.err);
  CHECK(ran.exit_code == 0);
  CHECK(std::filesystem::exists(folder / "out/f.0002.exr"));
  CHECK_FALSE(std::filesystem::exists(folder / "PWNED"));
  // A line break would end the comment or directive it is in, the rest run as a command.
  for (const std::string& bad : {std::string("output.path=o\ntouch PWNED; :/f.####.exr"),
                                 std::string("output.path=o\r/f.####.exr")}) {
    const test::CliResult refused = test::runCli(
        {"farm", "slurm", job, "--chunks", "2", "-o", "bad.sbatch", "--set", bad}, "", folder);
    CHECK(refused.exit_code == 2);
    CHECK_THAT(refused.err, Contains("holds a control character"));
    CHECK_FALSE(std::filesystem::exists(folder / "bad.sbatch"));
  }
}

TEST_CASE("preview makes a sequence's videos once every frame is whole, else exit code 3",
          "[farm][cli]") {
  test::TempDir dir;
  std::vector<std::string> args = {"render", "--frames", "1-4", "--chunk", "1/2"};
  args.insert(args.end(), kSmall.begin(), kSmall.end() - 2);  // previews on
  REQUIRE(test::runCli(args, "", dir.path()).exit_code == 0);
  CHECK(!std::filesystem::exists(dir.path() / "out/n.mp4"));  // a chunk makes no video

  std::vector<std::string> preview = {"preview", "--frames", "1-4"};
  preview.insert(preview.end(), kSmall.begin(), kSmall.end() - 2);
  const test::CliResult early = test::runCli(preview, "", dir.path());
  CHECK(early.exit_code == 3);
  CHECK_THAT(early.err, Contains("2 of 4 frames are not written whole") &&
                            Contains(frameName(3) + " is missing"));
  args[4] = "2/2";
  REQUIRE(test::runCli(args, "", dir.path()).exit_code == 0);
  const test::CliResult done = test::runCli(preview, "", dir.path());
  INFO(done.err);
  CHECK(done.exit_code == 0);
  CHECK(std::filesystem::exists(dir.path() / "out/n.mp4"));
  CHECK(std::filesystem::exists(dir.path() / "out/n.gif"));
  CHECK(std::filesystem::exists(dir.path() / "out/n.0001.png"));
}
