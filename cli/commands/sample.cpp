// SPDX-License-Identifier: Apache-2.0
// `noisefarm sample`: evaluates a noise at points read from stdin, one value per line.
#include <fmt/format.h>

#include <cstdio>
#include <iostream>
#include <map>
#include <optional>

#include "commands/commands.h"
#include "commands/job_options.h"
#include "commands/point_reader.h"
#include "noisefarm/device.h"
#include "noisefarm/error.h"
#include "noisefarm/job.h"
#include "noisefarm/noise_registry.h"
#include "noisefarm/pattern.h"
#include "noisefarm/renderer.h"

namespace noisefarm::cli {
namespace {

struct SampleOptions {
  std::string noise;
  std::string job;  // instead of --noise: the whole pattern tree of a job file
  std::vector<std::string> overrides;
  std::uint32_t seed = 0;
  std::vector<std::string> params;
  bool derivatives = false;
};

}  // namespace

Command addSampleCommand(CLI::App& parent, const GlobalOptions& global) {
  auto options = std::make_shared<SampleOptions>();
  CLI::App* app = parent.add_subcommand(
      "sample", "Evaluate a noise at points read from stdin (one x[,y[,z[,w]]] per line)");
  CLI::Option* noise = app->add_option("--noise", options->noise, "noise type: " + noiseNamesText())
                           ->type_name("NAME");
  CLI::Option* job_file =
      app->add_option("--job", options->job,
                      "instead of --noise: the pattern of a job file (fractals, warps, materials)")
          ->type_name("FILE")
          ->excludes(noise);
  noise->excludes(job_file);
  addSetOption(*app, options->overrides, "with --job: override a job key, repeatable")
      ->needs(job_file);
  app->add_option("--seed", options->seed, "seed (0 is each noise's reference variant)")
      ->default_val(0)
      ->type_name("N");
  app->add_option("--param", options->params,
                  "a noise parameter, repeatable (keys: `noisefarm schema`)")
      ->type_name("KEY=VALUE");
  app->add_flag("--derivatives", options->derivatives,
                "also print the analytic gradient: value,d/dx[,d/dy[,d/dz[,d/dw]]]");
  app->footer(
      "\nPrints one value per input point, in input order, with %.9g. Lines starting with '#'\n"
      "and a first line of names (a CSV header: x,y,z) are skipped. The number of columns is the\n"
      "noise's dimension.\n"
      "\nExamples:\n"
      "  echo 0.5,1.25,3 | noisefarm sample --noise perlin-improved\n"
      "  echo 0.5,1.25 | noisefarm sample --noise perlin-improved --derivatives\n"
      "  noisefarm sample --noise white --seed 7 --param period=16,16 < points.csv\n"
      "  noisefarm sample --job examples/ridged.toml --set pattern.octaves=4 < points.csv");
  return {app, [options, &global] {
            std::map<std::string, std::string> params;
            for (const std::string& assignment : options->params) {
              const std::size_t equals = assignment.find('=');
              if (equals == std::string::npos || equals == 0) {
                throw JobError("", "--param",
                               fmt::format("expected KEY=VALUE, got '{}'", assignment));
              }
              params[assignment.substr(0, equals)] = assignment.substr(equals + 1);
            }
            // Validate the noise or job before reading anything, so a typo fails at once.
            if (options->job.empty() && options->noise.empty()) {
              throw JobError("", "--noise", "give a noise (--noise NAME) or a job (--job FILE)");
            }
            std::optional<Job> job;
            if (!options->job.empty()) {
              job = loadJob(options->job, options->overrides);
            } else {
              noiseForOption(options->noise);
            }
            int dimensions = 0;
            std::vector<double> coordinates = readPoints(std::cin, dimensions);
            if (coordinates.empty()) return 0;
            if (job && dimensions != job->pattern.root.dimensions()) {
              throw JobError("", "stdin",
                             fmt::format("the points have {} coordinates, the job's pattern {} "
                                         "dimensions",
                                         dimensions, job->pattern.root.dimensions()));
            }
            std::vector<Device> devices = global.openChosenDevices();
            global.trace(fmt::format("sampling {} points on {}", coordinates.size() / dimensions,
                                     devices.front().info().id));
            std::vector<float> gradients;
            std::vector<float>* wanted = options->derivatives ? &gradients : nullptr;
            std::vector<float> values =
                job ? samplePattern(devices.front(), job->pattern.root, coordinates, wanted)
                    : sampleNoise(devices.front(),
                                  parseNoiseSpec(options->noise, dimensions, options->seed, params),
                                  coordinates, wanted);
            std::string out;
            out.reserve(values.size() * 14 * (options->derivatives ? dimensions + 1 : 1));
            for (std::size_t i = 0; i < values.size(); ++i) {
              out += fmt::format("{:.9g}", values[i]);
              if (options->derivatives) {
                for (int axis = 0; axis < dimensions; ++axis) {
                  // cppcheck-suppress containerOutOfBounds ; filled through `wanted` above
                  out += fmt::format(",{:.9g}", gradients[i * dimensions + axis]);
                }
              }
              out += '\n';
            }
            std::fwrite(out.data(), 1, out.size(), stdout);
            return 0;
          }};
}

}  // namespace noisefarm::cli
