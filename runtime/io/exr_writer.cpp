// SPDX-License-Identifier: Apache-2.0
// OpenEXR output, and frames read back (previews, --resume, analyze). Uncompressed, ZIP and ZIPS
// frames are written through OpenEXRCore's chunk writer, ZIP's chunks deflated by libdeflate
// (1.7-1.8x zlib's speed at OpenEXR's default level, for files no larger: docs/performance.md,
// "EXR encoding through libdeflate"); PIZ and DWA through OpenEXR's general interface, whose
// compressors they are. Either way into an AtomicFile.
#include <ImfArray.h>
#include <ImfChannelList.h>
#include <ImfCompression.h>
#include <ImfFrameBuffer.h>
#include <ImfFramesPerSecond.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfRgbaFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <fmt/format.h>
#include <half.h>
#include <libdeflate.h>
#include <openexr.h>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <utility>

#include "core/atomic_file.h"
#include "core/bounded_read.h"
#include "noisefarm/error.h"
#include "noisefarm/output.h"
#include "noisefarm/version.h"

namespace noisefarm {
namespace {

// "YYYY:MM:DD HH:MM:SS" local time, as capDate requires; SOURCE_DATE_EPOCH, when set, fixes it
// so that rendering the same job twice can give byte-identical files.
std::string captureDate() {
  std::time_t now = std::time(nullptr);
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"); epoch != nullptr) {
    now = static_cast<std::time_t>(std::strtoll(epoch, nullptr, 10));
  }
  std::tm local{};
  localtime_r(&now, &local);
  char text[32];
  std::strftime(text, sizeof text, "%Y:%m:%d %H:%M:%S", &local);
  return text;
}

// The job's text as a frame stores it: with newlines appended so that ffmpeg 5.1 (Debian 12's)
// reads the file. Its EXR reader takes at most 255 bytes of an attribute it does not know, then
// parses the rest of the text as further attributes of 771 bytes each (a 255-byte name, a
// 255-byte type, a size and 255 bytes of value, as no NUL comes); a rest that is a multiple of
// 771 lands it exactly on the next attribute. Without this, one job in five or six was unreadable
// to it, by the length of its text alone.
std::string storedJobText(const std::string& canonical) {
  constexpr std::size_t kRead = 255, kRound = 771;
  std::string text = canonical;
  if (text.size() > kRead) text.append((kRound - (text.size() - kRead) % kRound) % kRound, '\n');
  return text;
}

// What a frame's header says besides its pixels' layout, whichever library writes it.
struct FrameAttributes {
  Imf::Rational fps;
  std::vector<std::pair<std::string, std::string>> strings;
  std::int64_t frame = 0;

  FrameAttributes(const ExrFormat& format, const ExrProvenance& provenance)
      : fps(Imf::guessExactFps(format.fps)), frame(provenance.frame) {
    strings.emplace_back("capDate", captureDate());
    if (const char* user = std::getenv("USER"); user != nullptr) {
      strings.emplace_back("owner", user);
    }
    strings.emplace_back("software", fmt::format("noisefarm {}", kVersion));
    for (const auto& [name, value] : provenance.strings) {
      strings.emplace_back(name, name == kJobAttribute ? storedJobText(value) : value);
    }
  }
};

// The file's channels: the colour channels the format asks for (luminance with Rec. 709
// weights), then, when the image carries gradients, dx, dy, ... for each noise axis.
std::vector<std::string> channelNames(const ExrFormat& format, const FrameBuffer& image) {
  const Channels channels = format.channels;
  const int gradient_axes = image.gradients.empty() ? 0 : format.gradient_axes;
  std::vector<std::string> names = channels == Channels::kY ? std::vector<std::string>{"Y"}
                                   : channels == Channels::kRgb
                                       ? std::vector<std::string>{"R", "G", "B"}
                                       : std::vector<std::string>{"R", "G", "B", "A"};
  static constexpr const char* kGradients[] = {"dx", "dy", "dz", "dw"};
  for (int axis = 0; axis < gradient_axes; ++axis) names.emplace_back(kGradients[axis]);
  return names;
}

// Floats to halves, rounded to nearest even as half(float) rounds them: by the F16C
// instructions where the CPU has them (10x the bit arithmetic that Imath's half(float) compiles
// to for baseline x86-64, the cost of a fifth of a ZIP frame's encoding otherwise). The check
// asks for AVX2, which implies F16C, since GCC and Clang both know that name and check that the
// OS saves AVX state.
#if defined(__x86_64__)
__attribute__((target("f16c"))) void toHalfF16c(const float* in, half* out, std::size_t count) {
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    const __m128i halves = _mm256_cvtps_ph(_mm256_loadu_ps(in + i), _MM_FROUND_TO_NEAREST_INT);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), halves);
  }
  for (; i < count; ++i) out[i] = half(in[i]);
}
#endif

void toHalf(const float* in, half* out, std::size_t count) {
#if defined(__x86_64__)
  static const bool f16c = __builtin_cpu_supports("avx2");
  if (f16c) return toHalfF16c(in, out, count);
#endif
  for (std::size_t i = 0; i < count; ++i) out[i] = half(in[i]);
}

// Holds `row` in what pixel type `T` can store: NaN written as 0, values beyond the largest
// finite one (65504 for half) clamped to it, both counted.
template <class T>
void holdInPixelType(float* row, int width, OutOfRange& out_of_range) {
  constexpr float kLargest = std::is_same_v<T, half> ? 65504.0f : std::numeric_limits<float>::max();
  for (int x = 0; x < width; ++x) {
    const float value = row[x];
    if (std::isnan(value)) {
      row[x] = 0.0f;
      ++out_of_range.not_a_number;
    } else if (std::fabs(value) > kLargest) {
      row[x] = std::copysign(kLargest, value);
      ++out_of_range.clamped;
    }
  }
}

// Row `y` of channel `channel` (an index into channelNames) in the file's pixel type `T`, held
// in it; `floats` holds a row for half output.
template <class T>
void channelRow(const FrameBuffer& image, Channels channels, int channel, int y, T* out,
                std::vector<float>& floats, OutOfRange& out_of_range) {
  float* row = nullptr;
  if constexpr (std::is_same_v<T, half>) {
    floats.resize(static_cast<std::size_t>(image.width));
    row = floats.data();
  } else {
    row = out;
  }
  const int colours = channels == Channels::kY ? 1 : channels == Channels::kRgb ? 3 : 4;
  if (channel >= colours) {
    for (int x = 0; x < image.width; ++x) row[x] = image.gradient(x, y)[channel - colours];
  } else if (channels == Channels::kY) {
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.pixel(x, y);
      row[x] = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
    }
  } else {
    for (int x = 0; x < image.width; ++x) row[x] = image.pixel(x, y)[channel];
  }
  holdInPixelType<T>(row, image.width, out_of_range);
  if constexpr (std::is_same_v<T, half>) toHalf(row, out, floats.size());
}

// ---- PIZ and DWA: OpenEXR's general interface ----

class AtomicStream final : public Imf::OStream {
 public:
  explicit AtomicStream(detail::AtomicFile& file)
      : Imf::OStream(file.finalPath().c_str()), file_(file) {}
  void write(const char c[], int n) override { file_.write(c, static_cast<std::size_t>(n)); }
  std::uint64_t tellp() override { return file_.position(); }
  void seekp(std::uint64_t position) override { file_.seek(position); }

 private:
  detail::AtomicFile& file_;
};

// OpenEXR's OutputFile converts no pixel types: the planes are converted here.
template <class T>
void writeWithImf(detail::AtomicFile& file, const FrameAttributes& attributes,
                  const FrameBuffer& image, const ExrFormat& format, Imf::Compression compression,
                  OutOfRange& out_of_range) {
  constexpr Imf::PixelType type = std::is_same_v<T, half> ? Imf::HALF : Imf::FLOAT;
  Imf::Header header(image.width, image.height);
  header.compression() = compression;
  header.zipCompressionLevel() = format.zip_level;  // DWA deflates its lossless part
  Imf::addFramesPerSecond(header, attributes.fps);
  if (const std::optional<Chromaticities>& c = format.chromaticities) {
    Imf::addChromaticities(header,
                           Imf::Chromaticities({c->red_x, c->red_y}, {c->green_x, c->green_y},
                                               {c->blue_x, c->blue_y}, {c->white_x, c->white_y}));
  }
  for (const auto& [name, value] : attributes.strings) {
    header.insert(name, Imf::StringAttribute(value));
  }
  header.insert(kFrameAttribute, Imf::IntAttribute(static_cast<int>(attributes.frame)));

  const std::vector<std::string> names = channelNames(format, image);
  const auto plane = static_cast<std::size_t>(image.width) * image.height;
  std::vector<T> data(plane * names.size());
  std::vector<float> floats;
  Imf::FrameBuffer frame_buffer;
  for (std::size_t c = 0; c < names.size(); ++c) {
    T* origin = data.data() + c * plane;
    for (int y = 0; y < image.height; ++y) {
      channelRow(image, format.channels, static_cast<int>(c), y,
                 origin + static_cast<std::size_t>(y) * image.width, floats, out_of_range);
    }
    header.channels().insert(names[c], Imf::Channel(type));
    frame_buffer.insert(names[c], Imf::Slice(type, reinterpret_cast<char*>(origin), sizeof(T),
                                             sizeof(T) * image.width));
  }
  AtomicStream stream(file);
  Imf::OutputFile output(stream, header);
  output.setFrameBuffer(frame_buffer);
  output.writePixels(image.height);
}

// ---- Uncompressed, ZIP and ZIPS: OpenEXRCore, chunks packed and deflated here ----

// An OpenEXRCore write context on an AtomicFile. OpenEXRCore is C: errors come back as codes
// with their message given to the context's handler, and the file's exceptions must not unwind
// through it, so they wait here until the call returns.
class CoreFile {
 public:
  explicit CoreFile(detail::AtomicFile& file) : file_(file) {
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.user_data = this;
    init.write_fn = &CoreFile::write;
    init.error_handler_fn = &CoreFile::error;
    check(exr_start_write(&context_, file.finalPath().c_str(), EXR_WRITE_FILE_DIRECTLY, &init),
          "starting the file");
  }
  ~CoreFile() {
    if (context_ != nullptr) exr_finish(&context_);
  }
  CoreFile(const CoreFile&) = delete;
  CoreFile& operator=(const CoreFile&) = delete;

  exr_context_t context() const { return context_; }

  // Writes the offset table and closes the context. Throws IoError.
  void finish() { check(exr_finish(&context_), "finishing the file"); }

  // Throws the file's own error, or one saying what failed with OpenEXRCore's message.
  void check(exr_result_t result, std::string_view what) {
    if (result == EXR_ERR_SUCCESS) return;
    if (stream_error_) std::rethrow_exception(std::exchange(stream_error_, nullptr));
    throw IoError(file_.finalPath().string(),
                  fmt::format("OpenEXR failed {}: {}", what,
                              message_.empty() ? exr_get_default_error_message(result) : message_));
  }

 private:
  static std::int64_t write(exr_const_context_t, void* self, const void* buffer, std::uint64_t size,
                            std::uint64_t offset, exr_stream_error_func_ptr_t) {
    auto& core = *static_cast<CoreFile*>(self);
    try {
      if (core.file_.position() != offset) core.file_.seek(offset);
      core.file_.write(buffer, size);
      return static_cast<std::int64_t>(size);
    } catch (...) {
      core.stream_error_ = std::current_exception();
      return -1;
    }
  }
  static void error(exr_const_context_t context, exr_result_t, const char* message) {
    void* self = nullptr;  // none yet when the context itself could not be made
    if (exr_get_user_data(context, &self) == EXR_ERR_SUCCESS && self != nullptr) {
      static_cast<CoreFile*>(self)->message_ = message;
    }
  }

  detail::AtomicFile& file_;
  exr_context_t context_ = nullptr;
  std::exception_ptr stream_error_;
  std::string message_;
};

// OpenEXR's ZIP chunk: the bytes split into the even-indexed then the odd-indexed ones, each
// replaced by its difference from the one before plus 128, deflated as a zlib stream. A chunk
// that would not shrink is stored as it is: readers tell the two apart by its size.
class ZipChunkEncoder {
 public:
  explicit ZipChunkEncoder(int level)
      : compressor_(libdeflate_alloc_compressor(level), &libdeflate_free_compressor) {
    if (compressor_ == nullptr) throw std::bad_alloc();
  }

  std::span<const std::uint8_t> encode(std::span<const std::uint8_t> packed) {
    const std::size_t size = packed.size();
    if (size == 0) return packed;
    predicted_.resize(size);
    // In one pass from the packed bytes, no iteration depending on another: -O3 vectorises it.
    const std::uint8_t* in = packed.data();
    std::uint8_t* out = predicted_.data();
    const std::size_t evens = (size + 1) / 2;
    out[0] = in[0];
    for (std::size_t i = 1; i < evens; ++i) {
      out[i] = static_cast<std::uint8_t>(in[2 * i] - in[2 * i - 2] + 128);
    }
    if (size > 1) out[evens] = static_cast<std::uint8_t>(in[1] - in[2 * evens - 2] + 128);
    for (std::size_t i = 1; i < size / 2; ++i) {
      out[evens + i] = static_cast<std::uint8_t>(in[2 * i + 1] - in[2 * i - 1] + 128);
    }
    compressed_.resize(libdeflate_zlib_compress_bound(compressor_.get(), size));
    const std::size_t compressed = libdeflate_zlib_compress(
        compressor_.get(), predicted_.data(), size, compressed_.data(), compressed_.size());
    if (compressed == 0 || compressed >= size) return packed;
    return {compressed_.data(), compressed};
  }

 private:
  std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)> compressor_;
  std::vector<std::uint8_t> predicted_;
  std::vector<std::uint8_t> compressed_;
};

template <class T>
void writeWithCore(detail::AtomicFile& file, const FrameAttributes& attributes,
                   const FrameBuffer& image, const ExrFormat& format, exr_compression_t compression,
                   OutOfRange& out_of_range) {
  constexpr exr_pixel_type_t type = std::is_same_v<T, half> ? EXR_PIXEL_HALF : EXR_PIXEL_FLOAT;
  // A chunk holds its lines' channels one after another, each little-endian, as OpenEXR stores
  // them on disk; these are this machine's own bytes.
  static_assert(std::endian::native == std::endian::little);
  CoreFile core(file);
  exr_context_t context = core.context();
  int part = 0;
  core.check(exr_add_part(context, nullptr, EXR_STORAGE_SCANLINE, &part), "adding the image");
  const std::vector<std::string> names = channelNames(format, image);
  exr_attr_box2i_t window{};
  window.max.x = image.width - 1;
  window.max.y = image.height - 1;
  const exr_attr_rational_t fps{attributes.fps.n, attributes.fps.d};
  const exr_attr_v2f_t window_center{};
  // Attributes go in sorted by name, as OpenEXR's C++ library writes them. Fragile readers
  // depend on it: ffmpeg 5.1 reads at most 255 bytes of an attribute it does not know, so after
  // the job's text it finds its place again only among the short attributes that follow.
  std::vector<std::pair<std::string, std::function<exr_result_t()>>> setters = {
      {"channels",
       [&] {
         for (const std::string& name : names) {
           const exr_result_t result = exr_add_channel(context, part, name.c_str(), type,
                                                       EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1);
           if (result != EXR_ERR_SUCCESS) return result;
         }
         return exr_result_t{EXR_ERR_SUCCESS};
       }},
      {"chromaticities",
       [&] {
         if (!format.chromaticities) return exr_result_t{EXR_ERR_SUCCESS};
         const Chromaticities& c = *format.chromaticities;
         const exr_attr_chromaticities_t said = {c.red_x,  c.red_y,  c.green_x, c.green_y,
                                                 c.blue_x, c.blue_y, c.white_x, c.white_y};
         return exr_attr_set_chromaticities(context, part, "chromaticities", &said);
       }},
      {"compression", [&] { return exr_set_compression(context, part, compression); }},
      {"dataWindow", [&] { return exr_set_data_window(context, part, &window); }},
      {"displayWindow", [&] { return exr_set_display_window(context, part, &window); }},
      {"framesPerSecond",
       [&] { return exr_attr_set_rational(context, part, "framesPerSecond", &fps); }},
      {"lineOrder", [&] { return exr_set_lineorder(context, part, EXR_LINEORDER_INCREASING_Y); }},
      {"pixelAspectRatio", [&] { return exr_set_pixel_aspect_ratio(context, part, 1.0f); }},
      {"screenWindowCenter",
       [&] { return exr_set_screen_window_center(context, part, &window_center); }},
      {"screenWindowWidth", [&] { return exr_set_screen_window_width(context, part, 1.0f); }},
      {kFrameAttribute,
       [&] {
         return exr_attr_set_int(context, part, kFrameAttribute,
                                 static_cast<int>(attributes.frame));
       }},
  };
  for (const auto& attribute : attributes.strings) {
    setters.emplace_back(attribute.first, [&] {
      return exr_attr_set_string(context, part, attribute.first.c_str(), attribute.second.c_str());
    });
  }
  std::sort(setters.begin(), setters.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [name, set] : setters) {
    core.check(set(), fmt::format("setting '{}'", name));
  }
  core.check(exr_write_header(context), "writing the header");

  // The file lists its channels sorted by name, and a chunk's lines hold them in that order.
  const exr_attr_chlist_t* listed = nullptr;
  core.check(exr_get_channels(context, part, &listed), "listing the channels");
  std::vector<int> order;
  for (int i = 0; i < listed->num_channels; ++i) {
    const auto found = std::find(names.begin(), names.end(), listed->entries[i].name.str);
    order.push_back(static_cast<int>(found - names.begin()));
  }
  std::int32_t lines_per_chunk = 1;
  core.check(exr_get_scanlines_per_chunk(context, part, &lines_per_chunk), "sizing the chunks");

  std::optional<ZipChunkEncoder> zip;
  if (compression != EXR_COMPRESSION_NONE) zip.emplace(format.zip_level);
  const auto width = static_cast<std::size_t>(image.width);
  std::vector<T> packed;
  std::vector<float> floats;
  for (int first = 0; first < image.height; first += lines_per_chunk) {
    const int last = std::min(image.height, first + lines_per_chunk);
    packed.resize(width * names.size() * static_cast<std::size_t>(last - first));
    T* out = packed.data();
    for (int y = first; y < last; ++y) {
      for (const int channel : order) {
        channelRow(image, format.channels, channel, y, out, floats, out_of_range);
        out += width;
      }
    }
    const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(packed.data()),
                                              packed.size() * sizeof(T));
    const std::span<const std::uint8_t> chunk = zip ? zip->encode(bytes) : bytes;
    core.check(exr_write_scanline_chunk(context, part, first, chunk.data(), chunk.size()),
               "writing pixels");
  }
  core.finish();
}

// Writes the frame through the library that has its compression.
template <class T>
void writeFrame(detail::AtomicFile& file, const FrameAttributes& attributes,
                const FrameBuffer& image, const ExrFormat& format, OutOfRange& out_of_range) {
  switch (format.compression) {
    case Compression::kNone:
      return writeWithCore<T>(file, attributes, image, format, EXR_COMPRESSION_NONE, out_of_range);
    case Compression::kZip:
      return writeWithCore<T>(file, attributes, image, format, EXR_COMPRESSION_ZIP, out_of_range);
    case Compression::kZips:
      return writeWithCore<T>(file, attributes, image, format, EXR_COMPRESSION_ZIPS, out_of_range);
    case Compression::kPiz:
      return writeWithImf<T>(file, attributes, image, format, Imf::PIZ_COMPRESSION, out_of_range);
    case Compression::kDwaa:
      return writeWithImf<T>(file, attributes, image, format, Imf::DWAA_COMPRESSION, out_of_range);
    case Compression::kDwab:
      return writeWithImf<T>(file, attributes, image, format, Imf::DWAB_COMPRESSION, out_of_range);
  }
}

// ---- Reading frames back ----

// A frame OpenEXR reads only once it is known to be a regular file (RegularFile): a FIFO at a
// frame's name would otherwise hold the reader for ever.
class RegularFileStream final : public Imf::IStream {
 public:
  explicit RegularFileStream(const std::filesystem::path& path)
      : Imf::IStream(path.c_str()), file_(path) {
    if (!file_.ok()) throw std::runtime_error(file_.problem());
  }

  bool read(char c[], int n) override {
    const auto wanted = static_cast<std::size_t>(n);
    std::size_t done = 0;
    while (done < wanted) {
      const ssize_t got =
          ::pread(file_.fd(), c + done, wanted - done, static_cast<off_t>(position_ + done));
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) {
        throw std::runtime_error(
            fmt::format("early end of file: read {} of {} bytes", done, wanted));
      }
      done += static_cast<std::size_t>(got);
    }
    position_ += wanted;
    return position_ < file_.size();
  }
  std::uint64_t tellg() override { return position_; }
  void seekg(std::uint64_t position) override { position_ = position; }

 private:
  detail::RegularFile file_;
  std::uint64_t position_ = 0;
};

}  // namespace

OutOfRange writeExr(const std::filesystem::path& path, const FrameBuffer& image,
                    const ExrFormat& format, const ExrProvenance& provenance) {
  try {
    const FrameAttributes attributes(format, provenance);
    detail::AtomicFile file(path);
    OutOfRange out_of_range;
    if (format.pixel == PixelType::kHalf) {
      writeFrame<half>(file, attributes, image, format, out_of_range);
    } else {
      writeFrame<float>(file, attributes, image, format, out_of_range);
    }
    file.commit();
    return out_of_range;
  } catch (const IoError&) {
    throw;
  } catch (const std::exception& error) {
    // OpenEXR rewraps our stream's IoError in its own exception: keep the message, and the
    // meaning, that the output could not be written.
    throw IoError(path.string(), error.what());
  }
}

FrameCheck checkFrame(const std::filesystem::path& path, const std::string& job_hash,
                      std::int64_t frame, int width, int height) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::symlink_status(path, error);
  if (!std::filesystem::exists(status)) return {FrameState::kMissing, "missing"};
  // Opened, a FIFO would wait for a writer for ever; a link could lead anywhere.
  if (!std::filesystem::is_regular_file(status)) {
    return {FrameState::kDamaged, "not a regular file"};
  }
  try {
    RegularFileStream stream(path);
    Imf::InputFile input(stream);
    const Imf::Header& header = input.header();
    const auto* hash = header.findTypedAttribute<Imf::StringAttribute>(kJobHashAttribute);
    const auto* number = header.findTypedAttribute<Imf::IntAttribute>(kFrameAttribute);
    if (hash == nullptr || number == nullptr) {
      return {FrameState::kForeign, "not written by noisefarm (no job hash)"};
    }
    if (hash->value() != job_hash) {
      return {FrameState::kForeign,
              fmt::format("another job's (hash {}, this job's {})", hash->value(), job_hash)};
    }
    if (number->value() != frame) {
      return {FrameState::kForeign, fmt::format("frame {}'s pixels", number->value())};
    }
    const Imath::Box2i window = header.dataWindow();
    const std::int64_t columns = std::int64_t{window.max.x} - window.min.x + 1;
    const std::int64_t rows = std::int64_t{window.max.y} - window.min.y + 1;
    if (columns != width || rows != height) {
      return {FrameState::kDamaged,
              fmt::format("{}x{}, not the job's {}x{}", columns, rows, width, height)};
    }
    // noisefarm writes at most 9 (RGBA or a value, a gradient's 4): more is not its frame,
    // and each would take a frame's memory to decode.
    std::size_t channels = 0;
    for (auto channel = header.channels().begin(); channel != header.channels().end(); ++channel)
      ++channels;
    if (channels > 9) return {FrameState::kForeign, fmt::format("{} channels", channels)};
    if (!input.isComplete()) return {FrameState::kDamaged, "truncated (pixels missing)"};
    // Decode every pixel: a file can hold all its chunks and still be corrupt.
    const auto plane_width = static_cast<std::size_t>(width);
    const auto plane_height = static_cast<std::size_t>(height);
    Imf::FrameBuffer frame_buffer;
    std::vector<std::vector<char>> planes;
    for (auto channel = header.channels().begin(); channel != header.channels().end(); ++channel) {
      const std::size_t size = channel.channel().type == Imf::PixelType::HALF ? 2 : 4;
      char* plane = planes.emplace_back(size * plane_width * plane_height).data();
      char* origin = plane - (static_cast<std::ptrdiff_t>(window.min.x) +
                              static_cast<std::ptrdiff_t>(window.min.y) *
                                  static_cast<std::ptrdiff_t>(plane_width)) *
                                 static_cast<std::ptrdiff_t>(size);
      frame_buffer.insert(channel.name(),
                          Imf::Slice(channel.channel().type, origin, size, size * plane_width));
    }
    input.setFrameBuffer(frame_buffer);
    input.readPixels(window.min.y, window.max.y);
    return {FrameState::kComplete, ""};
  } catch (const std::exception& failure) {
    return {FrameState::kDamaged, fmt::format("unreadable ({})", failure.what())};
  }
}

std::string openExrVersion() {
  int major = 0;
  int minor = 0;
  int patch = 0;
  const char* extra = nullptr;
  exr_get_library_version(&major, &minor, &patch, &extra);
  return fmt::format("{}.{}.{}{}", major, minor, patch, extra != nullptr ? extra : "");
}

FrameBuffer readExr(const std::filesystem::path& path, std::int64_t max_pixels) {
  try {
    RegularFileStream stream(path);
    Imf::RgbaInputFile input(stream);
    const Imath::Box2i window = input.dataWindow();
    const std::int64_t width = std::int64_t{window.max.x} - window.min.x + 1;
    const std::int64_t height = std::int64_t{window.max.y} - window.min.y + 1;
    if (width * height > max_pixels) {
      throw Error(fmt::format("'{}' is {} x {}: more than the {} pixels an image may have",
                              path.string(), width, height, max_pixels),
                  ExitCode::kOutputFailure);
    }
    FrameBuffer image;
    image.width = static_cast<int>(width);
    image.height = static_cast<int>(height);
    image.pitch = image.width;
    Imf::Array2D<Imf::Rgba> pixels(height, width);
    input.setFrameBuffer(&pixels[0][0] - window.min.x - window.min.y * width, 1,
                         static_cast<std::size_t>(width));
    input.readPixels(window.min.y, window.max.y);
    image.rgba.resize(static_cast<std::size_t>(width * height) * 4);
    float* out = image.rgba.data();
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x, out += 4) {
        const Imf::Rgba& p = pixels[y][x];
        out[0] = p.r, out[1] = p.g, out[2] = p.b, out[3] = p.a;
      }
    }
    return image;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& error) {
    throw Error(fmt::format("cannot read '{}' as OpenEXR: {}", path.string(), error.what()),
                ExitCode::kOutputFailure);
  }
}

}  // namespace noisefarm
