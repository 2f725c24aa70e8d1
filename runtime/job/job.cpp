// SPDX-License-Identifier: Apache-2.0
// Job files read: TOML parsed with file:line locations, `--set` overrides, validation, and the
// canonical text and hash that identify a job; the tables are job_schema.cpp's, the pattern
// tree pattern_reader.cpp's.
#include "noisefarm/job.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include <utility>

#include "core/atomic_file.h"
#include "core/bounded_read.h"
#include "core/hash.h"
#include "io/color_management.h"
#include "job/pattern_reader.h"
#include "job/toml_bounds.h"
#include "job/toml_values.h"
#include "noisefarm/error.h"
#include "noisefarm/fractal_registry.h"
#include "noisefarm/function_registry.h"
#include "noisefarm/material_registry.h"
#include "noisefarm/noise_registry.h"
#include "noisefarm/ramp.h"
#include "pattern/node_type.h"

namespace noisefarm {
namespace {

using detail::kOverrideSource;
using detail::NodeTable;
using detail::orderedEntries;
using detail::PatternReader;
using detail::Resolved;
using detail::resolveTable;
using detail::tablesText;
using detail::TomlValue;
using detail::whereOf;

// Applies one "table.key=value" override to the parsed document.
void applyOverride(TomlValue& root, const std::string& assignment,
                   const std::vector<TableSpec>& tables) {
  const std::size_t equals = assignment.find('=');
  const std::size_t dot = assignment.rfind('.', equals);
  if (equals == std::string::npos || dot == std::string::npos) {
    throw JobError(std::string(kOverrideSource), assignment,
                   "expected table.key=value, e.g. --set output.width=1920 or --set "
                   "pattern.noise.seed=3");
  }
  const std::string table_path = assignment.substr(0, dot);
  const std::string key = assignment.substr(dot + 1, equals - dot - 1);
  const std::string text = assignment.substr(equals + 1);
  const std::string table = table_path.substr(0, table_path.find('.'));
  if (std::none_of(tables.begin(), tables.end(),
                   [&](const TableSpec& spec) { return spec.name == table; })) {
    throw JobError(std::string(kOverrideSource), table_path + "." + key,
                   fmt::format("unknown table; a job has {}", tablesText(tables)));
  }
  // The value is a TOML literal; anything that does not parse as one is taken as a bare string,
  // so `--set output.path=out/x.####.exr` needs no shell quoting of quotes.
  TomlValue value;
  detail::checkTomlBounds("v = " + text, std::string(kOverrideSource));
  try {
    std::istringstream literal("v = " + text);
    value = toml::parse(literal, std::string(kOverrideSource)).at("v");
  } catch (const std::exception&) {
    std::istringstream literal("v = " + toml::format(TomlValue(text)));
    value = toml::parse(literal, std::string(kOverrideSource)).at("v");
  }
  // Walk to the table (pattern.noise: a child table of [pattern]), creating what is missing.
  TomlValue* target = &root;
  std::string walked;
  for (std::size_t begin = 0; begin <= table_path.size();) {
    const std::size_t end = std::min(table_path.find('.', begin), table_path.size());
    const std::string name = table_path.substr(begin, end - begin);
    walked += (walked.empty() ? "" : ".") + name;
    if (!target->contains(name)) (*target)[name] = toml::table{};
    target = &(*target)[name];
    if (!target->is_table()) throw JobError(whereOf(*target), walked, "must be a table");
    begin = end + 1;
  }
  (*target)[key] = value;
}

std::string firstLine(std::string text) {
  text.resize(std::min(text.size(), text.find('\n')));
  if (text.starts_with("[error] ")) text.erase(0, 8);
  return text;
}

PixelType pixelType(const std::string& name) {
  return name == "float" ? PixelType::kFloat : PixelType::kHalf;
}

Channels channels(const std::string& name) {
  if (name == "y") return Channels::kY;
  if (name == "rgb") return Channels::kRgb;
  return Channels::kRgba;
}

Compression compression(const std::string& name) {
  static const std::map<std::string, Compression> kByName = {
      {"none", Compression::kNone}, {"zip", Compression::kZip},   {"zips", Compression::kZips},
      {"piz", Compression::kPiz},   {"dwaa", Compression::kDwaa}, {"dwab", Compression::kDwab}};
  return kByName.at(name);
}

// Where the frame number goes in `path`: the position, length and digits of its token, as the
// tools of the field write one: "####" (Nuke, OpenImageIO), "@@@@" (RV, Katana), "%04d"
// (printf, ffmpeg) and "$F4" or "$F" (Houdini; "$FOO" is not one). '@' and '$' are common in
// folders' names (v2@final), so those two count in the file's name only. Digits past 99 count
// as 100, so that a width too long to hold is refused as too wide, never parsed.
struct Placeholder {
  std::size_t position = std::string::npos;
  std::size_t length = 0;
  int digits = 0;
};

Placeholder findPlaceholder(const std::string& path) {
  Placeholder found;
  int count = 0;
  auto isDigit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  const std::size_t slash = path.rfind('/');
  const std::size_t name = slash == std::string::npos ? 0 : slash + 1;
  for (std::size_t i = 0; i < path.size(); ++i) {
    std::size_t end = i;
    int digits = 0;
    if (path[i] == '#' || (path[i] == '@' && i >= name)) {
      end = path.find_first_not_of(path[i], i);
      if (end == std::string::npos) end = path.size();
      digits = static_cast<int>(std::min<std::size_t>(end - i, 100));
    } else if (path[i] == '%') {
      std::size_t last = i + 1;
      int width = 0;
      for (; last < path.size() && isDigit(path[last]); ++last) {
        width = std::min(100, width * 10 + (path[last] - '0'));
      }
      if (last == path.size() || path[last] != 'd') continue;
      end = last + 1;
      digits = last == i + 1 ? 1 : width;
    } else if (i >= name && path.compare(i, 2, "$F") == 0) {
      end = i + 2;
      const bool width = end < path.size() && isDigit(path[end]);
      if (!width && end < path.size() &&
          (std::isalpha(static_cast<unsigned char>(path[end])) != 0 || path[end] == '_')) {
        continue;  // another variable's name
      }
      digits = width ? std::max(1, path[end++] - '0') : 1;
    } else {
      continue;
    }
    found = {i, end - i, digits};
    ++count;
    i = end - 1;
  }
  if (count > 1) found.digits = -1;
  return found;
}

void checkPath(const OutputSettings& output, const std::string& where) {
  const Placeholder placeholder = findPlaceholder(output.path);
  if (output.path.empty()) throw JobError(where, "output.path", "must not be empty");
  if (placeholder.digits < 0) {
    throw JobError(where, "output.path",
                   fmt::format("has more than one frame placeholder: '{}'", output.path));
  }
  if (placeholder.position == std::string::npos && output.frames.size() > 1) {
    throw JobError(where, "output.path",
                   fmt::format("renders {} frames but '{}' has no frame placeholder: add ####, "
                               "@@@@, %04d or $F4, e.g. out/noise.####.exr",
                               output.frames.size(), output.path));
  }
  // One folder holds a sequence's frames and what goes with them (previews, the frames' lock).
  if (placeholder.position != std::string::npos &&
      output.path.find('/', placeholder.position) != std::string::npos) {
    throw JobError(where, "output.path",
                   fmt::format("has its frame placeholder in a folder's name: '{}'; put it in "
                               "the file's name, e.g. out/noise.####.exr",
                               output.path));
  }
  std::filesystem::path file(output.path);
  if (file.extension() != ".exr") {
    throw JobError(where, "output.path", fmt::format("must end in .exr, got '{}'", output.path));
  }
  if (placeholder.digits > 12) {
    throw JobError(where, "output.path", "a frame placeholder has at most 12 digits");
  }
}

std::string canonicalText(const std::vector<NodeTable>& tables, bool image_only) {
  std::string text;
  for (const NodeTable& table : tables) {
    text += fmt::format("[{}]\n", table.path);
    for (const KeySpec& key : table.keys) {
      if (image_only && !key.affects_image) continue;
      text += fmt::format("{} = {}\n", key.name, toTomlLiteral(table.values.at(key.name)));
    }
  }
  return text;
}

// TOML is UTF-8. Checked before toml11 sees the text: Debian 12's toml11 (3.7) reads past its
// buffer when reporting invalid UTF-8 inside a literal string (found by tests/fuzz/fuzz_job;
// upstream issue ToruNiina/toml11#199).
void checkUtf8(std::string_view text, const std::string& source_name) {
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte == '\n') ++line;
    // The sequence length and the smallest code point it may encode (overlong forms are not
    // UTF-8), from the lead byte.
    std::size_t length = 1;
    std::uint32_t code = byte, smallest = 0;
    if (byte >= 0xF0 && byte <= 0xF4) {
      length = 4, code = byte & 0x07u, smallest = 0x10000;
    } else if (byte >= 0xE0 && byte <= 0xEF) {
      length = 3, code = byte & 0x0Fu, smallest = 0x800;
    } else if (byte >= 0xC2 && byte <= 0xDF) {
      length = 2, code = byte & 0x1Fu, smallest = 0x80;
    } else if (byte >= 0x80) {
      length = 0;  // a continuation byte or an invalid lead byte
    }
    bool valid = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      valid = (next & 0xC0u) == 0x80u;
      code = (code << 6) | (next & 0x3Fu);
    }
    if (valid && length > 1) {
      valid = code >= smallest && code <= 0x10FFFF && (code < 0xD800 || code > 0xDFFF);
    }
    if (!valid) {
      throw JobError(fmt::format("{}:{}", source_name, line), "TOML",
                     fmt::format("byte {} is not UTF-8 (job files are UTF-8 text)", i + 1));
    }
    i += length;
  }
}

}  // namespace

std::filesystem::path OutputSettings::framePath(std::int64_t frame) const {
  const Placeholder placeholder = findPlaceholder(path);
  if (placeholder.position == std::string::npos) return path;
  std::string number = fmt::format("{:0{}}", frame, placeholder.digits);
  return std::string(path).replace(placeholder.position, placeholder.length, number);
}

std::filesystem::path OutputSettings::sequencePath(const std::string& extension) const {
  std::string stem = path;
  const Placeholder placeholder = findPlaceholder(path);
  if (placeholder.position != std::string::npos) {
    std::size_t start = placeholder.position;
    // Its separator goes with it: fire.####.exr is fire.mp4, fire_%04d.exr fire.mp4.
    if (start > 0 && (stem[start - 1] == '.' || stem[start - 1] == '_' || stem[start - 1] == '-')) {
      --start;
    }
    stem.erase(start, placeholder.position + placeholder.length - start);
  }
  return std::filesystem::path(stem).replace_extension(extension);
}

std::filesystem::path OutputSettings::lockPath() const {
  const std::filesystem::path sequence = sequencePath(".nflock");
  return sequence.parent_path() / ("." + sequence.filename().string());
}

Job parseJob(std::string_view toml_text, const std::string& source_name,
             Span<const std::string> overrides, const std::filesystem::path& folder,
             const JobLimits& limits) {
  checkUtf8(toml_text, source_name);
  detail::checkTomlBounds(toml_text, source_name);
  TomlValue root;
  try {
    std::istringstream stream{std::string(toml_text)};
    root = toml::parse(stream, source_name);
  } catch (const toml::syntax_error& error) {
    throw JobError(fmt::format("{}:{}", source_name, error.location().line()), "TOML",
                   firstLine(error.what()));
  }

  std::vector<TableSpec> tables = jobSchema();
  for (const std::string& assignment : overrides) applyOverride(root, assignment, tables);

  for (const auto& [name, value] : orderedEntries(root)) {
    auto spec = std::find_if(tables.begin(), tables.end(),
                             [&name = name](const TableSpec& t) { return t.name == name; });
    if (spec == tables.end()) {
      throw JobError(
          whereOf(*value), name,
          fmt::format("unknown table or key; a job has the tables {}", tablesText(tables)));
    }
    if (!value->is_table()) {
      throw JobError(whereOf(*value), name, fmt::format("must be a table: [{}]", name));
    }
  }
  auto table = [&](const std::string& name) -> const TomlValue* {
    return root.contains(name) ? &root.at(name) : nullptr;
  };

  std::map<std::string, Resolved> values;
  for (const TableSpec& spec : tables) {
    if (spec.name != "pattern")
      values[spec.name] = resolveTable(spec, table(spec.name), source_name);
  }
  auto where = [&](const std::string& table_name, const std::string& key) {
    const TomlValue* t = table(table_name);
    return t != nullptr && t->contains(key) ? whereOf(t->at(key)) : source_name;
  };

  Job job;
  job.source = source_name;
  const Resolved& out = values["output"];
  job.output.path = std::get<std::string>(out.at("path"));
  job.output.path_where = where("output", "path");
  job.output.width = static_cast<int>(std::get<std::int64_t>(out.at("width")));
  job.output.height = static_cast<int>(std::get<std::int64_t>(out.at("height")));
  job.output.frames = FrameSet::parse(std::get<std::string>(out.at("frames")));
  job.output.fps = std::get<double>(out.at("fps"));
  job.output.pixel = pixelType(std::get<std::string>(out.at("pixel")));
  job.output.channels = channels(std::get<std::string>(out.at("channels")));
  job.output.compression = compression(std::get<std::string>(out.at("compression")));
  job.output.zip_level = static_cast<int>(std::get<std::int64_t>(out.at("zip_level")));
  job.output.derivatives = std::get<bool>(out.at("derivatives"));
  job.output.colorspace = std::get<std::string>(out.at("colorspace"));
  if (!job.output.colorspace.empty()) {
    detail::checkColorSpace(job.output.colorspace, where("output", "colorspace"),
                            "output.colorspace");
  }
  if (job.output.pixels() > limits.max_pixels) {
    throw JobError(
        where("output", "width"), "output.width",
        fmt::format("{} x {} is more than the {} pixels a frame may have; raise the "
                    "limit with --max-pixels N (at most {})",
                    job.output.width, job.output.height, limits.max_pixels, kLargestMaxPixels));
  }
  checkPath(job.output, where("output", "path"));

  // The pattern tree: its default dimensions are 3, or the most its basis noise has; a
  // material's ramp is its own.
  const TableSpec& pattern_keys = *std::find_if(
      tables.begin(), tables.end(), [](const TableSpec& t) { return t.name == "pattern"; });
  TableSpec root_keys = pattern_keys;
  const TomlValue* pattern_table = table("pattern");
  const NoiseInfo* leaf = PatternReader::leafNoise(pattern_table, kDefaultBasis);
  const MaterialInfo* material = pattern_table != nullptr && pattern_table->contains("type") &&
                                         pattern_table->at("type").is_string()
                                     ? findMaterial(pattern_table->at("type").as_string().str)
                                     : nullptr;
  for (KeySpec& key : root_keys.keys) {
    if (key.name == "dimensions" && leaf != nullptr) {
      key.default_value = std::int64_t{leaf->supports(3) ? 3 : leaf->dimensions.back()};
    }
    if (key.name == "ramp" && material != nullptr) key.default_value = material->ramp;
    if (key.name == "background" && material != nullptr) key.default_value = material->background;
  }
  std::vector<NodeTable> pattern_tables;
  job.pattern.root = PatternReader(source_name, folder, limits.max_pixels, pattern_tables)
                         .read(pattern_table, "pattern", root_keys, 0, 0);
  if (const double cost = job.pattern.root.cost(); cost > kMaxPatternCost) {
    throw JobError(source_name, "pattern",
                   fmt::format("evaluates {:.3g} nodes a sample (nested warps and fractals "
                               "multiply their children's), more than {}, the limit",
                               cost, kMaxPatternCost));
  }
  // cppcheck-suppress containerOutOfBounds ; read() appends the root's table before any other
  Resolved& pat = pattern_tables.front().values;
  const KeyPlace root_place = {.prefix = "pattern.", .where = [&](const std::string& key) {
                                 return pattern_table != nullptr && pattern_table->contains(key)
                                            ? whereOf(pattern_table->at(key))
                                            : source_name;
                               }};
  job.pattern.ramp =
      makeRamp(std::get<std::string>(pat.at("ramp")), std::get<Matrix>(pat.at("ramp_stops")),
               std::get<std::string>(pat.at("ramp_interpolation")),
               std::get<double>(pat.at("ramp_period")), root_place);
  setBackground(job.pattern.ramp, std::get<Matrix>(pat.at("background")), root_place);

  job.pattern.frequency = std::get<double>(pat.at("frequency"));
  detail::placeImages(job.pattern.root, job.pattern.frequency, job.output.width, job.output.height,
                      limits.max_pixels, source_name);
  job.pattern.offset = axesOf(pat.at("offset"), 0.0);
  job.pattern.velocity = axesOf(pat.at("velocity"), 0.0);
  if (!job.pattern.root.params.contains("loop")) {
    job.pattern.loop = static_cast<int>(std::get<std::int64_t>(pat.at("loop")));
    const auto& v = job.pattern.velocity;
    if (job.pattern.loop > 0 && std::all_of(v.begin(), v.end(), [](double c) { return c == 0; })) {
      throw root_place.error("loop",
                             "a loop repeats the pattern's motion, and its velocity is 0: "
                             "give one, e.g. velocity = [0, 0, 0.5] to evolve it");
    }
    if (job.pattern.loop > 0 && job.pattern.root.wholeImage()) {
      throw root_place.error("loop", fmt::format("{} noise at the root is computed frame by frame "
                                                 "on the pixel lattice, which a loop does not move",
                                                 job.pattern.root.type()));
    }
    if (job.pattern.loop > 0 && 3 * job.pattern.root.cost() > kMaxPatternCost) {
      throw root_place.error("loop", fmt::format("evaluates the pattern three times, {:.3g} nodes "
                                                 "a sample, more than {}, the limit",
                                                 3 * job.pattern.root.cost(), kMaxPatternCost));
    }
  }
  // Missing axes are zero: canonicalise, so [1, 2] and [1, 2, 0, 0] are the same job.
  pat["offset"] = std::vector<double>(job.pattern.offset.begin(), job.pattern.offset.end());
  pat["velocity"] = std::vector<double>(job.pattern.velocity.begin(), job.pattern.velocity.end());

  const Resolved& preview = values["preview"];
  job.preview.png = std::get<bool>(preview.at("png"));
  job.preview.mp4 = std::get<bool>(preview.at("mp4"));
  job.preview.gif = std::get<bool>(preview.at("gif"));
  job.preview.tone.exposure = std::get<double>(preview.at("exposure"));
  const std::string tonemap = std::get<std::string>(preview.at("tonemap"));
  const auto& stops = job.pattern.ramp.stops;
  job.preview.tone.shoulder =
      tonemap == "shoulder" ||
      (tonemap == "auto" && std::any_of(stops.begin(), stops.end(), [](const RampStop& stop) {
         return stop.rgba[0] > 1 || stop.rgba[1] > 1 || stop.rgba[2] > 1;
       }));
  const std::string transfer = std::get<std::string>(preview.at("transfer"));
  job.preview.tone.srgb = transfer == "srgb" || (transfer == "auto" && !job.pattern.ramp.data);
  // OpenColorIO's view, where one is named or the colours are in a config's colour space
  // (which the built-in sRGB curve does not know).
  job.preview.tone.view = std::get<std::string>(preview.at("view"));
  const std::string display = std::get<std::string>(preview.at("display"));
  if (!job.preview.tone.view.empty() || !display.empty() || !job.output.colorspace.empty()) {
    job.preview.tone.display =
        detail::checkDisplay(display, where("preview", "display"), "preview.display");
    job.preview.tone.view = detail::checkView(job.preview.tone.display, job.preview.tone.view,
                                              where("preview", "view"), "preview.view");
    job.preview.tone.colorspace = job.output.colorspace;
  }

  // The tables in the schema's order, the pattern's tree where [pattern] is.
  std::vector<NodeTable> all;
  for (const TableSpec& spec : tables) {
    if (spec.name == "pattern") {
      all.insert(all.end(), pattern_tables.begin(), pattern_tables.end());
    } else {
      all.push_back({spec.name, spec.keys, values.at(spec.name)});
    }
  }
  job.canonical = canonicalText(all, false);
  // The pixels of input images belong to the job's identity as much as their paths: an image
  // edited in place makes every frame stale (--resume renders them again).
  std::uint64_t hash = detail::fnv1a64(canonicalText(all, true));
  for (const InputImage* image : patternImages(job.pattern.root)) {
    hash = detail::fnv1a64(std::string_view(reinterpret_cast<const char*>(image->texels.data()),
                                            image->texels.size() * sizeof(float)),
                           hash);
  }
  job.hash = detail::hexDigits(hash);
  return job;
}

Job loadJob(const std::filesystem::path& file, Span<const std::string> overrides,
            const JobLimits& limits) {
  const detail::RegularFile job_file(file);
  if (!job_file.ok()) {
    throw JobError(
        "", file.string(),
        job_file.irregular()
            ? fmt::format("a job file must be a regular file: this one {}", job_file.problem())
            : fmt::format("the job file {}", job_file.problem()));
  }
  // One byte past the limit, so that checkTomlBounds sees a file beyond it.
  const std::string text = detail::readUpTo(
      job_file.fd(), std::min<std::size_t>(job_file.size(), detail::kMaxJobBytes) + 1);
  return parseJob(text, file.string(), overrides, file.parent_path(), limits);
}

void checkOutputLocation(const Job& job) {
  // What the system would refuse at the first write, refused before any folder is made.
  if (job.output.path.find('\0') != std::string::npos) {
    throw JobError(job.output.path_where, "output.path", "holds a NUL character");
  }
  const std::filesystem::path first = job.output.framePath(job.output.frames.frames().front());
  std::filesystem::path folder = std::filesystem::absolute(first).parent_path();
  // The nearest existing ancestor must be a writable folder: render creates the rest. A link
  // to nothing on the way is no folder to create.
  std::filesystem::path existing = folder;
  std::error_code error;
  while (!std::filesystem::exists(existing, error) && existing.has_parent_path() &&
         existing != existing.parent_path()) {
    if (std::filesystem::is_symlink(std::filesystem::symlink_status(existing, error))) {
      throw JobError(job.output.path_where, "output.path",
                     fmt::format("cannot create the folder '{}': '{}' is a link to nothing",
                                 folder.string(), existing.string()));
    }
    existing = existing.parent_path();
  }
  // Each name within the file system's limit, a frame's with its temporary's decoration
  // (".NAME.nftmp-XXXXXX", AtomicFile) too.
  const long name_max = ::pathconf(existing.c_str(), _PC_NAME_MAX);
  const std::size_t limit = name_max > 0 ? std::size_t(name_max) : 255;
  const std::size_t decoration = 1 + std::strlen(detail::kTemporaryMarker) + 6;
  for (const std::filesystem::path& name : std::filesystem::absolute(first)) {
    const bool file = name == first.filename();
    if (name.string().size() + (file ? decoration : 0) > limit) {
      throw JobError(
          job.output.path_where, "output.path",
          fmt::format("the name '{}' is longer than the {} bytes a name may have{}", name.string(),
                      limit - (file ? decoration : 0), file ? " with its temporary's suffix" : ""));
    }
  }
  if (!std::filesystem::is_directory(existing, error)) {
    throw JobError(job.output.path_where, "output.path",
                   fmt::format("cannot create the folder '{}': '{}' is not a folder",
                               folder.string(), existing.string()));
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    throw JobError(job.output.path_where, "output.path",
                   fmt::format("the folder '{}' is not writable ({})", existing.string(),
                               std::strerror(errno)));
  }
  if (std::filesystem::is_directory(first, error)) {
    throw JobError(job.output.path_where, "output.path",
                   fmt::format("'{}' is a folder, not a file name", first.string()));
  }
  // What the writer would refuse to replace, refused before any device work (and before
  // --resume would open a FIFO to check it), previews and the frames' lock too.
  try {
    for (const std::int64_t frame : job.output.frames.frames()) {
      detail::checkReplaceable(job.output.framePath(frame));
    }
    detail::checkReplaceable(job.output.lockPath());
    if (job.preview.png) {
      detail::checkReplaceable(std::filesystem::path(first).replace_extension(".png"));
    }
    if (job.preview.mp4) detail::checkReplaceable(job.output.sequencePath(".mp4"));
    if (job.preview.gif) detail::checkReplaceable(job.output.sequencePath(".gif"));
  } catch (const IoError& refused) {
    throw JobError(job.output.path_where, "output.path", refused.what());
  }
}

}  // namespace noisefarm
