// Frame rendering and point sampling on one device.
#include "noisefarm/renderer.h"

#include <fmt/format.h>

#include <cmath>

#include "cl/device_impl.h"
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

std::size_t roundUp(std::size_t value, std::size_t multiple) {
  return (value + multiple - 1) / multiple * multiple;
}

cl::Program buildPattern(Device::Impl& device, const NoiseSpec& spec) {
  const std::string source = detail::resolveIncludes(generatePatternSource(spec), "<pattern>");
  return device.program(source, kBuildOptions);
}

double eventSeconds(const cl::Event& event) {
  const auto start = event.getProfilingInfo<CL_PROFILING_COMMAND_START>();
  const auto end = event.getProfilingInfo<CL_PROFILING_COMMAND_END>();
  return static_cast<double>(end - start) * 1e-9;
}

}  // namespace

struct FrameRenderer::Impl {
  Impl(Device d, const Job& j) : device(std::move(d)), job(j) {}
  Device device;
  Job job;
  cl::Kernel kernel;
  cl::Buffer pixels;
  cl::Buffer gradients;  // only when the job writes derivatives
  cl::NDRange global;
  cl::NDRange local;
  int pitch = 0;
  std::chrono::steady_clock::time_point first_launch{};
  FrameTimings timings;
};

FrameRenderer::FrameRenderer(Device device, const Job& job)
    : impl_(std::make_unique<Impl>(std::move(device), job)) {
  Impl& r = *impl_;
  Device::Impl& d = r.device.impl();
  cl::Program program = buildPattern(d, job.pattern.noise);
  cl_util::checked(fmt::format("preparing to render on device {}", d.info.id), [&] {
    r.kernel = cl::Kernel(program, job.output.derivatives ? "nf_render_gradient" : "nf_render");
    // A fixed work-group shape, so PoCL compiles the kernel for one local size only.
    const std::size_t limit = r.kernel.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(d.device);
    const std::size_t local_x = std::min<std::size_t>(32, limit);
    const std::size_t local_y = std::max<std::size_t>(1, std::min<std::size_t>(4, limit / local_x));
    const std::size_t width = roundUp(static_cast<std::size_t>(job.output.width), local_x);
    const std::size_t height = roundUp(static_cast<std::size_t>(job.output.height), local_y);
    const std::size_t bytes = width * height * sizeof(cl_float4);
    if (bytes > d.info.max_allocation) {
      throw Error(fmt::format("a {}x{} frame needs {} MiB, more than device {} allocates at once "
                              "({} MiB); lower output.width or output.height",
                              job.output.width, job.output.height, bytes >> 20, d.info.id,
                              d.info.max_allocation >> 20),
                  ExitCode::kRenderFailure);
    }
    r.pixels = cl::Buffer(d.context, CL_MEM_WRITE_ONLY, bytes);
    if (job.output.derivatives) r.gradients = cl::Buffer(d.context, CL_MEM_WRITE_ONLY, bytes);
    r.global = cl::NDRange(width, height);
    r.local = cl::NDRange(local_x, local_y);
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
  // Pixel (px, py) lies at origin + (px + 0.5) step_x + (py + 0.5) step_y; noise-space y points
  // up, so that what rises in noise space rises on screen.
  const double time = static_cast<double>(frame) / job.output.fps;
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

  Image image;
  image.width = job.output.width;
  image.height = job.output.height;
  image.pitch = r.pitch;
  Device::Impl& d = r.device.impl();
  cl_util::checked(fmt::format("rendering frame {} on device {}", frame, d.info.id), [&] {
    image.rgba.resize(r.global[0] * r.global[1] * 4);
    cl_uint arg = 0;
    r.kernel.setArg(arg++, r.pixels);
    if (job.output.derivatives) r.kernel.setArg(arg++, r.gradients);
    r.kernel.setArg(arg++, static_cast<cl_int>(r.pitch));
    r.kernel.setArg(arg++, domain);
    cl::Event kernel_done, read_done;
    d.queue.enqueueNDRangeKernel(r.kernel, cl::NullRange, r.global, r.local, nullptr, &kernel_done);
    if (r.first_launch == std::chrono::steady_clock::time_point{}) {
      r.first_launch = std::chrono::steady_clock::now();
    }
    if (job.output.derivatives) {
      image.gradients.resize(image.rgba.size());
      d.queue.enqueueReadBuffer(r.gradients, CL_FALSE, 0, image.gradients.size() * sizeof(float),
                                image.gradients.data());
    }
    d.queue.enqueueReadBuffer(r.pixels, CL_TRUE, 0, image.rgba.size() * sizeof(float),
                              image.rgba.data(), nullptr, &read_done);
    r.timings.kernel_seconds = eventSeconds(kernel_done);
    r.timings.read_seconds = eventSeconds(read_done);
  });
  return image;
}

std::vector<float> sampleNoise(const Device& device, const NoiseSpec& spec,
                               std::span<const double> coordinates, std::vector<float>* gradients) {
  const std::size_t dims = static_cast<std::size_t>(spec.dimensions);
  const std::size_t count = coordinates.size() / dims;
  if (count == 0) return {};
  Device::Impl& d = device.impl();
  cl::Program program = buildPattern(d, spec);
  constexpr std::size_t kLocal = 64;
  const std::size_t padded = roundUp(count, kLocal);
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
