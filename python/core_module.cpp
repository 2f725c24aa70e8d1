// SPDX-License-Identifier: Apache-2.0
// noisefarm._core, the compiled half of the Python package: jobs from dicts through the TOML
// library, point sampling of noises and patterns, frames as arrays, whole jobs, validation and
// the schema. The package's __init__.py shapes NumPy arrays around it. Every call that waits on
// a device runs on a thread of its own so that Ctrl-C stops it. Bad input raises ValueError with
// the message the CLI prints; device and I/O failures RuntimeError.
#include <fmt/format.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <future>
#include <limits>
#include <optional>
#include <toml.hpp>

#include "noisefarm/device.h"
#include "noisefarm/error.h"
#include "noisefarm/job.h"
#include "noisefarm/pattern.h"
#include "noisefarm/render_session.h"
#include "noisefarm/renderer.h"
#include "noisefarm/sequence.h"
#include "noisefarm/version.h"

namespace py = pybind11;
using namespace noisefarm;

namespace {

// A RuntimeWarning, from whichever thread says it.
void warn(const std::string& message) {
  py::gil_scoped_acquire locked;
  PyErr_WarnEx(PyExc_RuntimeWarning, message.c_str(), 1);
}

// Runs `work(stop)` on a thread of its own while the calling thread, the interpreter's, looks
// for signals every 50 ms: Ctrl-C sets `stop`, which the work polls between frames or chunks,
// and KeyboardInterrupt is raised as soon as the work has returned.
template <class Work>
auto interruptibly(Work work) {
  std::atomic<bool> stop = false;
  auto result = std::async(std::launch::async, [&] { return work(stop); });
  bool interrupted = false;
  for (bool done = false; !done;) {
    {
      py::gil_scoped_release unlocked;
      done = result.wait_for(std::chrono::milliseconds(50)) == std::future_status::ready;
    }
    if (!interrupted && PyErr_CheckSignals() != 0) {
      interrupted = true;
      stop = true;
    }
  }
  if (interrupted) {
    try {
      result.get();  // what the stopped work says matters less than the interrupt
    } catch (const std::exception&) {
    }
    throw py::error_already_set();
  }
  return result.get();
}

// The devices opened once per process and kept, each with its cache of built programs: a
// second call on a device builds nothing.
const std::vector<Device>& openedDevices() {
  static const std::vector<Device> devices = openDevices();
  return devices;
}

// The device named `id` ("0:0"), or the first; ValueError names the ids that exist.
Device chooseDevice(const std::optional<std::string>& id) {
  const std::vector<Device>& devices = openedDevices();
  if (devices.empty()) throw Error("no OpenCL device found", ExitCode::kRenderFailure);
  if (!id) return devices.front();
  std::string ids;
  for (const Device& device : devices) {
    if (device.info().id == *id) return device;
    ids += (ids.empty() ? "" : ", ") + device.info().id;
  }
  throw JobError("", "device", fmt::format("no device '{}'; devices: {}", *id, ids));
}

// A Python value as a TOML value: bool, int, float (NumPy's scalars too), str, lists and tuples
// of them, dicts as tables. Anything else is a ValueError naming the key.
toml::value tomlValue(const py::handle& value, const std::string& path) {
  if (py::isinstance<py::bool_>(value) ||
      py::isinstance(value, py::module_::import("numpy").attr("bool_"))) {
    return value.cast<bool>();
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (PyIndex_Check(value.ptr())) return value.cast<std::int64_t>();
  if (py::isinstance<py::float_>(value) || py::hasattr(value, "__float__")) {
    return value.cast<double>();
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) ||
      py::isinstance<py::array>(value)) {
    toml::array items;
    for (const py::handle item : value) items.push_back(tomlValue(item, path));
    return items;
  }
  if (py::isinstance<py::dict>(value)) {
    toml::table table;
    for (const auto& [key, item] : value.cast<py::dict>()) {
      const std::string name = py::str(key).cast<std::string>();
      table.emplace(name, tomlValue(item, path + "." + name));
    }
    return table;
  }
  throw JobError("", path,
                 fmt::format("a TOML value (bool, int, float, str, a list or a dict), got {}",
                             py::str(py::type::of(value).attr("__name__")).cast<std::string>()));
}

// A value as a one-line TOML literal, every double to the digits that give it back.
std::string inlineToml(const toml::value& value) {
  return toml::format(value, 0, std::numeric_limits<double>::max_digits10, /*no_comment=*/true,
                      /*force_inline=*/true);
}

// {"output": {"width": 64}, "pattern": {"velocity": [1, 0, 0]}} as the CLI's --set overrides
// "output.width=64", "pattern.velocity=[1, 0, 0]": tables become paths, every other value its
// TOML literal, so a list stays a list and a string a string.
void flatten(const py::dict& tables, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [key, value] : tables) {
    const std::string path = prefix + py::str(key).cast<std::string>();
    if (py::isinstance<py::dict>(value)) {
      flatten(value.cast<py::dict>(), path + ".", out);
    } else {
      out.push_back(path + "=" + inlineToml(tomlValue(value, path)));
    }
  }
}

// A job from a job file (str or os.PathLike) or from a dict of tables over the built-in
// default job (over the schema's defaults alone when it sets [pattern] type), as
// `noisefarm render [JOB] --set ...` makes it.
Job makeJob(const py::object& job, const std::vector<std::string>& overrides) {
  if (py::isinstance<py::dict>(job) || job.is_none()) {
    std::vector<std::string> all;
    if (!job.is_none()) flatten(job.cast<py::dict>(), "", all);
    all.insert(all.end(), overrides.begin(), overrides.end());
    return parseJob(defaultJobFor(all), "<python>", all);
  }
  const std::filesystem::path path =
      py::module_::import("os").attr("fspath")(job).cast<std::string>();
  return loadJob(path, overrides);
}

// A noise's parameter as `noisefarm sample --param` takes it: lists comma-separated.
std::string paramText(const py::handle& value, const std::string& name) {
  const toml::value parsed = tomlValue(value, name);
  if (parsed.is_string()) return parsed.as_string();
  if (!parsed.is_array()) return toml::format(parsed);
  std::string text;
  for (const toml::value& item : parsed.as_array()) {
    text += (text.empty() ? "" : ",") + (item.is_array() ? inlineToml(item) : toml::format(item));
  }
  return text;
}

// Points are sampled a chunk at a time, each chunk sized to take about a quarter of a second
// after the first, so that Ctrl-C waits for one chunk at most, however costly the pattern.
constexpr std::size_t kFirstChunk = std::size_t{1} << 16;
constexpr double kSecondsPerChunk = 0.25;

// Evaluates a noise (`what` a name, with `params`) or a pattern (`what` a dict of [pattern]
// keys, or a job file's path) at the rows of `points` (n, dims).
py::tuple sample(const py::object& what,
                 const py::array_t<double, py::array::c_style | py::array::forcecast>& points,
                 std::uint32_t seed, bool derivatives, double time,
                 const std::optional<std::string>& device, const py::dict& params) {
  if (points.ndim() != 2 || points.shape(1) < 1 || points.shape(1) > 4) {
    throw JobError("", "points", "an array of shape (n, dimensions), dimensions 1 to 4");
  }
  const int dims = static_cast<int>(points.shape(1));
  std::optional<NoiseSpec> spec;
  std::optional<Job> job;
  if (py::isinstance<py::str>(what) && !py::str(what).cast<std::string>().ends_with(".toml")) {
    std::map<std::string, std::string> texts;
    for (const auto& [key, value] : params) {
      const std::string name = py::str(key).cast<std::string>();
      texts[name] = paramText(value, name);
    }
    spec = parseNoiseSpec(what.cast<std::string>(), dims, seed, texts);
  } else {
    if (!params.empty()) {
      throw JobError("", py::str(params.begin()->first).cast<std::string>(),
                     "parameters go with a noise's name; a pattern carries its own keys");
    }
    if (seed != 0) {
      throw JobError("", "seed", "goes with a noise's name; a pattern carries its own seed key");
    }
    if (py::isinstance<py::dict>(what)) {
      py::dict pattern = what.attr("copy")();  // the caller's dict stays as it was
      if (!pattern.contains("dimensions")) pattern["dimensions"] = dims;
      py::dict tables;
      tables["pattern"] = pattern;
      job = makeJob(tables, {});
    } else {
      job = makeJob(what, {});
    }
    if (job->pattern.root.dimensions() != dims) {
      throw JobError("", "points",
                     fmt::format("the points have {} coordinates, the pattern {} dimensions", dims,
                                 job->pattern.root.dimensions()));
    }
  }
  const Device chosen = chooseDevice(device);
  const auto count = static_cast<std::size_t>(points.shape(0));
  py::array_t<float> values(static_cast<py::ssize_t>(count));
  py::array_t<float> gradients(
      std::vector<py::ssize_t>{derivatives ? static_cast<py::ssize_t>(count) : 0, dims});
  const double* in = points.data();
  float* value_out = values.mutable_data();
  float* gradient_out = gradients.mutable_data();
  interruptibly([&](const std::atomic<bool>& stop) {
    std::vector<float> chunk_gradients;
    std::size_t chunk_size = kFirstChunk;
    for (std::size_t first = 0, n = 0; first < count && !stop; first += n) {
      n = std::min(chunk_size, count - first);
      const auto started = std::chrono::steady_clock::now();
      const Span<const double> coordinates(in + first * dims, n * dims);
      std::vector<float>* wanted = derivatives ? &chunk_gradients : nullptr;
      const std::vector<float> chunk =
          spec ? sampleNoise(chosen, *spec, coordinates, wanted)
               : samplePattern(chosen, job->pattern.root, coordinates, wanted, time);
      std::copy(chunk.begin(), chunk.end(), value_out + first);
      if (derivatives) {
        std::copy(chunk_gradients.begin(), chunk_gradients.end(), gradient_out + first * dims);
      }
      const std::chrono::duration<double> took = std::chrono::steady_clock::now() - started;
      chunk_size = std::clamp(static_cast<std::size_t>(static_cast<double>(n) * kSecondsPerChunk /
                                                       std::max(took.count(), 1e-3)),
                              kFirstChunk, std::size_t{1} << 24);
    }
    return 0;
  });
  return py::make_tuple(values, derivatives ? py::object(gradients) : py::none());
}

// The frame's premultiplied linear RGBA as a (height, width, 4) float32 array.
py::array_t<float> renderImage(const py::object& job_argument, std::int64_t frame,
                               const std::vector<std::string>& overrides,
                               const std::optional<std::string>& device) {
  const Job job = makeJob(job_argument, overrides);
  const Device chosen = chooseDevice(device);
  const FrameBuffer image = interruptibly(
      [&](const std::atomic<bool>&) { return FrameRenderer(chosen, job).render(frame); });
  py::array_t<float> pixels(std::vector<py::ssize_t>{image.height, image.width, 4});
  float* out = pixels.mutable_data();
  for (int y = 0; y < image.height; ++y) {
    std::copy_n(image.pixel(0, y), static_cast<std::size_t>(image.width) * 4,
                out + static_cast<std::size_t>(y) * image.width * 4);
  }
  return pixels;
}

// Renders the job's frames (or `frames`) to its EXR files on every device, as `noisefarm
// render` does, calling progress(frame, frames_done, frames_total) after each; returns the
// run's statistics.
py::object render(const py::object& job_argument,
                  const std::optional<std::vector<std::int64_t>>& frames,
                  const std::optional<py::function>& progress,
                  const std::vector<std::string>& overrides) {
  const Job job = makeJob(job_argument, overrides);
  const std::vector<std::int64_t> all = job.output.frames.frames();
  const std::vector<std::int64_t> todo = frames.value_or(all);
  for (std::int64_t frame : todo) {
    if (std::find(all.begin(), all.end(), frame) == all.end()) {
      throw JobError("", "frames",
                     fmt::format("frame {} is not among the job's frames ({})", frame,
                                 job.output.frames.spec()));
    }
  }
  checkOutputLocation(job);
  RenderSession session(job, todo, {.partial = todo != all, .warn = [](const std::string& message) {
                                      warn(message);
                                    }});
  SequenceOptions options = session.sequenceOptions();
  // The callback's own exception stops the render and is raised once it has stopped.
  std::atomic<bool> callback_failed = false;
  std::optional<py::error_already_set> callback_error;
  std::size_t done = 0;
  if (progress) {
    options.done = [&](const FrameDone& frame) {
      py::gil_scoped_acquire locked;
      try {
        (*progress)(frame.frame, ++done, todo.size());
      } catch (py::error_already_set& error) {
        if (!callback_error) callback_error = std::move(error);
        callback_failed = true;
      }
    };
  }
  options.warn = [](const std::string& message) { warn(message); };
  const SequenceStats stats = interruptibly([&](const std::atomic<bool>& interrupted) {
    options.stop = [&] { return interrupted.load() || callback_failed.load(); };
    const std::vector<Device>& devices = openedDevices();
    checkHostMemory(job, options, devices.size(), 0);
    session.claimFrames();
    SequenceStats result = renderSequence(devices, job, session.frames(), options);
    result.out_of_range = session.outOfRange();
    if (!options.stop()) session.finish([] { return false; });
    return result;
  });
  if (callback_error) throw std::move(*callback_error);
  return py::module_::import("json").attr("loads")(statsJson(stats));
}

// What `noisefarm validate` says of a job, with the job resolved as `validate --print` prints it.
py::dict validate(const py::object& job_argument, const std::vector<std::string>& overrides) {
  const Job job = makeJob(job_argument, overrides);
  py::dict result;
  result["source"] = job.source;
  result["hash"] = job.hash;
  result["frames"] = job.output.frames.frames();
  result["width"] = job.output.width;
  result["height"] = job.output.height;
  result["pattern"] = job.pattern.root.type();
  result["canonical"] = job.canonical;
  return result;
}

py::object pythonValue(const Value& value) {
  return std::visit([](const auto& held) { return py::cast(held); }, value);
}

const char* typeName(ValueType type) {
  switch (type) {
    case ValueType::kInteger:
      return "integer";
    case ValueType::kNumber:
      return "number";
    case ValueType::kString:
      return "string";
    case ValueType::kBoolean:
      return "boolean";
    case ValueType::kNumberList:
      return "number list";
    case ValueType::kIntegerList:
      return "integer list";
    case ValueType::kFrames:
      return "frames";
    case ValueType::kNumberMatrix:
      return "number matrix";
  }
  return "";
}

// Every job key as `noisefarm schema` lists it, one dict a section.
py::list schema() {
  py::list sections;
  for (const SchemaSection& section : schemaSections()) {
    py::list keys;
    for (const KeySpec& spec : section.keys) {
      py::dict key;
      key["name"] = spec.name;
      key["type"] = typeName(spec.type);
      key["default"] = spec.required ? py::none() : pythonValue(spec.default_value);
      key["required"] = spec.required;
      key["min"] = spec.min ? py::cast(*spec.min) : py::none();
      key["max"] = spec.max ? py::cast(*spec.max) : py::none();
      key["choices"] = spec.choices;
      key["allowed"] = spec.allowedText();
      key["summary"] = spec.summary;
      keys.append(key);
    }
    py::dict entry;
    entry["table"] = section.table;
    entry["title"] = section.title;
    entry["keys"] = keys;
    sections.append(entry);
  }
  return sections;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "The compiled half of the noisefarm package; use `noisefarm` itself.";
  m.attr("__version__") = kVersion;
  py::register_exception_translator([](std::exception_ptr raised) {
    try {
      if (raised) std::rethrow_exception(raised);
    } catch (const JobError& error) {
      PyErr_SetString(PyExc_ValueError, error.what());
    } catch (const Error& error) {
      PyErr_SetString(PyExc_RuntimeError, error.what());
    }
  });
  m.def(
      "devices",
      [] { return py::module_::import("json").attr("loads")(devicesJson(listDevices())); },
      "The OpenCL devices, as `noisefarm devices --json` lists them.");
  m.def("sample", &sample, py::arg("what"), py::arg("points"), py::kw_only(), py::arg("seed"),
        py::arg("derivatives"), py::arg("time"), py::arg("device"), py::arg("params"),
        "Values (n,) and, with derivatives, gradients (n, dims) at the rows of points (n, dims).");
  m.def("render_image", &renderImage, py::arg("job"), py::kw_only(), py::arg("frame"),
        py::arg("overrides"), py::arg("device"), "One frame as a (height, width, 4) array.");
  m.def("render", &render, py::arg("job"), py::kw_only(), py::arg("frames"), py::arg("progress"),
        py::arg("overrides"), "The job's frames to its files; the run's statistics.");
  m.def("validate", &validate, py::arg("job"), py::kw_only(), py::arg("overrides"),
        "What `noisefarm validate` says of the job.");
  m.def("schema", &schema, "Every job key, section by section.");
}
