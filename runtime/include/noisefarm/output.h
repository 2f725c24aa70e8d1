// SPDX-License-Identifier: Apache-2.0
// Writing frames: OpenEXR through the general interface, 8-bit PNG, MP4 and GIF previews,
// and CSV values, each to a temporary file in the destination folder renamed into place, so a
// crash never leaves a truncated frame under its final name.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "noisefarm/frame_buffer.h"
#include "noisefarm/span.h"

namespace noisefarm {
namespace detail {
class AtomicFile;
}

enum class PixelType { kHalf, kFloat };
enum class Channels { kY, kRgb, kRgba };
enum class Compression { kNone, kZip, kZips, kPiz, kDwaa, kDwab };

// How frames are stored: their pixel type, channels and compression (ZIP's deflate level where
// it deflates), the sequence's frame rate, and the noise axes whose gradient channels (dx, dy,
// ...) follow the colour when the image carries gradients.
// A colour space's primaries and white point as CIE xy, as OpenEXR's chromaticities say them.
struct Chromaticities {
  float red_x, red_y, green_x, green_y, blue_x, blue_y, white_x, white_y;
};
// ITU-R BT.709 (sRGB's) primaries and D65 white: noisefarm's scene-linear colours.
inline constexpr Chromaticities kRec709Chromaticities = {0.6400f, 0.3300f, 0.3000f, 0.6000f,
                                                         0.1500f, 0.0600f, 0.3127f, 0.3290f};

struct ExrFormat {
  PixelType pixel = PixelType::kHalf;
  Channels channels = Channels::kRgba;
  Compression compression = Compression::kZip;
  int zip_level = 4;
  double fps = 24.0;
  int gradient_axes = 0;
  // What the file says its colours are; none where they are not known (a colour space of an
  // OpenColorIO config without an XYZ interchange role).
  std::optional<Chromaticities> chromaticities = kRec709Chromaticities;
};

// What a frame's header says of where it came from: string attributes (noisefarm's job text and
// hash, kJobAttribute and kJobHashAttribute) and its frame number (kFrameAttribute).
struct ExrProvenance {
  std::vector<std::pair<std::string, std::string>> strings;
  std::int64_t frame = 0;
};

// How previews map values to 8-bit codes: `exposure` stops, then values above 1 clipped or,
// with `shoulder`, rolled off smoothly from 0.8 (HDR highlights keep their gradations), then
// the sRGB curve (colours: scene-linear light as a display shows it) or none (data: value 0.5 is
// code 128).
struct PreviewTone {
  double exposure = 0.0;
  bool shoulder = false;
  bool srgb = true;
  // With a `view`, OpenColorIO's instead of the above (after the exposure): values in
  // `colorspace` (empty: the config's scene_linear role) through `display`'s `view`.
  std::string display;
  std::string view;
  std::string colorspace;
};

// What a frame's file could not hold as rendered: values beyond the pixel type's largest
// finite one (65504 for half: a derivative channel of a steep fBm, a background of 1e5), stored
// clamped to it, and NaNs, stored as 0. An EXR never holds inf or NaN.
struct OutOfRange {
  std::uint64_t clamped = 0;
  std::uint64_t not_a_number = 0;
  bool any() const { return clamped + not_a_number > 0; }
};

// Writes `image` in `format` with `provenance` (and the capture date, owner and software) as
// header attributes, under a temporary name renamed into place; returns what it held in range.
// Throws IoError.
OutOfRange writeExr(const std::filesystem::path& path, const FrameBuffer& image,
                    const ExrFormat& format, const ExrProvenance& provenance);

// Reads an EXR file as RGBA (luminance as grey, no alpha as opaque), at most `max_pixels`.
// Throws Error (exit code 3) saying why it cannot.
FrameBuffer readExr(const std::filesystem::path& path, std::int64_t max_pixels = kMaxPixels);

// The version of the OpenEXR library loaded ("3.1.5"), for --version.
std::string openExrVersion();
// The version of the OpenColorIO library loaded ("2.1.2"); empty where the build has none.
std::string openColorIoVersion();

// What a frame's file holds, for --resume: nothing, this frame of this job complete, damage
// (truncated or unreadable), or another job's or frame's pixels.
enum class FrameState { kMissing, kComplete, kDamaged, kForeign };
struct FrameCheck {
  FrameState state = FrameState::kMissing;
  std::string reason;  // why it is not complete, for the log
};

// Checks the EXR at `path` against frame `frame` of the job whose hash is `job_hash` and whose
// frames are width x height: its header's job hash, frame number and size (checked before any
// pixel is allocated: a header can claim any size), and every pixel decoded (a truncated file's
// header alone reads fine).
FrameCheck checkFrame(const std::filesystem::path& path, const std::string& job_hash,
                      std::int64_t frame, int width, int height);

// The 8-bit RGB pixels of `image` composited over black (its colour is premultiplied)
// through `tone`, rows top to bottom: what PNG and video previews show.
std::vector<std::uint8_t> previewRgb(const FrameBuffer& image, const PreviewTone& tone);

// Writes previewRgb(image, tone) as a PNG.
void writePng(const std::filesystem::path& path, const FrameBuffer& image,
              const PreviewTone& tone = {});

// MP4 (H.264) and animated GIF previews of a sequence, encoded by ffmpeg from frames given in
// order, through the PNG preview's tone curve. Each file is written under a temporary name and
// renamed only by finish(), so an interrupted render leaves none. ffmpeg is found on PATH, or
// at $NOISEFARM_FFMPEG.
class VideoPreview {
 public:
  // Starts ffmpeg for frames of width x height at `fps`, writing the MP4 and GIF paths that are
  // not empty. When ffmpeg cannot be started, active() is false and nothing is written.
  VideoPreview(int width, int height, double fps, const std::filesystem::path& mp4,
               const std::filesystem::path& gif, PreviewTone tone);
  ~VideoPreview();  // without finish(): stops ffmpeg and removes its temporary files
  VideoPreview(const VideoPreview&) = delete;
  VideoPreview& operator=(const VideoPreview&) = delete;

  bool active() const { return pid_ > 0; }
  void addFrame(const FrameBuffer& image);
  // Ends the stream, waits for ffmpeg and renames the files into place; returns their paths.
  // Throws IoError with ffmpeg's last message when it failed.
  std::vector<std::filesystem::path> finish();

 private:
  PreviewTone tone_;
  std::vector<std::unique_ptr<detail::AtomicFile>> outputs_;  // ffmpeg writes their temporaries
  std::filesystem::path log_;
  int pid_ = -1;
  int stdin_ = -1;
};

// Writes the values of `image` (rendered with RenderOptions::values) as text: "x,value" lines
// for a one-row frame, else one line of comma-separated values per row. Throws IoError.
void writeCsv(const std::filesystem::path& path, const FrameBuffer& image);

// Throws IoError when `path` holds anything but a regular file (a device, FIFO, socket, folder
// or symbolic link), which no output of noisefarm replaces.
void checkReplaceable(const std::filesystem::path& path);

// Writes `text` to `path` whole or not at all (through a temporary), replacing only a regular
// file; `executable` adds the exec bits the umask allows (a farm script). Throws IoError.
void writeTextFile(const std::filesystem::path& path, std::string_view text,
                   bool executable = false);

// The bytes of the regular file at `path`, at most `max_bytes`: a FIFO, device or folder is
// refused before a byte is read, a larger file refused whole. Throws JobError naming the file.
std::string readTextFile(const std::filesystem::path& path, std::size_t max_bytes);

// Removes what a killed run left of writing `finals`: their temporary files (".<name>.nftmp-*"
// beside each) whose writer is gone (a live one holds a lock on each), so that a second run of
// the same frames never deletes the first's; and only these paths' own, so that other tasks
// writing other frames into the same folder keep theirs. Returns how many were removed.
std::size_t removeStaleTemporaries(Span<const std::filesystem::path> finals);

// Removes the temporary file of every output this process is writing, and of any it starts
// writing from now on: for a process about to end at once (a stop's deadline passed), so that it
// leaves nothing half-written.
void removeLiveTemporaries();

// The names of the EXR header attributes noisefarm adds. The job's text may end in extra
// newlines (for ffmpeg 5.1's reader: exr_writer.cpp).
inline constexpr const char* kJobAttribute = "noisefarm/job";
inline constexpr const char* kJobHashAttribute = "noisefarm/jobHash";
inline constexpr const char* kFrameAttribute = "noisefarm/frame";

}  // namespace noisefarm
