// Frame rendering and point sampling on one device.
#include "noisefarm/renderer.h"

#include <fmt/format.h>

#include <cmath>

#include "cl/device_impl.h"
#include "image/image_stage.h"
#include "kernel_sources.h"
#include "noisefarm/error.h"

#include "common/domain.h"

namespace noisefarm {
namespace {

// Every program is built with explicit options: the OpenCL C version we write, and no relaxed
// math, so results agree across devices up to float rounding.
constexpr const char* kBuildOptions = "-cl-std=CL1.2";

// Splits a coordinate into its lattice cell and the fraction within it. The cell wraps modulo
// 2^32, where every hashed lattice repeats anyway, so any finite coordinate is valid.
void splitCoordinate(double x, cl_int& cell, cl_float& frac) {
  const double whole = std::floor(x);
  frac = static_cast<cl_float>(x - whole);
  const double wrapped = std::fmod(whole, 4294967296.0);
  cell = static_cast<cl_int>(static_cast<std::uint32_t>(static_cast<std::int64_t>(wrapped)));
}

cl::Program buildPattern(Device::Impl& device, const NoiseSpec& spec) {
  const std::string source = detail::resolveIncludes(generatePatternSource(spec), "<pattern>");
  return device.program(source, kBuildOptions);
}

// The noise-space placement of a frame's pixels at `time`. Pixel (px, py) lies at origin +
// (px + 0.5) step_x + (py + 0.5) step_y; noise-space y points up, so that what rises in noise
// space rises on screen.
nf_domain frameDomain(const Job& job, double time) {
  const double scale = job.pattern.frequency / job.output.width;
  std::array<double, 4> origin{};
  for (int axis = 0; axis < 4; ++axis) {
    origin[axis] = job.pattern.offset[axis] + job.pattern.velocity[axis] * time;
  }
  origin[0] -= 0.5 * job.output.width * scale;
  origin[1] += 0.5 * job.output.height * scale;
  nf_domain domain{};
  for (int axis = 0; axis < 4; ++axis) {
    splitCoordinate(origin[axis], domain.origin_cell.s[axis], domain.origin_frac.s[axis]);
  }
  domain.step_x.s[0] = static_cast<cl_float>(scale);
  domain.step_y.s[1] = static_cast<cl_float>(-scale);
  return domain;
}

double eventSeconds(const cl::Event& event) {
  const auto start = event.getProfilingInfo<CL_PROFILING_COMMAND_START>();
  const auto end = event.getProfilingInfo<CL_PROFILING_COMMAND_END>();
  return static_cast<double>(end - start) * 1e-9;
}

}  // namespace

struct FrameRenderer::Impl {
  Impl(Device d, const Job& j, RenderOptions o) : device(std::move(d)), job(j), options(o) {}
  Device device;
  Job job;
  RenderOptions options;
  // A pointwise noise is evaluated by `evaluate` at every pixel; a whole-image noise by its
  // stage, followed by `normalize` when asked and `difference` for derivatives.
  cl::Kernel evaluate;
  std::unique_ptr<detail::ImageStage> image_stage;
  cl::Kernel normalize;
  cl::Kernel difference;
  cl::Kernel shade;
  cl::Buffer values;
  cl::Buffer gradients;  // only when the job writes derivatives
  cl::Buffer pixels;
  cl::NDRange global;
  cl::NDRange local;
  int pitch = 0;
  std::chrono::steady_clock::time_point first_launch{};
  FrameTimings timings;
};

FrameRenderer::FrameRenderer(Device device, const Job& job, RenderOptions options)
    : impl_(std::make_unique<Impl>(std::move(device), job, options)) {
  Impl& r = *impl_;
  Device::Impl& d = r.device.impl();
  const NoiseSpec& spec = job.pattern.noise;
  cl::Program program = buildPattern(d, spec);
  cl_util::checked(fmt::format("preparing to render on device {}", d.info.id), [&] {
    std::size_t width = static_cast<std::size_t>(job.output.width);
    std::size_t height = static_cast<std::size_t>(job.output.height);
    if (spec.noise->wholeImage()) {
      // Stages write tightly packed rows (what FFTs and scans want); the frame passes run on
      // exactly the frame.
      r.image_stage =
          spec.noise->image_stage({d, program, spec, job.output.width, job.output.height});
      r.normalize = cl::Kernel(program, "nf_normalize_frame");
      r.difference = cl::Kernel(program, "nf_difference_frame");
      r.local = cl::NullRange;
    } else {
      r.evaluate = cl::Kernel(program, job.output.derivatives ? "nf_render_gradient" : "nf_render");
      // A fixed work-group shape, so PoCL compiles the kernel for one local size only.
      const std::size_t limit = r.evaluate.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(d.device);
      const std::size_t local_x = std::min<std::size_t>(32, limit);
      const std::size_t local_y =
          std::max<std::size_t>(1, std::min<std::size_t>(4, limit / local_x));
      width = detail::roundUp(width, local_x);
      height = detail::roundUp(height, local_y);
      r.local = cl::NDRange(local_x, local_y);
    }
    r.shade = cl::Kernel(program, "nf_shade_frame");
    d.checkAllocation(width * height * sizeof(cl_float4), "its pixels", job.output.width,
                      job.output.height);
    r.values = cl::Buffer(d.context, CL_MEM_READ_WRITE, width * height * sizeof(cl_float));
    r.pixels = cl::Buffer(d.context, CL_MEM_WRITE_ONLY, width * height * sizeof(cl_float4));
    if (job.output.derivatives) {
      r.gradients = cl::Buffer(d.context, CL_MEM_WRITE_ONLY, width * height * sizeof(cl_float4));
    }
    r.global = cl::NDRange(width, height);
    r.pitch = static_cast<int>(width);
  });
}

FrameRenderer::~FrameRenderer() = default;

const Device& FrameRenderer::device() const { return impl_->device; }

const FrameTimings& FrameRenderer::lastTimings() const { return impl_->timings; }

std::chrono::steady_clock::time_point FrameRenderer::firstLaunch() const {
  return impl_->first_launch;
}

Image FrameRenderer::render(std::int64_t frame) {
  Impl& r = *impl_;
  const Job& job = r.job;
  const NoiseSpec& spec = job.pattern.noise;
  const double time = static_cast<double>(frame) / job.output.fps;

  Image image;
  image.width = job.output.width;
  image.height = job.output.height;
  image.pitch = r.pitch;
  Device::Impl& d = r.device.impl();
  cl_util::checked(fmt::format("rendering frame {} on device {}", frame, d.info.id), [&] {
    cl::Event started, shaded, read_done;
    const cl_int pitch = r.pitch;
    if (r.image_stage) {
      d.queue.enqueueMarkerWithWaitList(nullptr, &started);
      r.image_stage->enqueue(r.values, frame, time);
      if (spec.normalize) {
        r.normalize.setArg(0, r.values);
        r.normalize.setArg(1, pitch);
        d.queue.enqueueNDRangeKernel(r.normalize, cl::NullRange, r.global, r.local);
      }
      if (job.output.derivatives) {
        r.difference.setArg(0, r.values);
        r.difference.setArg(1, r.gradients);
        r.difference.setArg(2, pitch);
        r.difference.setArg(3, static_cast<cl_int>(image.width));
        r.difference.setArg(4, static_cast<cl_int>(image.height));
        r.difference.setArg(5, static_cast<cl_int>(spec.dimensions == 2));
        d.queue.enqueueNDRangeKernel(r.difference, cl::NullRange, r.global, r.local);
      }
    } else {
      cl_uint arg = 0;
      r.evaluate.setArg(arg++, r.values);
      if (job.output.derivatives) r.evaluate.setArg(arg++, r.gradients);
      r.evaluate.setArg(arg++, pitch);
      r.evaluate.setArg(arg++, frameDomain(job, time));
      d.queue.enqueueNDRangeKernel(r.evaluate, cl::NullRange, r.global, r.local, nullptr, &started);
    }
    if (r.first_launch == std::chrono::steady_clock::time_point{}) {
      r.first_launch = std::chrono::steady_clock::now();
    }
    const Range display = (r.image_stage ? r.image_stage->displayRange() : std::nullopt)
                              .value_or(spec.displayRange());
    r.shade.setArg(0, r.values);
    r.shade.setArg(1, r.pixels);
    r.shade.setArg(2, pitch);
    r.shade.setArg(3, static_cast<cl_float>(display.min));
    r.shade.setArg(4, static_cast<cl_float>(1.0 / (double{display.max} - display.min)));
    d.queue.enqueueNDRangeKernel(r.shade, cl::NullRange, r.global, r.local, nullptr, &shaded);

    const std::size_t pixels = r.global[0] * r.global[1];
    if (job.output.derivatives) {
      image.gradients.resize(pixels * 4);
      d.queue.enqueueReadBuffer(r.gradients, CL_FALSE, 0, pixels * sizeof(cl_float4),
                                image.gradients.data());
    }
    if (r.options.values) {
      image.values.resize(pixels);
      d.queue.enqueueReadBuffer(r.values, CL_FALSE, 0, pixels * sizeof(cl_float),
                                image.values.data());
    }
    image.rgba.resize(pixels * 4);
    d.queue.enqueueReadBuffer(r.pixels, CL_TRUE, 0, pixels * sizeof(cl_float4), image.rgba.data(),
                              nullptr, &read_done);
    r.timings.kernel_seconds =
        static_cast<double>(shaded.getProfilingInfo<CL_PROFILING_COMMAND_END>() -
                            started.getProfilingInfo<CL_PROFILING_COMMAND_START>()) *
        1e-9;
    r.timings.read_seconds = eventSeconds(read_done);
  });
  return image;
}

std::vector<float> sampleNoise(const Device& device, const NoiseSpec& spec,
                               std::span<const double> coordinates, std::vector<float>* gradients) {
  if (spec.noise->wholeImage()) {
    throw JobError("", "--noise",
                   fmt::format("{} is a whole-image noise, computed for whole frames only: render "
                               "it (noisefarm render --set pattern.type={})",
                               spec.noise->name, spec.noise->name));
  }
  const std::size_t dims = static_cast<std::size_t>(spec.dimensions);
  const std::size_t count = coordinates.size() / dims;
  if (count == 0) return {};
  Device::Impl& d = device.impl();
  cl::Program program = buildPattern(d, spec);
  constexpr std::size_t kLocal = 64;
  const std::size_t padded = detail::roundUp(count, kLocal);
  std::vector<cl_int4> cells(padded, cl_int4{});
  std::vector<cl_float4> fracs(padded, cl_float4{});
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t axis = 0; axis < dims; ++axis) {
      splitCoordinate(coordinates[i * dims + axis], cells[i].s[axis], fracs[i].s[axis]);
    }
  }
  std::vector<float> values(padded);
  std::vector<cl_float4> gradient_values(gradients != nullptr ? padded : 0);
  cl_util::checked(fmt::format("sampling {} noise on device {}", spec.noise->name, d.info.id), [&] {
    cl::Buffer cell_buffer(d.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR,
                           padded * sizeof(cl_int4), cells.data());
    cl::Buffer frac_buffer(d.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR,
                           padded * sizeof(cl_float4), fracs.data());
    cl::Buffer out(d.context, CL_MEM_WRITE_ONLY, padded * sizeof(float));
    cl::Kernel kernel(program, gradients != nullptr ? "nf_sample_gradient" : "nf_sample");
    kernel.setArg(0, cell_buffer);
    kernel.setArg(1, frac_buffer);
    kernel.setArg(2, out);
    cl::Buffer gradient_buffer;
    if (gradients != nullptr) {
      gradient_buffer = cl::Buffer(d.context, CL_MEM_WRITE_ONLY, padded * sizeof(cl_float4));
      kernel.setArg(3, gradient_buffer);
    }
    const std::size_t limit = kernel.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(d.device);
    d.queue.enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(padded),
                                 cl::NDRange(std::min(kLocal, limit)));
    d.queue.enqueueReadBuffer(out, CL_TRUE, 0, padded * sizeof(float), values.data());
    if (gradients != nullptr) {
      d.queue.enqueueReadBuffer(gradient_buffer, CL_TRUE, 0, padded * sizeof(cl_float4),
                                gradient_values.data());
    }
  });
  values.resize(count);
  if (gradients != nullptr) {
    gradients->resize(count * dims);
    for (std::size_t i = 0; i < count; ++i) {
      for (std::size_t axis = 0; axis < dims; ++axis) {
        (*gradients)[i * dims + axis] = gradient_values[i].s[axis];
      }
    }
  }
  return values;
}

}  // namespace noisefarm
