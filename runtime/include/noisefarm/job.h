// SPDX-License-Identifier: Apache-2.0
// A render job: parsed from TOML, overridden with `--set key=value`, validated completely before
// any device work or file creation, and reduced to a canonical text whose hash names the job.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "noisefarm/frame_set.h"
#include "noisefarm/output.h"
#include "noisefarm/pattern.h"
#include "noisefarm/ramp.h"
#include "noisefarm/schema.h"
#include "noisefarm/span.h"

namespace noisefarm {

// The limits a job is validated against, where a user may raise them.
struct JobLimits {
  std::int64_t max_pixels = kMaxPixels;  // per frame, and per input image
};

struct OutputSettings {
  std::string path;        // "out/noise.####.exr": #### or %04d is the frame number
  std::string path_where;  // where path was written ("job.toml:4", "--set"), for its errors
  int width = 0;
  int height = 0;
  FrameSet frames;
  double fps = 24.0;
  PixelType pixel = PixelType::kHalf;
  Channels channels = Channels::kRgba;
  Compression compression = Compression::kZip;
  int zip_level = 4;         // zlib's, 1..9, where the compression deflates
  bool derivatives = false;  // also write the noise-space gradient as channels dx, dy, ...
  // The OpenColorIO colour space ($OCIO's config) the colours are written in; empty: the
  // scene-linear Rec. 709 they are rendered in.
  std::string colorspace;

  std::int64_t pixels() const { return std::int64_t{width} * height; }
  // The file of frame `frame`: the placeholder replaced by the zero-padded number.
  std::filesystem::path framePath(std::int64_t frame) const;
  // A file about the whole sequence: the path without its placeholder and with `extension`
  // (out/fire.####.exr: out/fire.mp4).
  std::filesystem::path sequencePath(const std::string& extension) const;
  // The hidden file beside the frames whose locks claim them for the run rendering them
  // (out/fire.####.exr: out/.fire.nflock); removed by the last run to end.
  std::filesystem::path lockPath() const;
};

struct PreviewSettings {
  bool png = true;  // a PNG of the first frame beside the sequence
  bool mp4 = true;  // videos of a sequence, where ffmpeg is installed
  bool gif = true;
  PreviewTone tone;
};

struct PatternSettings {
  PatternNode root;                  // the pattern tree: noises and fractals of them
  double frequency = 4.0;            // lattice cells across the frame's width
  std::array<double, 4> offset{};    // noise-space position of the frame's centre at time 0
  std::array<double, 4> velocity{};  // noise-space units per second
  int loop = 0;                      // frames the motion repeats after; 0: none (fire: its own)
  Ramp ramp;                         // how the display range is coloured

  // Noise-space units a pixel of `output` spans: what auto octaves follow.
  double footprint(const OutputSettings& output) const { return frequency / output.width; }
};

struct Job {
  std::string source;  // the job file's path, or "<built-in default>"
  OutputSettings output;
  PatternSettings pattern;
  PreviewSettings preview;
  std::string canonical;  // every key with its resolved value, as TOML
  std::string hash;       // 16 hex digits of FNV-1a 64 over `canonical`
};

// The tables and keys a job file accepts; `pattern` grows by the keys of its `type`.
std::vector<TableSpec> jobSchema();

// Every job key, section by section: a table's keys, or those of one pattern type (`table`
// "pattern" for all of them), as `noisefarm schema`, the completion script and Python's
// schema() list them.
struct SchemaSection {
  std::string table;
  std::string title;
  std::vector<KeySpec> keys;
};
std::vector<SchemaSection> schemaSections();

// The TOML text of the built-in default job (looping fire).
std::string_view defaultJobText();

// What a job without a file starts from, before `overrides`: the built-in default job, unless
// they set pattern.type, whose job then starts from the schema's defaults alone (nothing of the
// fire's: seed 0, one frame, no motion), as a job file naming only that type would.
std::string_view defaultJobFor(Span<const std::string> overrides);

// Parses, overrides (each "table.key=value", the value a TOML literal or a bare string) and
// validates, reading the pattern's input images (their paths relative to `folder`). Throws
// JobError naming the key, the allowed values and, where known, file:line.
Job parseJob(std::string_view toml_text, const std::string& source_name,
             Span<const std::string> overrides = {}, const std::filesystem::path& folder = {},
             const JobLimits& limits = {});
Job loadJob(const std::filesystem::path& file, Span<const std::string> overrides = {},
            const JobLimits& limits = {});

// Checks that the output folder exists or can be created, and is writable; creates nothing.
void checkOutputLocation(const Job& job);

// Writes `image` as frame `frame` of `job`: its pixel type, channels, compression, frame rate,
// and the job's canonical text and hash as header attributes (io's writeExr); returns what it
// held in range. Throws IoError.
OutOfRange writeExr(const std::filesystem::path& path, const FrameBuffer& image, const Job& job,
                    std::int64_t frame);

// io's checkFrame for frame `frame` of `job`.
FrameCheck checkFrame(const std::filesystem::path& path, const Job& job, std::int64_t frame);

}  // namespace noisefarm
