// SPDX-License-Identifier: Apache-2.0
// The `noisefarm` Python module: the library's devices, point sampling, single frames as NumPy
// arrays and whole jobs, for pipelines scripted in Python (Houdini, Nuke, Blender). Bad input
// raises ValueError with the message the CLI prints; device and I/O failures RuntimeError.
#include <fmt/format.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <optional>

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

// A Python value as the CLI's text for it: True -> "true", [1, 2] -> "1,2", others str().
std::string valueText(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string text;
    for (const py::handle item : value) text += (text.empty() ? "" : ",") + valueText(item);
    return text;
  }
  return py::str(value).cast<std::string>();
}

// {"output": {"width": 64}, "pattern": {"noise": {"type": "simplex"}}} as the CLI's --set
// overrides "output.width=64", "pattern.noise.type=simplex".
void flatten(const py::dict& tables, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [key, value] : tables) {
    const std::string path = prefix + py::str(key).cast<std::string>();
    if (py::isinstance<py::dict>(value)) {
      flatten(value.cast<py::dict>(), path + ".", out);
    } else {
      out.push_back(path + "=" + valueText(value));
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

py::object sample(const std::string& name,
                  const py::array_t<double, py::array::c_style | py::array::forcecast>& points,
                  std::uint32_t seed, bool derivatives, const std::optional<std::string>& device,
                  const py::kwargs& params) {
  if (points.ndim() != 1 && points.ndim() != 2) {
    throw JobError("", "points",
                   fmt::format("an array of shape (n, dimensions) or (n,) for 1D, "
                               "got {} dimensions",
                               points.ndim()));
  }
  const int dims = points.ndim() == 1 ? 1 : static_cast<int>(points.shape(1));
  const auto count = static_cast<py::ssize_t>(points.shape(0));
  std::map<std::string, std::string> texts;
  for (const auto& [key, value] : params)
    texts[py::str(key).cast<std::string>()] = valueText(value);
  const NoiseSpec spec = parseNoiseSpec(name, dims, seed, texts);
  const std::span<const double> coordinates(points.data(), static_cast<std::size_t>(points.size()));
  const Device chosen = chooseDevice(device);
  std::vector<float> gradients;
  std::vector<float> values;
  {
    py::gil_scoped_release unlocked;
    values = sampleNoise(chosen, spec, coordinates, derivatives ? &gradients : nullptr);
  }
  py::array_t<float> value_array(count);
  std::copy(values.begin(), values.end(), value_array.mutable_data());
  if (!derivatives) return value_array;
  py::array_t<float> gradient_array(std::vector<py::ssize_t>{count, dims});
  std::copy(gradients.begin(), gradients.end(), gradient_array.mutable_data());
  return py::make_tuple(value_array, gradient_array);
}

// The frame's premultiplied linear RGBA as a (height, width, 4) float32 array.
py::array_t<float> renderImage(const py::object& job_argument, std::int64_t frame,
                               const std::vector<std::string>& overrides,
                               const std::optional<std::string>& device) {
  const Job job = makeJob(job_argument, overrides);
  const Device chosen = chooseDevice(device);
  FrameBuffer image;
  {
    py::gil_scoped_release unlocked;
    image = FrameRenderer(chosen, job).render(frame);
  }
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
  std::atomic<bool> stop = false;
  std::optional<py::error_already_set> callback_error;
  std::size_t done = 0;
  if (progress) {
    options.done = [&](const FrameDone& frame) {
      py::gil_scoped_acquire locked;
      try {
        (*progress)(frame.frame, ++done, todo.size());
      } catch (py::error_already_set& error) {
        if (!callback_error) callback_error = std::move(error);
        stop = true;
      }
    };
  }
  options.stop = [&] { return stop.load(); };
  options.warn = [](const std::string& message) { warn(message); };
  SequenceStats stats;
  {
    py::gil_scoped_release unlocked;
    const std::vector<Device> devices = openedDevices();
    checkHostMemory(job, options, devices.size(), 0);
    session.claimFrames();
    stats = renderSequence(devices, job, session.frames(), options);
    stats.out_of_range = session.outOfRange();
    if (!callback_error) session.finish([] { return false; });
  }
  if (callback_error) throw std::move(*callback_error);
  return py::module_::import("json").attr("loads")(statsJson(stats));
}

}  // namespace

PYBIND11_MODULE(noisefarm, m) {
  m.doc() =
      "noisefarm: procedural noise and turbulence on every OpenCL device.\n\n"
      "  noisefarm.devices()                               the OpenCL devices\n"
      "  noisefarm.sample('perlin', points, seed=7)        values at points (n, dims)\n"
      "  noisefarm.render_image({'pattern': {'type': 'fbm'}}, frame=1)   (h, w, 4) float32\n"
      "  noisefarm.render('job.toml', progress=callback)  the job's EXR frames";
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
  m.def("sample", &sample, py::arg("name"), py::arg("points"), py::kw_only(), py::arg("seed") = 0,
        py::arg("derivatives") = false, py::arg("device") = py::none(),
        "Evaluates noise `name` at `points` (n x dimensions, or n for 1D); keyword arguments are "
        "its parameters (as `noisefarm sample --param`). Returns float32 values, and with "
        "derivatives=True also the (n, dimensions) analytic gradients.");
  m.def("render_image", &renderImage, py::arg("job") = py::none(), py::kw_only(),
        py::arg("frame") = 1, py::arg("overrides") = std::vector<std::string>{},
        py::arg("device") = py::none(),
        "Renders one frame of `job` (a job file's path, or a dict of tables over the built-in "
        "default job) without writing anything: a (height, width, 4) float32 array of "
        "premultiplied linear RGBA, row 0 at the top. `overrides`: 'table.key=value' texts.");
  m.def("render", &render, py::arg("job") = py::none(), py::kw_only(),
        py::arg("frames") = py::none(), py::arg("progress") = py::none(),
        py::arg("overrides") = std::vector<std::string>{},
        "Renders the job's frames (or `frames`) to its EXR files on every device, calling "
        "progress(frame, done, total) after each frame; returns the run's statistics.");
}
