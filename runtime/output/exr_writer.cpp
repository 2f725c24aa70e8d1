// OpenEXR output through the general interface (Header + ChannelList + FrameBuffer), streamed
// into an AtomicFile, and frames read back (for the video previews).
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
#include <half.h>

#include <fmt/format.h>
#include <cstdlib>
#include <ctime>

#include "noisefarm/error.h"
#include "noisefarm/output.h"
#include "noisefarm/version.h"
#include "output/atomic_file.h"

namespace noisefarm {
namespace {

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

Imf::Compression exrCompression(Compression compression) {
  switch (compression) {
    case Compression::kNone:
      return Imf::NO_COMPRESSION;
    case Compression::kZip:
      return Imf::ZIP_COMPRESSION;
    case Compression::kZips:
      return Imf::ZIPS_COMPRESSION;
    case Compression::kPiz:
      return Imf::PIZ_COMPRESSION;
    case Compression::kDwaa:
      return Imf::DWAA_COMPRESSION;
    case Compression::kDwab:
      return Imf::DWAB_COMPRESSION;
  }
  return Imf::ZIP_COMPRESSION;
}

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

// The file's channels: the colour channels the job asks for (luminance with Rec. 709 weights),
// then, when the image carries gradients, dx, dy, ... for each noise axis.
std::vector<std::string> channelNames(Channels channels, int gradient_axes) {
  std::vector<std::string> names = channels == Channels::kY ? std::vector<std::string>{"Y"}
                                   : channels == Channels::kRgb
                                       ? std::vector<std::string>{"R", "G", "B"}
                                       : std::vector<std::string>{"R", "G", "B", "A"};
  static constexpr const char* kGradients[] = {"dx", "dy", "dz", "dw"};
  for (int axis = 0; axis < gradient_axes; ++axis) names.emplace_back(kGradients[axis]);
  return names;
}

// The channels interleaved in the file's pixel type: OpenEXR's OutputFile converts no pixel
// types, so half output is converted here.
template <class T>
std::vector<T> interleave(const Image& image, Channels channels, int gradient_axes) {
  const int colours = channels == Channels::kY ? 1 : channels == Channels::kRgb ? 3 : 4;
  std::vector<T> data(static_cast<std::size_t>(image.width) * image.height *
                      (colours + gradient_axes));
  T* out = data.data();
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.pixel(x, y);
      if (channels == Channels::kY) {
        *out++ = T(0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]);
      } else {
        for (int c = 0; c < colours; ++c) *out++ = T(p[c]);
      }
      for (int axis = 0; axis < gradient_axes; ++axis) *out++ = T(image.gradient(x, y)[axis]);
    }
  }
  return data;
}

template <class T>
void writeChannels(detail::AtomicFile& file, Imf::Header header, const Image& image,
                   Channels channels, int gradient_axes, Imf::PixelType type) {
  const std::vector<std::string> names = channelNames(channels, gradient_axes);
  std::vector<T> data = interleave<T>(image, channels, gradient_axes);
  const std::size_t x_stride = sizeof(T) * names.size();
  const std::size_t y_stride = x_stride * image.width;
  Imf::FrameBuffer frame_buffer;
  for (std::size_t c = 0; c < names.size(); ++c) {
    header.channels().insert(names[c], Imf::Channel(type));
    frame_buffer.insert(
        names[c], Imf::Slice(type, reinterpret_cast<char*>(data.data() + c), x_stride, y_stride));
  }
  AtomicStream stream(file);
  Imf::OutputFile output(stream, header);
  output.setFrameBuffer(frame_buffer);
  output.writePixels(image.height);
}

}  // namespace

void writeExr(const std::filesystem::path& path, const Image& image, const Job& job,
              std::int64_t frame) {
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = exrCompression(job.output.compression);
    header.zipCompressionLevel() = job.output.zip_level;
    Imf::addFramesPerSecond(header, Imf::guessExactFps(job.output.fps));
    Imf::addCapDate(header, captureDate());
    if (const char* user = std::getenv("USER"); user != nullptr) Imf::addOwner(header, user);
    header.insert("software", Imf::StringAttribute(fmt::format("noisefarm {}", kVersion)));
    header.insert(kJobAttribute, Imf::StringAttribute(job.canonical));
    header.insert(kJobHashAttribute, Imf::StringAttribute(job.hash));
    header.insert(kFrameAttribute, Imf::IntAttribute(static_cast<int>(frame)));

    detail::AtomicFile file(path);
    const int gradient_axes = image.gradients.empty() ? 0 : job.pattern.root.dimensions();
    if (job.output.pixel == PixelType::kHalf) {
      writeChannels<half>(file, header, image, job.output.channels, gradient_axes,
                          Imf::PixelType::HALF);
    } else {
      writeChannels<float>(file, header, image, job.output.channels, gradient_axes,
                           Imf::PixelType::FLOAT);
    }
    file.commit();
  } catch (const IoError&) {
    throw;
  } catch (const std::exception& error) {
    // OpenEXR rewraps our stream's IoError in its own exception: keep the message, and the
    // meaning, that the output could not be written.
    throw IoError(path.string(), error.what());
  }
}

FrameCheck checkFrame(const std::filesystem::path& path, const Job& job, std::int64_t frame) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return {FrameState::kMissing, "missing"};
  try {
    Imf::InputFile input(path.c_str());
    const Imf::Header& header = input.header();
    const auto* hash = header.findTypedAttribute<Imf::StringAttribute>(kJobHashAttribute);
    const auto* number = header.findTypedAttribute<Imf::IntAttribute>(kFrameAttribute);
    if (hash == nullptr || number == nullptr) {
      return {FrameState::kForeign, "not written by noisefarm (no job hash)"};
    }
    if (hash->value() != job.hash) {
      return {FrameState::kForeign,
              fmt::format("another job's (hash {}, this job's {})", hash->value(), job.hash)};
    }
    if (number->value() != frame) {
      return {FrameState::kForeign, fmt::format("frame {}'s pixels", number->value())};
    }
    if (!input.isComplete()) return {FrameState::kDamaged, "truncated (pixels missing)"};
    // Decode every pixel: a file can hold all its chunks and still be corrupt.
    const Imath::Box2i window = header.dataWindow();
    const auto width = static_cast<std::size_t>(std::int64_t{window.max.x} - window.min.x + 1);
    const auto height = static_cast<std::size_t>(std::int64_t{window.max.y} - window.min.y + 1);
    Imf::FrameBuffer frame_buffer;
    std::vector<std::vector<char>> planes;
    for (auto channel = header.channels().begin(); channel != header.channels().end(); ++channel) {
      const std::size_t size = channel.channel().type == Imf::PixelType::HALF ? 2 : 4;
      char* plane = planes.emplace_back(size * width * height).data();
      char* origin =
          plane - (static_cast<std::ptrdiff_t>(window.min.x) +
                   static_cast<std::ptrdiff_t>(window.min.y) * static_cast<std::ptrdiff_t>(width)) *
                      static_cast<std::ptrdiff_t>(size);
      frame_buffer.insert(channel.name(),
                          Imf::Slice(channel.channel().type, origin, size, size * width));
    }
    input.setFrameBuffer(frame_buffer);
    input.readPixels(window.min.y, window.max.y);
    return {FrameState::kComplete, ""};
  } catch (const std::exception& failure) {
    return {FrameState::kDamaged, fmt::format("unreadable ({})", failure.what())};
  }
}

Image readExr(const std::filesystem::path& path, std::int64_t max_pixels) {
  try {
    Imf::RgbaInputFile input(path.c_str());
    const Imath::Box2i window = input.dataWindow();
    const std::int64_t width = std::int64_t{window.max.x} - window.min.x + 1;
    const std::int64_t height = std::int64_t{window.max.y} - window.min.y + 1;
    if (width * height > max_pixels) {
      throw Error(fmt::format("'{}' is {} x {}: more than the {} pixels an image may have",
                              path.string(), width, height, max_pixels),
                  ExitCode::kOutputFailure);
    }
    Image image;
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
