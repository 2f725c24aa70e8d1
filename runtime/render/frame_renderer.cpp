// SPDX-License-Identifier: Apache-2.0
// Frame rendering and point sampling on one device.
#include "noisefarm/renderer.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <stdexcept>
#include <utility>

#include "cl/device_impl.h"
#include "cl/fault_injection.h"
#include "cl/kernel_sources.h"
#include "noisefarm/error.h"
#include "render/stages/whole_image_stage.h"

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

std::string programSource(const PatternNode& root, double footprint, const Ramp* ramp,
                          int lanes = 1, const PatternLoop& loop = {}) {
  return detail::resolveIncludes(generatePatternSource(root, footprint, ramp, lanes, loop),
                                 "<pattern>");
}

// What the job's program loops by.
PatternLoop loopOf(const Job& job) { return {job.pattern.loop, job.pattern.velocity}; }

// `entry`: the one of render.cl's pointwise entry points the program is for (NF_RENDER,
// NF_RENDER_GRADIENT, NF_SAMPLE or NF_SAMPLE_GRADIENT). Each holds its own inlined copy of the
// pattern, and PoCL parses the whole program's bitcode at every build, its cache's included.
// `lanes` > 1: the program over lanes, whose one entry point is nf_render.
cl::Program buildPattern(Device::Impl& device, const PatternNode& root, double footprint,
                         const char* entry, const Ramp* ramp = nullptr, int lanes = 1,
                         const PatternLoop& loop = {}) {
  return device.program(programSource(root, footprint, ramp, lanes, loop),
                        fmt::format("{} -D NF_ENTRY={}", kBuildOptions, entry));
}

// The texels of the pattern's input images and fields one after another, as its program reads
// them: the fields' zeros until their stages write them.
cl::Buffer imageBuffer(Device::Impl& device, const PatternNode& root) {
  std::vector<float> texels;
  for (const InputImage* image : patternImages(root)) {
    if (image->texels.empty()) {
      texels.resize(texels.size() + static_cast<std::size_t>(image->width) * image->height);
    } else {
      texels.insert(texels.end(), image->texels.begin(), image->texels.end());
    }
  }
  if (texels.empty()) texels.push_back(0.0f);  // OpenCL has no empty buffers
  const std::size_t bytes = texels.size() * sizeof(float);
  if (bytes > device.info.max_allocation) {
    throw Error(fmt::format("the pattern's input images and whole-image fields need {} MiB, more "
                            "than device {} allocates at once ({} MiB): use smaller images or "
                            "frames",
                            (bytes + (1 << 20) - 1) >> 20, device.info.id,
                            device.info.max_allocation >> 20),
                ExitCode::kRenderFailure);
  }
  const cl_mem_flags access = patternFields(root).empty() ? CL_MEM_READ_ONLY : CL_MEM_READ_WRITE;
  return device.buffer(access | CL_MEM_COPY_HOST_PTR, bytes, "the input images", texels.data());
}

// The noise-space placement of a frame's pixels at `time`. Pixel (px, py) lies at origin +
// (px + 0.5) step_x + (py + 0.5) step_y; noise-space y points up, so that what rises in noise
// space rises on screen. A looping pattern moves itself (its program's root).
nf_domain frameDomain(const Job& job, double time) {
  const double scale = job.pattern.frequency / job.output.width;
  const double moved = job.pattern.loop > 0 ? 0.0 : time;
  std::array<double, 4> origin{};
  for (int axis = 0; axis < 4; ++axis) {
    origin[axis] = job.pattern.offset[axis] + job.pattern.velocity[axis] * moved;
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

// Sets `domain` as the NF_DOMAIN_ARGS of `kernel` from argument `arg` on; returns the next.
cl_uint setDomainArgs(cl::Kernel& kernel, cl_uint arg, const nf_domain& domain) {
  for (const cl_int c : domain.origin_cell.s) kernel.setArg(arg++, c);
  for (const cl_float4* vector : {&domain.origin_frac, &domain.step_x, &domain.step_y}) {
    for (const cl_float c : vector->s) kernel.setArg(arg++, c);
  }
  return arg;
}

// The loop `field` is in below `node`: the innermost looping flow's above it, else `outer`.
// Negative: `field` is not below `node`.
int fieldLoop(const PatternNode& node, const PatternNode& field, int outer) {
  if (&node == &field) return outer;
  const int loop =
      node.material != nullptr && node.material->flow ? node.material->flow(node.params).loop : 0;
  for (const PatternNode& child : node.children) {
    const int found = fieldLoop(child, field, loop > 0 ? loop : outer);
    if (found >= 0) return found;
  }
  return -1;
}

// A buffer the host can map (CL_MEM_ALLOC_HOST_PTR: pinned memory on a discrete GPU, which
// read-back fills by DMA; plain host memory on a CPU), mapped while the host holds its frame.
struct HostBlock {
  cl::CommandQueue queue;
  cl::Buffer buffer;
  void* mapped = nullptr;
  std::size_t bytes = 0;

  HostBlock() = default;
  HostBlock(const HostBlock&) = delete;
  HostBlock& operator=(const HostBlock&) = delete;
  ~HostBlock() {
    if (mapped != nullptr) {
      clEnqueueUnmapMemObject(queue(), buffer(), mapped, 0, nullptr, nullptr);
      clFlush(queue());
    }
  }
};

// `count` floats in a mapped host block of `device`, or on the heap where one allocation of
// the device cannot hold them.
HostFloats hostFloats(Device::Impl& device, std::size_t count) {
  const std::size_t bytes = count * sizeof(float);
  if (bytes > device.info.max_allocation) return HostFloats(count);
  auto block = std::make_shared<HostBlock>();
  block->queue = device.queue;
  block->bytes = bytes;
  block->buffer = device.buffer(CL_MEM_READ_WRITE | CL_MEM_ALLOC_HOST_PTR, bytes, "a frame");
  detail::injectFault(device.info.id, detail::FaultSite::kMap);
  block->mapped =
      device.queue.enqueueMapBuffer(block->buffer, CL_TRUE, CL_MAP_READ | CL_MAP_WRITE, 0, bytes);
  auto* data = static_cast<float*>(block->mapped);
  return HostFloats(data, count, std::move(block), &device);
}

// Makes `floats` `count` floats of a host block of `device`, keeping its memory when it is one.
void useHostBlock(HostFloats& floats, Device::Impl& device, std::size_t count) {
  if (floats.owner() != &device || floats.size() != count) floats = hostFloats(device, count);
}

// Seconds from `from`'s profiling point to `to`'s. Throws cl::Error where the driver gives no
// profiling info (CL_PROFILING_INFO_NOT_AVAILABLE) or gives an end before its start.
double profiledSeconds(const cl::Event& from, cl_profiling_info from_point, const cl::Event& to,
                       cl_profiling_info to_point) {
  cl_ulong start = 0, end = 0;
  from.getProfilingInfo(from_point, &start);
  to.getProfilingInfo(to_point, &end);
  if (end < start) throw cl::Error(CL_PROFILING_INFO_NOT_AVAILABLE, "clGetEventProfilingInfo");
  return static_cast<double>(end - start) * 1e-9;
}

}  // namespace

struct FrameRenderer::Impl {
  Impl(Device d, Job j, RenderOptions o) : device(std::move(d)), job(std::move(j)), options(o) {}

  // A frame in flight: its band buffers on the device, the host image its bands are read into,
  // and the events of its bands (for timings).
  struct Slot {
    cl::Buffer values;
    cl::Buffer gradients;  // only when the job writes derivatives
    cl::Buffer pixels;     // only when the image's pixels are not written in place
    FrameBuffer image;
    HostBlock* pixels_in_place = nullptr;  // the image's block the shading writes, if any
    std::vector<cl::Event> started, shaded, read;
  };

  // A whole-image noise below the root: its stage, the buffer it computes the field into, and
  // where the field's texels lie in `images`.
  struct Field {
    std::unique_ptr<detail::WholeImageStage> stage;
    cl::Buffer values;
    int width = 0, height = 0;
    std::size_t offset = 0;  // floats
    int loop = 0;            // frames it repeats after, as the loop it is in; 0: none
  };

  // Enqueues rows [first_row, first_row + rows) of frame `frame` into the slot's buffers and
  // their non-blocking read-back into its image.
  void enqueueBand(Slot& slot, std::int64_t frame, int first_row, int rows);
  // Prepares the stages of the pattern's fields, each for its whole field at once.
  void prepareFields(const cl::Program& program);
  // Enqueues the computation of every field for frame `frame` and its copy into `images`.
  void enqueueFields(std::int64_t frame, double time);
  // Prepares the slot's image for a frame: its arrays in host blocks of the device, and its
  // pixels unmapped for the shading to write when the device shares the host's memory.
  void prepareImage(Slot& slot, FrameBuffer reuse);

  Device device;
  Job job;
  RenderOptions options;
  // A pointwise noise is evaluated by `evaluate` at every pixel; a whole-image noise by its
  // stage, followed by `normalize` when asked and `difference` for derivatives.
  cl::Kernel evaluate;
  std::unique_ptr<detail::WholeImageStage> image_stage;
  cl::Kernel normalize;
  cl::Kernel difference;
  cl::Kernel shade;
  // Two frames in flight, each in bands of rows (the whole frame unless a frame's pixels are
  // more than the device allocates at once): the device renders one while the other is read
  // back and handed on.
  std::array<Slot, 2> slots;
  std::deque<std::size_t> pending;  // slots submitted and not yet finished, oldest first
  std::size_t next_slot = 0;
  cl::Buffer images;          // what the pattern reads (patternImages())
  std::vector<Field> fields;  // patternFields()
  int pitch = 0;              // floats from one row to the next (pointwise rows are padded)
  int rows = 0;               // the frame's rows, padded to the work-group height
  int band_rows = 0;          // rows a band holds, a multiple of the work-group height
  Range display;              // the values shading maps onto the ramp
  // The device shares the host's memory: shading writes the frame's pixels into the host
  // block itself, and read-back is a map (no copy).
  bool shade_in_place = false;
  cl::NDRange local;           // a work-group of the frame passes, one pixel an item
  int lanes = 1;               // the lane width of `evaluate`'s program (patternLanes)
  int item_pixels = 1;         // pixels an item of `evaluate` renders: lanes x lane vectors
  cl::NDRange evaluate_local;  // the same pixels as `local`, in items of `evaluate`
  std::chrono::steady_clock::time_point first_launch{};
  FrameTimings timings;
};

FrameRenderer::FrameRenderer(Device device, const Job& job, RenderOptions options)
    : impl_(std::make_unique<Impl>(std::move(device), job, options)) {
  Impl& r = *impl_;
  Device::Impl& d = r.device.impl();
  const PatternNode& root = job.pattern.root;
  const int width = job.output.width, height = job.output.height;
  if (!root.wholeImage() && !job.output.derivatives && job.pattern.loop == 0) {
    r.lanes = patternLanes(root, options.lanes > 0 ? options.lanes : d.info.lanes);
    r.item_pixels = r.lanes > 1 ? r.lanes * patternLaneVectors(root) : 1;
  }
  cl::Program program = buildPattern(d, root, job.pattern.footprint(job.output),
                                     job.output.derivatives ? "NF_RENDER_GRADIENT" : "NF_RENDER",
                                     &job.pattern.ramp, r.lanes, loopOf(job));
  cl_util::checked(fmt::format("preparing to render on device {}", d.info.id), [&] {
    std::size_t local_x = 1, local_y = 1;  // pixels
    if (!root.wholeImage()) {
      r.evaluate = cl::Kernel(program, job.output.derivatives ? "nf_render_gradient" : "nf_render");
      // A fixed work-group shape, so PoCL compiles the kernel for one local size only: 4 rows
      // of 32 pixels, or of 128 over lanes. PoCL runs a group's items as loops, and 2 items of
      // 16 lanes left those too short to overlap (perlin 3D 1530 against 1800 Msamples/s, fBm-8
      // 200 against 307), where one pixel an item the default fire ran 7% slower at 128
      // (docs/performance.md).
      const std::size_t limit = r.evaluate.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(d.device);
      const auto item_pixels = static_cast<std::size_t>(r.item_pixels);
      const std::size_t row_pixels = r.lanes > 1 ? 128 : 32;
      const std::size_t items_x =
          std::max<std::size_t>(1, std::min(row_pixels / item_pixels, limit));
      local_x = items_x * item_pixels;
      local_y = std::max<std::size_t>(1, std::min<std::size_t>(4, limit / items_x));
      r.local = cl::NDRange(local_x, local_y);
      r.evaluate_local = cl::NDRange(items_x, local_y);
    }
    // Whole-image stages write tightly packed rows (what FFTs and scans want), and the frame
    // passes run on exactly the frame.
    r.pitch = static_cast<int>(detail::roundUp(static_cast<std::size_t>(width), local_x));
    r.rows = static_cast<int>(detail::roundUp(static_cast<std::size_t>(height), local_y));
    const std::size_t row_bytes = static_cast<std::size_t>(r.pitch) * sizeof(cl_float4);
    const std::size_t fitting = d.info.max_allocation / row_bytes / local_y * local_y;
    r.band_rows =
        static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(r.rows), fitting));
    if (r.band_rows == 0) {
      d.checkAllocation(row_bytes * local_y, "one row of its pixels", width, height);
    }
    // A tile limit of the caller's: pointwise patterns and stages that band take it.
    const std::size_t tile_rows =
        options.max_tile_pixels == 0
            ? static_cast<std::size_t>(r.rows)
            : std::max<std::size_t>(local_y, options.max_tile_pixels / r.pitch / local_y * local_y);
    if (!root.wholeImage()) {
      r.band_rows =
          std::min(r.band_rows, static_cast<int>(std::min<std::size_t>(tile_rows, r.rows)));
    }
    if (root.wholeImage()) {
      const NoiseSpec& spec = root.noise;
      r.image_stage = detail::makeWholeImageStage(spec.noise->stage,
                                                  {d, program, spec, width, height, r.band_rows});
      if (tile_rows < static_cast<std::size_t>(r.band_rows) && r.image_stage->bands() &&
          !job.output.derivatives) {
        r.band_rows = static_cast<int>(tile_rows);
        r.image_stage = detail::makeWholeImageStage(spec.noise->stage,
                                                    {d, program, spec, width, height, r.band_rows});
      }
      // Differences need each pixel's neighbours, and most stages the whole frame at once.
      if (r.band_rows < height && (job.output.derivatives || !r.image_stage->bands())) {
        d.checkAllocation(static_cast<std::size_t>(height) * row_bytes,
                          fmt::format("its pixels at once ({} noise{})", spec.noise->name,
                                      job.output.derivatives ? " with derivatives" : ""),
                          width, height);
      }
      r.normalize = cl::Kernel(program, "nf_normalize_frame");
      r.difference = cl::Kernel(program, "nf_difference_frame");
    }
    r.shade = cl::Kernel(program, "nf_shade_frame");
    if (!root.wholeImage()) {
      r.images = imageBuffer(d, root);
      r.prepareFields(program);
    }
    r.display = (r.image_stage ? r.image_stage->displayRange() : std::nullopt)
                    .value_or(root.displayRange(job.pattern.footprint(job.output)));
    const std::size_t band_pixels = static_cast<std::size_t>(r.pitch) * r.band_rows;
    r.shade_in_place =
        d.info.host_unified_memory &&
        static_cast<std::size_t>(r.pitch) * r.rows * sizeof(cl_float4) <= d.info.max_allocation;
    for (Impl::Slot& slot : r.slots) {
      slot.values = d.buffer(CL_MEM_READ_WRITE, band_pixels * sizeof(cl_float), "a frame's values");
      if (!r.shade_in_place) {
        slot.pixels =
            d.buffer(CL_MEM_WRITE_ONLY, band_pixels * sizeof(cl_float4), "a frame's pixels");
      }
      if (job.output.derivatives) {
        slot.gradients =
            d.buffer(CL_MEM_WRITE_ONLY, band_pixels * sizeof(cl_float4), "a frame's gradients");
      }
    }
  });
}

FrameRenderer::~FrameRenderer() = default;

std::string renderProgramSource(const Job& job) {
  return programSource(job.pattern.root, job.pattern.footprint(job.output), &job.pattern.ramp, 1,
                       loopOf(job));
}

const Device& FrameRenderer::device() const { return impl_->device; }

const FrameTimings& FrameRenderer::lastTimings() const { return impl_->timings; }

int FrameRenderer::lanes() const { return impl_->lanes; }

std::chrono::steady_clock::time_point FrameRenderer::firstLaunch() const {
  return impl_->first_launch;
}

void FrameRenderer::Impl::prepareFields(const cl::Program& program) {
  Device::Impl& d = device.impl();
  std::size_t offset = 0;
  const std::vector<const PatternNode*> nodes = patternFields(job.pattern.root);
  for (const InputImage* image : patternImages(job.pattern.root)) {
    const auto node = std::find_if(nodes.begin(), nodes.end(), [&](const PatternNode* field) {
      return field->image.data.get() == image;
    });
    const int width = image->width, height = image->height;
    if (node != nodes.end()) {
      const NoiseSpec& spec = (*node)->noise;
      const std::size_t bytes = static_cast<std::size_t>(width) * height * sizeof(cl_float);
      d.checkAllocation(
          bytes, fmt::format("the field of {} noise ([{}])", spec.noise->name, (*node)->path),
          width, height);
      fields.push_back(
          {detail::makeWholeImageStage(spec.noise->stage, {d, program, spec, width, height, height,
                                                           spec.noise->field_tiles}),
           d.buffer(CL_MEM_READ_WRITE, bytes, "a whole-image noise's field"), width, height, offset,
           fieldLoop(job.pattern.root, **node, job.pattern.loop)});
    }
    offset += static_cast<std::size_t>(width) * height;
  }
}

void FrameRenderer::Impl::enqueueFields(std::int64_t frame, double time) {
  const cl::CommandQueue& queue = device.impl().queue;
  for (Field& field : fields) {
    // Inside a loop, frame loop + k is frame k for the field too.
    const std::int64_t own = field.loop > 0 ? frame % field.loop : frame;
    field.stage->enqueue(field.values, own,
                         field.loop > 0 ? static_cast<double>(own) / job.output.fps : time, 0,
                         field.height);
    queue.enqueueCopyBuffer(
        field.values, images, 0, field.offset * sizeof(cl_float),
        static_cast<std::size_t>(field.width) * field.height * sizeof(cl_float));
  }
}

void FrameRenderer::Impl::enqueueBand(Slot& slot, std::int64_t frame, int first_row, int band) {
  FrameBuffer& image = slot.image;
  const cl::Buffer& values = slot.values;
  const cl::Buffer& gradients = slot.gradients;
  const cl::Buffer& pixels = slot.pixels_in_place ? slot.pixels_in_place->buffer : slot.pixels;
  Device::Impl& d = device.impl();
  const PatternNode& root = job.pattern.root;
  const double time = static_cast<double>(frame) / job.output.fps;
  const cl::NDRange grid(static_cast<std::size_t>(pitch), static_cast<std::size_t>(band));
  cl::Event started, shaded;
  if (image_stage) {
    d.queue.enqueueMarkerWithWaitList(nullptr, &started);
    image_stage->enqueue(values, frame, time, first_row, band);
    if (root.noise.normalize) {
      detail::setArgs(normalize, values, pitch);
      d.queue.enqueueNDRangeKernel(normalize, cl::NullRange, grid, local);
    }
    if (job.output.derivatives) {
      detail::setArgs(difference, values, gradients, pitch, image.width, image.height,
                      static_cast<cl_int>(root.dimensions() == 2));
      d.queue.enqueueNDRangeKernel(difference, cl::NullRange, grid, local);
    }
  } else {
    // The fields once a frame, before its first band; the queue runs in order, so the next
    // frame's fields wait for this frame's bands.
    const bool fields_first = first_row == 0 && !fields.empty();
    if (fields_first) {
      d.queue.enqueueMarkerWithWaitList(nullptr, &started);
      enqueueFields(frame, time);
    }
    cl_uint arg = 0;
    evaluate.setArg(arg++, values);
    if (job.output.derivatives) evaluate.setArg(arg++, gradients);
    evaluate.setArg(arg++, pitch);
    arg = setDomainArgs(evaluate, arg, frameDomain(job, time));
    evaluate.setArg(arg++, static_cast<cl_int>(first_row));
    evaluate.setArg(arg++, images);
    evaluate.setArg(arg++, static_cast<cl_float>(frame));
    evaluate.setArg(arg++, static_cast<cl_float>(job.output.fps));
    detail::injectFault(d.info.id, detail::FaultSite::kEnqueue);
    d.queue.enqueueNDRangeKernel(
        evaluate, cl::NullRange,
        cl::NDRange(static_cast<std::size_t>(pitch / item_pixels), static_cast<std::size_t>(band)),
        evaluate_local, nullptr, fields_first ? nullptr : &started);
  }
  if (first_launch == std::chrono::steady_clock::time_point{}) {
    first_launch = std::chrono::steady_clock::now();
  }
  const std::size_t offset = static_cast<std::size_t>(first_row) * pitch;
  const std::size_t count = static_cast<std::size_t>(band) * pitch;
  detail::setArgs(shade, values, pixels, static_cast<cl_int>(slot.pixels_in_place ? offset : 0),
                  pitch, static_cast<cl_float>(display.min),
                  static_cast<cl_float>(1.0 / (double{display.max} - display.min)),
                  static_cast<cl_int>(first_row),
                  static_cast<cl_float>(1.0 / std::max(1, image.height - 1)));
  d.queue.enqueueNDRangeKernel(shade, cl::NullRange, grid, local, nullptr, &shaded);

  if (job.output.derivatives) {
    d.queue.enqueueReadBuffer(gradients, CL_FALSE, 0, count * sizeof(cl_float4),
                              image.gradients.data() + offset * 4);
  }
  if (options.values) {
    d.queue.enqueueReadBuffer(values, CL_FALSE, 0, count * sizeof(cl_float),
                              image.values.data() + offset);
  }
  cl::Event read_done;
  if (!slot.pixels_in_place) {
    d.queue.enqueueReadBuffer(pixels, CL_FALSE, 0, count * sizeof(cl_float4),
                              image.rgba.data() + offset * 4, nullptr, &read_done);
  } else if (first_row + band >= rows) {
    HostBlock& block = *slot.pixels_in_place;
    block.mapped = d.queue.enqueueMapBuffer(block.buffer, CL_FALSE, CL_MAP_READ | CL_MAP_WRITE, 0,
                                            block.bytes, nullptr, &read_done);
  } else {
    d.queue.enqueueMarkerWithWaitList(nullptr, &read_done);
  }
  d.queue.flush();  // start it now: the caller may wait on another frame first
  slot.started.push_back(started);
  slot.shaded.push_back(shaded);
  slot.read.push_back(read_done);
}

void FrameRenderer::submit(std::int64_t frame, FrameBuffer reuse) {
  Impl& r = *impl_;
  if (r.pending.size() == r.slots.size()) {
    throw std::logic_error("FrameRenderer::submit: two frames are in flight already");
  }
  Impl::Slot& slot = r.slots[r.next_slot];
  slot.started.clear();
  slot.shaded.clear();
  slot.read.clear();
  const Device::Impl& d = r.device.impl();
  cl_util::checked(fmt::format("rendering frame {} on device {}", frame, d.info.id), [&] {
    r.prepareImage(slot, std::move(reuse));
    for (int first_row = 0; first_row < r.rows; first_row += r.band_rows) {
      r.enqueueBand(slot, frame, first_row, std::min(r.band_rows, r.rows - first_row));
    }
  });
  r.pending.push_back(r.next_slot);
  r.next_slot = (r.next_slot + 1) % r.slots.size();
}

void FrameRenderer::Impl::prepareImage(Slot& slot, FrameBuffer reuse) {
  Device::Impl& d = device.impl();
  // Memory of a frame already written, when it is this device's: no fresh pages to fault in.
  FrameBuffer& image = slot.image;
  image = std::move(reuse);
  image.width = job.output.width;
  image.height = job.output.height;
  image.pitch = pitch;
  const std::size_t count = static_cast<std::size_t>(pitch) * rows;
  useHostBlock(image.rgba, d, count * 4);
  if (job.output.derivatives) useHostBlock(image.gradients, d, count * 4);
  if (options.values) useHostBlock(image.values, d, count);
  slot.pixels_in_place = nullptr;
  if (shade_in_place && image.rgba.owner() == &d) {
    slot.pixels_in_place = static_cast<HostBlock*>(image.rgba.keeper().get());
    d.queue.enqueueUnmapMemObject(slot.pixels_in_place->buffer, slot.pixels_in_place->mapped);
    slot.pixels_in_place->mapped = nullptr;
  }
}

FrameBuffer FrameRenderer::finish() {
  Impl& r = *impl_;
  if (r.pending.empty()) throw std::logic_error("FrameRenderer::finish: no frame in flight");
  Impl::Slot& slot = r.slots[r.pending.front()];
  r.pending.pop_front();
  const Device::Impl& d = r.device.impl();
  cl_util::checked(fmt::format("reading a frame back from device {}", d.info.id), [&] {
    detail::injectFault(d.info.id, detail::FaultSite::kRead);
    cl::WaitForEvents(slot.read);
  });
  // The frame is read back; its timings are a measurement, and a driver without them (some do
  // not time every command) renders it all the same.
  r.timings = {};
  try {
    detail::injectFault(d.info.id, detail::FaultSite::kProfile);
    for (std::size_t band = 0; band < slot.read.size(); ++band) {
      r.timings.kernel_seconds += profiledSeconds(slot.started[band], CL_PROFILING_COMMAND_START,
                                                  slot.shaded[band], CL_PROFILING_COMMAND_END);
      r.timings.pattern_seconds += profiledSeconds(slot.started[band], CL_PROFILING_COMMAND_START,
                                                   slot.shaded[band], CL_PROFILING_COMMAND_START);
      r.timings.read_seconds += profiledSeconds(slot.read[band], CL_PROFILING_COMMAND_START,
                                                slot.read[band], CL_PROFILING_COMMAND_END);
    }
  } catch (const cl::Error&) {
    r.timings = {.profiled = false};
  }
  FrameBuffer& image = slot.image;
  if (slot.pixels_in_place != nullptr) {
    // A map may place the block elsewhere in the host's address space.
    HostBlock& block = *slot.pixels_in_place;
    image.rgba = HostFloats(static_cast<float*>(block.mapped), image.rgba.size(),
                            image.rgba.keeper(), &r.device.impl());
    slot.pixels_in_place = nullptr;
  }
  return std::move(slot.image);
}

FrameBuffer FrameRenderer::render(std::int64_t frame, FrameBuffer reuse) {
  submit(frame, std::move(reuse));
  return finish();
}

namespace {

std::vector<float> samplePoints(const Device& device, const PatternNode& root,
                                std::span<const double> coordinates, std::vector<float>* gradients,
                                const std::string& type_key, double time) {
  if (root.wholeImage()) {
    throw JobError("", type_key,
                   fmt::format("{} is a whole-image noise, computed for whole frames only: render "
                               "it (noisefarm render --set pattern.type={})",
                               root.type(), root.type()));
  }
  if (const std::vector<const PatternNode*> fields = patternFields(root); !fields.empty()) {
    throw JobError("", fields[0]->path + ".type",
                   fmt::format("{} is a whole-image noise, a field computed for whole frames "
                               "only: render the pattern instead of sampling it",
                               fields[0]->type()));
  }
  const auto dims = static_cast<std::size_t>(root.dimensions());
  const std::size_t count = coordinates.size() / dims;
  if (count == 0) return {};
  Device::Impl& d = device.impl();
  cl::Program program =
      buildPattern(d, root, 0.0, gradients != nullptr ? "NF_SAMPLE_GRADIENT" : "NF_SAMPLE");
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
  cl_util::checked(fmt::format("sampling {} on device {}", root.path, d.info.id), [&] {
    // The host's arrays themselves, which a CPU device reads and writes in place: copies of
    // them, fresh pages each call, took a third of a call's time (docs/performance.md).
    const cl::Buffer cell_buffer =
        d.buffer(CL_MEM_READ_ONLY | CL_MEM_USE_HOST_PTR, padded * sizeof(cl_int4),
                 "the points' lattice cells", cells.data());
    const cl::Buffer frac_buffer =
        d.buffer(CL_MEM_READ_ONLY | CL_MEM_USE_HOST_PTR, padded * sizeof(cl_float4),
                 "the points' offsets", fracs.data());
    const cl::Buffer out = d.buffer(CL_MEM_WRITE_ONLY | CL_MEM_USE_HOST_PTR, padded * sizeof(float),
                                    "the values", values.data());
    cl::Kernel kernel(program, gradients != nullptr ? "nf_sample_gradient" : "nf_sample");
    kernel.setArg(0, cell_buffer);
    kernel.setArg(1, frac_buffer);
    kernel.setArg(2, out);
    cl_uint arg = 3;
    cl::Buffer gradient_buffer;
    if (gradients != nullptr) {
      gradient_buffer =
          d.buffer(CL_MEM_WRITE_ONLY | CL_MEM_USE_HOST_PTR, padded * sizeof(cl_float4),
                   "the gradients", gradient_values.data());
      kernel.setArg(arg++, gradient_buffer);
    }
    const cl::Buffer images = imageBuffer(d, root);
    kernel.setArg(arg++, images);
    // Time as frames of a second each.
    kernel.setArg(arg++, static_cast<cl_float>(time));
    kernel.setArg(arg, cl_float{1});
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

}  // namespace

std::vector<float> sampleNoise(const Device& device, const NoiseSpec& spec,
                               Span<const double> coordinates, std::vector<float>* gradients) {
  return samplePoints(device, noiseNode(spec), coordinates, gradients, "--noise", 0.0);
}

std::vector<float> samplePattern(const Device& device, const PatternNode& root,
                                 Span<const double> coordinates, std::vector<float>* gradients,
                                 double time) {
  return samplePoints(device, root, coordinates, gradients, root.path + ".type", time);
}

}  // namespace noisefarm
