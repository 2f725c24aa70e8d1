// SPDX-License-Identifier: Apache-2.0
// The job schema: the tables of a job file with every key's type, default, range and meaning,
// and the built-in default job.
#include <fmt/format.h>

#include <algorithm>

#include "noisefarm/job.h"
#include "pattern/node_type.h"

namespace noisefarm {
namespace {

// The built-in default job's frames.
constexpr std::string_view kDefaultFrames = R"(width = 960
height = 540
frames = "1-48"
fps = 24
pixel = "half"
channels = "rgba"
compression = "zip"
)";

constexpr std::string_view kDefaultFire = R"(
[pattern]
type = "fire"
seed = 1
frequency = 4.0
loop = 48

[pattern.turbulence]
octaves = "auto"
)";

// What a pattern node's `type` may be: every kind's names.
std::vector<std::string> nodeTypeNames() {
  std::vector<std::string> names;
  for (const NodeType* kind : nodeTypes()) {
    const std::vector<std::string> own = kind->names();
    names.insert(names.end(), own.begin(), own.end());
  }
  return names;
}

std::vector<std::string> rampChoices() {
  std::vector<std::string> names = rampNames();
  names.emplace_back("custom");
  return names;
}

TableSpec outputTable() {
  return {"output",
          "where and how frames are written",
          {
              {.name = "path",
               .type = ValueType::kString,
               .default_value = std::string("out/noise.####.exr"),
               .summary =
                   "EXR file of each frame; in its name #### (as many digits as #), @@@@, %04d or "
                   "$F4 is the zero-padded frame number",
               .affects_image = false},
              {.name = "width",
               .type = ValueType::kInteger,
               .default_value = std::int64_t{960},
               .summary = "frame width in pixels",
               .min = 1,
               .max = static_cast<double>(kMaxDimension)},
              {.name = "height",
               .type = ValueType::kInteger,
               .default_value = std::int64_t{540},
               .summary = "frame height in pixels",
               .min = 1,
               .max = static_cast<double>(kMaxDimension)},
              {.name = "frames",
               .type = ValueType::kFrames,
               .default_value = std::string("1"),
               .summary = R"(frame numbers to render, e.g. "1-48", "1001-1100x2", "1,5,10-20")",
               .affects_image = false},
              {.name = "fps",
               .type = ValueType::kNumber,
               .default_value = 24.0,
               .summary = "frames per second: frame n is rendered at time n / fps",
               .min = 0.001,
               .max = 1000.0},
              {.name = "pixel",
               .type = ValueType::kString,
               .default_value = std::string("half"),
               .summary = "EXR pixel type; a value beyond what it holds (65504 for half) is stored "
                          "clamped to it, a NaN as 0, either with a warning and counted in --stats",
               .choices = {"half", "float"}},
              {.name = "channels",
               .type = ValueType::kString,
               .default_value = std::string("rgba"),
               .summary = "EXR channels: luminance, colour, or colour and alpha",
               .choices = {"y", "rgb", "rgba"}},
              {.name = "compression",
               .type = ValueType::kString,
               .default_value = std::string("zip"),
               .summary = "EXR compression (dwaa and dwab are lossy)",
               .choices = {"none", "zip", "zips", "piz", "dwaa", "dwab"}},
              {.name = "zip_level",
               .type = ValueType::kInteger,
               .default_value = std::int64_t{4},
               .summary = "deflate's level for zip, zips and dwa's lossless part: 1 encodes "
                          "1.2-1.4x as fast as 4 (OpenEXR's) into 1-14% larger files",
               .min = 1,
               .max = 9},
              {.name = "derivatives",
               .type = ValueType::kBoolean,
               .default_value = false,
               .summary = "add channels dx, dy[, dz[, dw]]: the pattern's analytic gradient in "
                          "noise space (per pixel: multiply by frequency / width)"},
              {.name = "colorspace",
               .type = ValueType::kString,
               .default_value = std::string(),
               .summary = "the OpenColorIO colour space of $OCIO's config the colours are "
                          "written in, converted from its scene_linear role (empty: "
                          "scene-linear Rec. 709, as rendered)"},
          }};
}

TableSpec patternTable() {
  return {"pattern",
          "what is rendered: a tree of nodes, this table its root; a node's type decides its "
          "further keys and child tables ([pattern.noise]: a fractal's basis noise)",
          {
              {.name = "type",
               .type = ValueType::kString,
               .default_value = std::string("perlin-improved"),
               .summary = "the node: a noise, a fractal of the noise in its [.noise] table, an "
                          "explicit function, a material, a warp, modulation or blend of its "
                          "child tables, or an input image",
               .choices = nodeTypeNames(),
               .required = true},
              {.name = "seed",
               .type = ValueType::kInteger,
               .default_value = std::int64_t{0},
               .summary = "selects one of 2^32 independent variants of the node (default in a "
                          "child table: its parent's seed)",
               .min = 0,
               .max = 4294967295.0},
              {.name = "dimensions",
               .type = ValueType::kInteger,
               .default_value = std::int64_t{3},
               .summary = "noise dimensions: x, y, then time-evolving z and w (default: 3, or "
                          "the noise's largest if it has no 3D form)",
               .min = 1,
               .max = 4},
              {.name = "frequency",
               .type = ValueType::kNumber,
               .default_value = 4.0,
               .summary = "lattice cells across the frame's width (a whole-image noise at the "
                          "root ignores frequency, offset and velocity: a pixel is its cell; "
                          "below the root its field spans the frame at this frequency)",
               .min = 1e-6,
               .max = 1e6},
              {.name = "offset",
               .type = ValueType::kNumberList,
               .default_value = std::vector<double>{0, 0, 0, 0},
               .summary = "noise-space position (x, y, z, w) of the frame's centre at time 0",
               .min = -1e9,
               .max = 1e9,
               .max_length = 4},
              {.name = "velocity",
               .type = ValueType::kNumberList,
               .default_value = std::vector<double>{0, 0, 0, 0},
               .summary = "noise-space units per second (x, y, z, w): drift and evolution",
               .min = -1e6,
               .max = 1e6,
               .max_length = 4},
              {.name = "loop",
               .type = ValueType::kInteger,
               .default_value = std::int64_t{0},
               .summary = "frames after which the animation repeats exactly (frame loop is "
                          "frame 0), every frame as detailed: three copies of the pattern, each "
                          "moving with velocity a loop's length and restarting unseen, blended; "
                          "needs a velocity; 0: no loop (fire and clouds take their own loop)",
               .min = 0,
               .max = 1e6},
              {.name = "ramp",
               .type = ValueType::kString,
               .default_value = std::string("grey"),
               .summary = "the colour ramp the display range is shown through (a material "
                          "defaults to its own: marble, wood, clouds, fire); custom: ramp_stops",
               .choices = rampChoices()},
              {.name = "ramp_stops",
               .type = ValueType::kNumberMatrix,
               .default_value = Matrix{{0, 0, 0, 0}, {1, 1, 1, 1}},
               .summary = "a custom ramp's stops, rows [position, r, g, b] or [position, r, g, "
                          "b, a] in linear light, positions ascending from 0 to 1",
               .min = 0.0,
               .max = 1000.0,
               .max_length = 64},
              {.name = "ramp_interpolation",
               .type = ValueType::kString,
               .default_value = std::string("linear"),
               .summary = "between stops: straight lines, or smoothstep",
               .choices = {"linear", "smooth"}},
              {.name = "background",
               .type = ValueType::kNumberMatrix,
               .default_value = Matrix{},
               .summary = "what the ramp's colours are composited over: [] none, [[r, g, b]] "
                          "one linear colour, [[r, g, b], [r, g, b]] a gradient from the top "
                          "row to the bottom (a material may have its own: clouds' sky)",
               .min = 0.0,
               .max = 1e6,
               .max_length = 3},
              {.name = "ramp_period",
               .type = ValueType::kNumber,
               .default_value = 0.0,
               .summary = "0: the ramp spans the display range; else it runs there and back "
                          "every ramp_period of the value, without seams (wood's rings, "
                          "marble's bands)",
               .min = 0.0,
               .max = 1e6},
          }};
}

TableSpec previewTable() {
  return {"preview",
          "the previews written beside the sequence: a PNG of its first frame, MP4 and GIF",
          {
              {.name = "png",
               .type = ValueType::kBoolean,
               .default_value = true,
               .summary = "write an 8-bit PNG of the first frame next to the EXR files",
               .affects_image = false},
              {.name = "mp4",
               .type = ValueType::kBoolean,
               .default_value = true,
               .summary = "write an H.264 MP4 of a sequence (2 frames or more) next to it, "
                          "where ffmpeg is installed",
               .affects_image = false},
              {.name = "gif",
               .type = ValueType::kBoolean,
               .default_value = true,
               .summary = "write an animated GIF of a sequence next to it, where ffmpeg is "
                          "installed",
               .affects_image = false},
              {.name = "exposure",
               .type = ValueType::kNumber,
               .default_value = 0.0,
               .summary = "stops of exposure applied to previews before their transfer",
               .min = -20.0,
               .max = 20.0,
               .affects_image = false},
              {.name = "tonemap",
               .type = ValueType::kString,
               .default_value = std::string("auto"),
               .summary = "how previews show values above 1: clip them, or roll them off "
                          "smoothly above 0.8 (shoulder); auto: shoulder when the ramp has "
                          "HDR colours",
               .choices = {"auto", "clip", "shoulder"},
               .affects_image = false},
              {.name = "display",
               .type = ValueType::kString,
               .default_value = std::string(),
               .summary = "with $OCIO: the OpenColorIO display whose view previews go through "
                          "(empty: the config's default display)",
               .affects_image = false},
              {.name = "view",
               .type = ValueType::kString,
               .default_value = std::string(),
               .summary = "with $OCIO: the view of that display previews go through, instead "
                          "of tonemap and transfer (empty: none, unless output.colorspace is "
                          "set: then the display's default view)",
               .affects_image = false},
              {.name = "transfer",
               .type = ValueType::kString,
               .default_value = std::string("auto"),
               .summary = "how previews encode values: srgb (colours, as a display shows "
                          "scene-linear light) or linear (data: a value of 0.5 is code 128); "
                          "auto: linear for the grey ramp, srgb for every colour ramp",
               .choices = {"auto", "srgb", "linear"},
               .affects_image = false},
          }};
}

}  // namespace

std::vector<TableSpec> jobSchema() { return {outputTable(), patternTable(), previewTable()}; }

std::string_view defaultJobText() {
  static const std::string kText = fmt::format(
      "# The built-in default job: a row of flames, 2 seconds that loop seamlessly.\n"
      "[output]\npath = \"out/fire.####.exr\"\n{}{}",
      kDefaultFrames, kDefaultFire);
  return kText;
}

std::string_view defaultJobFor(Span<const std::string> overrides) {
  const bool own_type = std::any_of(overrides.begin(), overrides.end(), [](const std::string& set) {
    return set.starts_with("pattern.type=");
  });
  return own_type ? std::string_view() : defaultJobText();
}

std::vector<SchemaSection> schemaSections() {
  std::vector<SchemaSection> sections;
  for (const TableSpec& table : jobSchema()) {
    sections.push_back(
        {table.name, fmt::format("[{}]: {}", table.name, table.summary), table.keys});
  }
  for (const PatternKeys& keys : patternKeys())
    sections.push_back({"pattern", keys.title, keys.keys});
  return sections;
}

}  // namespace noisefarm
