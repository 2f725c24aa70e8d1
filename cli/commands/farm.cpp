// SPDX-License-Identifier: Apache-2.0
// `noisefarm farm slurm`: a Slurm job-array script whose tasks render chunks of a job, and
// optionally its submission with a dependent task that makes the sequence's previews.
#include <fmt/format.h>

#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <regex>

#include "commands/job_options.h"
#include "noisefarm/error.h"
#include "noisefarm/output.h"
#include "noisefarm/version.h"

namespace noisefarm::cli {
namespace {

// `text` as one word of a POSIX shell command line.
std::string shellQuoted(const std::string& text) {
  static const std::regex plain("[A-Za-z0-9_./:=,@%+-]+");
  if (!text.empty() && std::regex_match(text, plain)) return text;
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// `text` as the value of an #SBATCH directive: sbatch ends one at white space or a '#' and
// takes quotes and backslashes as shell-like quoting, so each of those is escaped.
std::string directiveValue(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (std::strchr(" \t'\"\\#", c) != nullptr) escaped += '\\';
    escaped += c;
  }
  return escaped;
}

std::string commandLine(const std::vector<std::string>& words) {
  std::string line;
  for (const std::string& word : words) line += (line.empty() ? "" : " ") + shellQuoted(word);
  return line;
}

// Runs a command line through the shell and returns its standard output; throws Error (exit
// code 1: the farm may be back later) when it fails.
std::string run(const std::string& line) {
  FILE* pipe = ::popen(line.c_str(), "r");
  if (pipe == nullptr) throw Error(fmt::format("cannot run `{}`", line), ExitCode::kRenderFailure);
  std::string out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  const int status = ::pclose(pipe);
  if (status != 0) {
    throw Error(fmt::format("`{}` failed (exit status {}){}", line,
                            WIFEXITED(status) ? WEXITSTATUS(status) : status,
                            out.empty() ? "" : ": " + out),
                ExitCode::kRenderFailure);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

struct SlurmOptions {
  JobOptions job;
  std::int64_t chunks = 0;
  std::string partition;
  std::string time;  // Slurm's: minutes, M:S, H:M:S, D-H, D-H:M or D-H:M:S
  std::int64_t throttle = 0;
  // What each task asks for (sbatch's options of the same names); empty or 0: the cluster's
  // defaults.
  std::int64_t gpus_per_task = 0, cpus_per_task = 0;
  std::string mem, account, qos, constraint;
  std::int64_t retries = 2;  // requeues of a task that failed in a way a retry can mend
  std::string script;
  std::string executable;  // the noisefarm the nodes run; default: this one
  bool submit = false;
};

}  // namespace

Command addFarmCommand(CLI::App& parent, const GlobalOptions& global) {
  CLI::App* farm = parent.add_subcommand("farm", "Write (and submit) render farm jobs");
  farm->require_subcommand(1);
  auto options = std::make_shared<SlurmOptions>();
  CLI::App* app = farm->add_subcommand(
      "slurm", "Write a Slurm job-array script rendering a job in chunks, one per array task");
  options->job.addTo(*app);
  app->add_option("--chunks", options->chunks,
                  "how many chunks (array tasks) to split the frames into")
      ->type_name("N")
      ->required();
  app->add_option("--partition", options->partition, "Slurm partition (sbatch --partition)")
      ->type_name("P");
  app->add_option("--time", options->time,
                  "time limit of each task (sbatch --time: minutes, H:M:S, D-H:M, ...)")
      ->type_name("T");
  app->add_option("--throttle", options->throttle,
                  "at most this many tasks running at once (--array=1-N%K)")
      ->type_name("K")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 20));
  app->add_option("--gpus-per-task", options->gpus_per_task, "GPUs each task gets")
      ->type_name("N")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{64}));
  app->add_option("--cpus-per-task", options->cpus_per_task, "CPUs each task gets")
      ->type_name("N")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{4096}));
  app->add_option("--mem", options->mem, "memory each task's node gives it (sbatch --mem: 16G)")
      ->type_name("SIZE");
  app->add_option("--account", options->account, "the account charged (sbatch --account)")
      ->type_name("A");
  app->add_option("--qos", options->qos, "the quality of service (sbatch --qos)")->type_name("Q");
  app->add_option("--constraint", options->constraint,
                  "node features the tasks need (sbatch --constraint: a100|h100, avx512&fast)")
      ->type_name("FEATURES");
  app->add_option("--retries", options->retries,
                  "requeues of a task that exits 1 (a device or driver failed) or 143 (SIGTERM: "
                  "preempted, a node going down); 0: none. 2 (bad input) and 3 (the output's "
                  "fault) fail at once")
      ->type_name("N")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{100}));
  app->add_option("-o,--script", options->script,
                  "write the script to this file (default: standard output; with --submit, "
                  "noisefarm-<job>.sbatch)")
      ->type_name("SCRIPT");
  app->add_option("--executable", options->executable,
                  "the noisefarm the nodes run (default: this one, by absolute path)")
      ->type_name("PATH");
  app->add_flag("--submit", options->submit,
                "submit the script with sbatch and print the job id; then, when the job asks "
                "for MP4/GIF previews, a task that makes them once every chunk succeeded "
                "(--dependency=afterok)");
  app->footer(
      "\nArray task i runs `noisefarm render JOB --frames SPEC --chunk i/N --resume`: chunks are\n"
      "contiguous and near-equal, the last ends on the last frame, and a task run again (a\n"
      "requeue, a retry) renders only what is missing. The job file, the output folder and\n"
      "noisefarm must be at the same paths on every node (a shared file system); tasks start\n"
      "in the current folder. See docs/farm.md for OpenCue, Deadline, Tractor and Flamenco.\n"
      "\nExamples:\n"
      "  noisefarm farm slurm job.toml --chunks 8 -o render.sbatch && sbatch render.sbatch\n"
      "  noisefarm farm slurm job.toml --frames 1001-1240 --chunks 24 --partition gpu \\\n"
      "      --time 0:30:00 --throttle 8 --submit");
  return {
      app, [options, &global] {
        SlurmOptions& o = *options;
        const Job job = o.job.load();
        const auto frames = static_cast<std::int64_t>(job.output.frames.size());
        if (o.chunks < 1 || o.chunks > frames) {
          throw JobError("", "--chunks",
                         fmt::format("must be an integer in [1, {}] (the job's frames), got {}",
                                     frames, o.chunks));
        }
        if (!o.time.empty() &&
            !std::regex_match(o.time, std::regex("[0-9]+|([0-9]+-)?[0-9]+(:[0-9]+){0,2}"))) {
          throw JobError("", "--time",
                         fmt::format("'{}' is not a Slurm time: minutes, M:S, H:M:S, D-H, "
                                     "D-H:M or D-H:M:S, e.g. 0:30:00",
                                     o.time));
        }
        // Names and sizes as Slurm spells them: nothing a directive or a shell would read
        // otherwise (white space, '#', quotes).
        const std::pair<const char*, std::string*> names[] = {
            {"--partition", &o.partition}, {"--account", &o.account}, {"--qos", &o.qos}};
        for (const auto& [flag, value] : names) {
          if (!value->empty() && !std::regex_match(*value, std::regex("[A-Za-z0-9_.,-]+"))) {
            throw JobError("", flag,
                           fmt::format("'{}' is not a Slurm name: letters, digits, '_', '.', "
                                       "',' and '-'",
                                       printable(*value)));
          }
        }
        if (!o.mem.empty() && !std::regex_match(o.mem, std::regex("[0-9]+[KMGT]?"))) {
          throw JobError("", "--mem",
                         fmt::format("'{}' is not a Slurm memory size: a number of megabytes, or "
                                     "with K, M, G or T (16G)",
                                     printable(o.mem)));
        }
        if (!o.constraint.empty() &&
            !std::regex_match(o.constraint, std::regex("[A-Za-z0-9_.,:*&|\\[\\]()-]+"))) {
          throw JobError("", "--constraint",
                         fmt::format("'{}' is not a Slurm constraint: features joined by &, |, "
                                     "',' and brackets (a100|h100)",
                                     printable(o.constraint)));
        }
        std::filesystem::path executable = o.executable;
        if (executable.empty()) executable = std::filesystem::read_symlink("/proc/self/exe");
        executable = std::filesystem::absolute(executable);
        // The Slurm job's name, which also names its logs: the job file's, as one safe word.
        std::string name =
            "noisefarm-" + (o.job.file.empty() ? std::string("default")
                                               : std::filesystem::path(o.job.file).stem().string());
        std::replace_if(
            name.begin(), name.end(),
            [](char c) {
              return !std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_';
            },
            '_');

        std::vector<std::string> device_args;
        if (global.device_types != "all") device_args = {"--devices", global.device_types};
        if (global.cpu_units > 0) {
          device_args.insert(device_args.end(), {"--cpu-units", std::to_string(global.cpu_units)});
        }
        std::vector<std::string> render = {executable.string(), "render"};
        const std::vector<std::string> job_args = o.job.arguments(job);
        render.insert(render.end(), job_args.begin(), job_args.end());
        render.insert(render.end(), device_args.begin(), device_args.end());
        // Each task first warms its node: the first task there compiles the job's programs
        // into the caches (seconds on a CPU), the others wait for it and find them.
        std::vector<std::string> warm = {executable.string(), "--quiet", "warm"};
        const std::vector<std::string> job_itself = o.job.jobArguments();
        warm.insert(warm.end(), job_itself.begin(), job_itself.end());
        warm.insert(warm.end(), device_args.begin(), device_args.end());
        std::vector<std::string> preview = render;
        preview[1] = "preview";
        const bool videos = frames >= 2 && (job.preview.mp4 || job.preview.gif);

        const std::string directory = std::filesystem::current_path().string();
        // A line break in a word would end the comment or directive it is in, and the rest of
        // the line would run as a command on every node: refused, as any control character.
        std::vector<std::string> words = render;
        words.push_back(directory);
        for (const std::string& word : words) {
          if (std::any_of(word.begin(), word.end(), [](char c) {
                return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
              })) {
            throw JobError("", fmt::format("'{}'", printable(word)),
                           "holds a control character, which a script cannot carry safely "
                           "(it could end a line and start a command)");
          }
        }
        std::string text = "#!/bin/bash\n";
        text += fmt::format("# noisefarm {}: {} frames ({}) in {} chunks, one per array task.\n",
                            kVersion, frames, job.output.frames.spec(), o.chunks);
        text += "# Written by `noisefarm farm slurm`; submit with: sbatch THIS_FILE\n";
        if (videos) {
          text +=
              "# Previews once every task succeeded:\n#   sbatch --dependency=afterok:<job "
              "id> --wrap " +
              shellQuoted(commandLine(preview)) + "\n";
        }
        text += fmt::format("#SBATCH --job-name={}\n", name);
        text += fmt::format("#SBATCH --array=1-{}{}\n", o.chunks,
                            o.throttle > 0 ? fmt::format("%{}", o.throttle) : "");
        // sbatch's options as --NAME=VALUE, those given: where and how long the tasks run,
        // which the preview task shares, then what each task needs.
        using Pairs = std::vector<std::pair<std::string, std::string>>;
        auto given = [](const Pairs& pairs) {
          std::vector<std::string> flags;
          for (const auto& [option, value] : pairs) {
            if (!value.empty()) flags.push_back(fmt::format("--{}={}", option, value));
          }
          return flags;
        };
        const std::vector<std::string> placement = given(
            {{"partition", o.partition}, {"time", o.time}, {"account", o.account}, {"qos", o.qos}});
        const std::vector<std::string> resources =
            given({{"gpus-per-task", o.gpus_per_task > 0 ? std::to_string(o.gpus_per_task) : ""},
                   {"cpus-per-task", o.cpus_per_task > 0 ? std::to_string(o.cpus_per_task) : ""},
                   {"mem", o.mem},
                   {"constraint", o.constraint}});
        for (const std::vector<std::string>* group : {&placement, &resources}) {
          for (const std::string& flag : *group) text += "#SBATCH " + flag + "\n";
        }
        text += fmt::format("#SBATCH --chdir={}\n", directiveValue(directory));
        // A requeued task appends to its log: both runs are read there.
        text += "#SBATCH --output=%x-%A_%a.log\n#SBATCH --open-mode=append\n";
        if (o.retries > 0) text += "#SBATCH --requeue\n";
        text += "set -euo pipefail\n";
        std::vector<std::string> task = render;
        task.insert(task.end(), {"--chunk"});
        text += "status=0\n" + commandLine(warm) + " &&\n  " + commandLine(task) +
                fmt::format(" \"${{SLURM_ARRAY_TASK_ID}}/{}\" --resume || status=$?\n", o.chunks);
        if (o.retries > 0) {
          // 1 (a device or driver failed) and 143 (SIGTERM) may not happen again: the task goes
          // back to the queue, and its next run renders only what is missing. 2 and 3 (the job
          // or the output) would, and fail it.
          text += fmt::format(
              "if [[ ($status -eq 1 || $status -eq 143) && -n ${{SLURM_JOB_ID:-}} &&\n"
              "      ${{SLURM_RESTART_COUNT:-0}} -lt {0} ]]; then\n"
              "  echo \"noisefarm: exit status $status, which a retry may mend: requeued (run "
              "$((${{SLURM_RESTART_COUNT:-0}} + 2)) of at most {1})\" >&2\n"
              "  scontrol requeue \"$SLURM_JOB_ID\"\n"
              "fi\n",
              o.retries, o.retries + 1);
        }
        text += "exit \"$status\"\n";

        std::filesystem::path script = o.script;
        if (script.empty() && o.submit) script = name + ".sbatch";
        if (script.empty()) {
          std::fputs(text.c_str(), stdout);
          return 0;
        }
        writeTextFile(script, text, /*executable=*/true);
        if (!global.quiet) std::printf("script %s\n", script.c_str());
        if (!o.submit) return 0;
        // --parsable prints "ID" or "ID;CLUSTER".
        const std::string submitted = run(commandLine({"sbatch", "--parsable", script.string()}));
        const std::string array_id = submitted.substr(0, submitted.find(';'));
        std::printf("submitted %s\n", array_id.c_str());
        if (videos) {
          // The previews on the tasks' partition and account, in a time of their own (ffmpeg
          // encodes the whole sequence: as long as a task at most).
          std::vector<std::string> submit = {"sbatch",
                                             "--parsable",
                                             "--dependency=afterok:" + array_id,
                                             "--job-name=" + name + "-preview",
                                             "--chdir=" + directory,
                                             "--output=%x-%j.log"};
          submit.insert(submit.end(), placement.begin(), placement.end());
          submit.insert(submit.end(), {"--wrap", commandLine(preview)});
          const std::string preview_id = run(commandLine(submit));
          std::printf("submitted %s (previews, after %s)\n", preview_id.c_str(), array_id.c_str());
        }
        return 0;
      }};
}

}  // namespace noisefarm::cli
