// Job files: the schema, TOML parsing with file:line locations, `--set` overrides, validation,
// and the canonical text and hash that identify a job.
#include "noisefarm/job.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wconversion"
#include <toml.hpp>
#pragma GCC diagnostic pop

#include "hash.h"
#include "noisefarm/error.h"
#include "noisefarm/noise_registry.h"

namespace noisefarm {
namespace {

constexpr std::string_view kOverrideSource = "--set";

constexpr std::string_view kDefaultJob =
    R"(# The built-in default job: improved Perlin noise drifting and evolving over 2 seconds.
[output]
path = "out/noise.####.exr"
width = 960
height = 540
frames = "1-48"
fps = 24
pixel = "half"
channels = "rgba"
compression = "zip"

[pattern]
type = "perlin-improved"
seed = 1
frequency = 4.0
velocity = [0.25, 0.0, 0.5]
)";

std::vector<std::string> noiseNames() {
  std::vector<std::string> names;
  for (const NoiseInfo& noise : noiseRegistry()) names.push_back(noise.name);
  return names;
}

TableSpec outputTable() {
  return {"output",
          "where and how frames are written",
          {
              {.name = "path",
               .type = ValueType::kString,
               .default_value = std::string("out/noise.####.exr"),
               .summary = "EXR file of each frame; #### or %04d is the zero-padded frame number",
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
               .summary = "frame numbers to render, e.g. \"1-48\", \"1001-1100x2\", \"1,5,10-20\"",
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
               .summary = "EXR pixel type",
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
              {.name = "derivatives",
               .type = ValueType::kBoolean,
               .default_value = false,
               .summary = "add channels dx, dy[, dz[, dw]]: the pattern's analytic gradient in "
                          "noise space (per pixel: multiply by frequency / width)"},
          }};
}

TableSpec patternTable() {
  return {"pattern",
          "what is rendered; a noise's own parameters are keys of this table too",
          {
              {.name = "type",
               .type = ValueType::kString,
               .default_value = std::string("perlin-improved"),
               .summary = "the noise to render",
               .choices = noiseNames(),
               .required = true},
              {.name = "seed",
               .type = ValueType::kInteger,
               .default_value = std::int64_t{0},
               .summary = "selects one of 2^32 independent variants of the noise",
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
               .summary = "lattice cells across the frame's width (whole-image noises ignore "
                          "frequency, offset and velocity: a pixel is their cell)",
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
          }};
}

TableSpec previewTable() {
  return {"preview",
          "the PNG preview written beside the sequence",
          {
              {.name = "png",
               .type = ValueType::kBoolean,
               .default_value = true,
               .summary = "write an 8-bit sRGB PNG of the first frame next to the EXR files",
               .affects_image = false},
              {.name = "exposure",
               .type = ValueType::kNumber,
               .default_value = 0.0,
               .summary = "stops of exposure applied to the preview before the sRGB transfer",
               .min = -20.0,
               .max = 20.0,
               .affects_image = false},
          }};
}

using TomlValue = toml::value;

std::string whereOf(const TomlValue& value) {
  const toml::source_location location = value.location();
  if (location.file_name() == kOverrideSource) return std::string(kOverrideSource);
  if (location.line() == 0) return "";
  return fmt::format("{}:{}", location.file_name(), location.line());
}

std::string typeName(const TomlValue& value) {
  if (value.is_integer()) return fmt::format("the integer {}", value.as_integer());
  if (value.is_floating()) return fmt::format("the number {}", value.as_floating());
  if (value.is_string()) return fmt::format("the string \"{}\"", value.as_string().str);
  if (value.is_boolean()) return value.as_boolean() ? "true" : "false";
  if (value.is_array()) return "an array";
  if (value.is_table()) return "a table";
  return "a date or time";
}

double toNumber(const TomlValue& value) {
  return value.is_integer() ? static_cast<double>(value.as_integer()) : value.as_floating();
}

// Converts a TOML value to the spec's type and checks it.
Value convert(const KeySpec& spec, const TomlValue& value, const std::string& path) {
  const std::string where = whereOf(value);
  auto wrongType = [&]() -> Value {
    throw JobError(where, path,
                   fmt::format("must be {}, got {}", spec.allowedText(), typeName(value)));
  };
  Value result;
  switch (spec.type) {
    case ValueType::kInteger:
      if (!value.is_integer()) return wrongType();
      result = static_cast<std::int64_t>(value.as_integer());
      break;
    case ValueType::kNumber:
      if (!value.is_integer() && !value.is_floating()) return wrongType();
      result = toNumber(value);
      break;
    case ValueType::kBoolean:
      if (!value.is_boolean()) return wrongType();
      result = value.as_boolean();
      break;
    case ValueType::kString:
      if (!value.is_string()) return wrongType();
      result = value.as_string().str;
      break;
    case ValueType::kFrames:
      if (value.is_integer()) {
        result = fmt::format("{}", value.as_integer());
      } else if (value.is_string()) {
        result = value.as_string().str;
      } else {
        return wrongType();
      }
      break;
    case ValueType::kNumberList:
    case ValueType::kIntegerList: {
      if (!value.is_array()) return wrongType();
      std::vector<double> list;
      for (const TomlValue& element : value.as_array()) {
        const bool integer_only = spec.type == ValueType::kIntegerList;
        if (!element.is_integer() && (integer_only || !element.is_floating())) return wrongType();
        list.push_back(toNumber(element));
      }
      result = std::move(list);
      break;
    }
    case ValueType::kNumberMatrix: {
      if (!value.is_array()) return wrongType();
      Matrix matrix;
      for (const TomlValue& row : value.as_array()) {
        std::vector<double>& numbers = matrix.emplace_back();
        if (!row.is_array()) {
          throw JobError(where, path,
                         fmt::format("must be {}; row {} is {}", spec.allowedText(), matrix.size(),
                                     typeName(row)));
        }
        for (const TomlValue& element : row.as_array()) {
          if (!element.is_integer() && !element.is_floating()) {
            throw JobError(where, path,
                           fmt::format("must be {}; row {}, column {} is {}", spec.allowedText(),
                                       matrix.size(), numbers.size() + 1, typeName(element)));
          }
          numbers.push_back(toNumber(element));
        }
      }
      result = std::move(matrix);
      break;
    }
  }
  checkValue(spec, result, path, where);
  return result;
}

// The keys of one table, in file order, so the first error reported is the first in the file.
std::vector<std::pair<std::string, const TomlValue*>> orderedEntries(const TomlValue& table) {
  std::vector<std::pair<std::string, const TomlValue*>> entries;
  for (const auto& [key, value] : table.as_table()) entries.emplace_back(key, &value);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    return std::pair(a.second->location().line(), a.first) <
           std::pair(b.second->location().line(), b.first);
  });
  return entries;
}

std::string keysText(const TableSpec& table) {
  std::string text;
  for (const KeySpec& key : table.keys) text += (text.empty() ? "" : " | ") + key.name;
  return text;
}

std::string tablesText(const std::vector<TableSpec>& tables) {
  std::string text;
  for (const TableSpec& table : tables) text += (text.empty() ? "" : " | ") + table.name;
  return text;
}

// The validated values of one table: every key of its spec, defaults filled in.
using Resolved = std::map<std::string, Value>;

Resolved resolveTable(const TableSpec& spec, const TomlValue* table, const std::string& where) {
  Resolved resolved;
  if (table != nullptr) {
    for (const auto& [key, value] : orderedEntries(*table)) {
      const std::string path = spec.name + "." + key;
      const KeySpec* key_spec = spec.find(key);
      if (key_spec == nullptr) {
        throw JobError(whereOf(*value), path,
                       fmt::format("unknown key; [{}] takes {}", spec.name, keysText(spec)));
      }
      resolved[key] = convert(*key_spec, *value, path);
    }
  }
  for (const KeySpec& key : spec.keys) {
    if (resolved.contains(key.name)) continue;
    if (key.required) {
      throw JobError(where, spec.name + "." + key.name,
                     fmt::format("missing; must be {}", key.allowedText()));
    }
    resolved[key.name] = key.default_value;
  }
  return resolved;
}

// Applies one "table.key=value" override to the parsed document.
void applyOverride(TomlValue& root, const std::string& assignment,
                   const std::vector<TableSpec>& tables) {
  const std::size_t equals = assignment.find('=');
  const std::size_t dot = assignment.find('.');
  if (equals == std::string::npos || dot == std::string::npos || dot > equals) {
    throw JobError(std::string(kOverrideSource), assignment,
                   "expected table.key=value, e.g. --set output.width=1920");
  }
  const std::string table = assignment.substr(0, dot);
  const std::string key = assignment.substr(dot + 1, equals - dot - 1);
  const std::string text = assignment.substr(equals + 1);
  if (std::none_of(tables.begin(), tables.end(),
                   [&](const TableSpec& spec) { return spec.name == table; })) {
    throw JobError(std::string(kOverrideSource), table + "." + key,
                   fmt::format("unknown table; a job has {}", tablesText(tables)));
  }
  // The value is a TOML literal; anything that does not parse as one is taken as a bare string,
  // so `--set output.path=out/x.####.exr` needs no shell quoting of quotes.
  TomlValue value;
  try {
    std::istringstream literal("v = " + text);
    value = toml::parse(literal, std::string(kOverrideSource)).at("v");
  } catch (const std::exception&) {
    std::istringstream literal("v = " + toml::format(TomlValue(text)));
    value = toml::parse(literal, std::string(kOverrideSource)).at("v");
  }
  if (!root.contains(table)) root[table] = toml::table{};
  TomlValue& target = root[table];
  if (!target.is_table()) {
    throw JobError(whereOf(target), table, "must be a table");
  }
  target[key] = value;
}

std::string firstLine(std::string text) {
  text = text.substr(0, text.find('\n'));
  if (text.starts_with("[error] ")) text = text.substr(8);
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

std::array<double, 4> fourVector(const Value& value) {
  std::array<double, 4> result{};
  const auto& list = std::get<std::vector<double>>(value);
  std::copy(list.begin(), list.end(), result.begin());
  return result;
}

// Where the frame number goes in `path`: the position and width of "####" or "%0Nd".
struct Placeholder {
  std::size_t position = std::string::npos;
  std::size_t length = 0;
  int digits = 0;
};

Placeholder findPlaceholder(const std::string& path) {
  Placeholder found;
  int count = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] == '#') {
      std::size_t end = path.find_first_not_of('#', i);
      if (end == std::string::npos) end = path.size();
      found = {i, end - i, static_cast<int>(end - i)};
      ++count;
      i = end - 1;
    } else if (path[i] == '%') {
      std::size_t end = i + 1;
      while (end < path.size() && std::isdigit(static_cast<unsigned char>(path[end]))) ++end;
      if (end < path.size() && path[end] == 'd') {
        std::string width = path.substr(i + 1, end - i - 1);
        found = {i, end - i + 1, width.empty() ? 1 : std::stoi(width)};
        ++count;
        i = end;
      }
    }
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
                   fmt::format("renders {} frames but '{}' has no frame placeholder: add #### or "
                               "%04d, e.g. out/noise.####.exr",
                               output.frames.size(), output.path));
  }
  std::filesystem::path file(output.path);
  if (file.extension() != ".exr") {
    throw JobError(where, "output.path", fmt::format("must end in .exr, got '{}'", output.path));
  }
  if (placeholder.digits > 12) {
    throw JobError(where, "output.path", "a frame placeholder has at most 12 digits");
  }
}

std::string canonicalText(const std::vector<TableSpec>& tables,
                          const std::map<std::string, Resolved>& values, bool image_only) {
  std::string text;
  for (const TableSpec& table : tables) {
    text += fmt::format("[{}]\n", table.name);
    for (const KeySpec& key : table.keys) {
      if (image_only && !key.affects_image) continue;
      text += fmt::format("{} = {}\n", key.name, toTomlLiteral(values.at(table.name).at(key.name)));
    }
  }
  return text;
}

}  // namespace

std::filesystem::path OutputSettings::framePath(std::int64_t frame) const {
  const Placeholder placeholder = findPlaceholder(path);
  if (placeholder.position == std::string::npos) return path;
  std::string number = fmt::format("{:0{}}", frame, placeholder.digits);
  return std::string(path).replace(placeholder.position, placeholder.length, number);
}

std::vector<TableSpec> jobSchema() { return {outputTable(), patternTable(), previewTable()}; }

std::string_view defaultJobText() { return kDefaultJob; }

Job parseJob(std::string_view toml_text, const std::string& source_name,
             std::span<const std::string> overrides) {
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
                             [&](const TableSpec& t) { return t.name == name; });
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

  // The pattern's type decides which further keys [pattern] takes: resolve it first.
  TableSpec& pattern_spec = *std::find_if(tables.begin(), tables.end(),
                                          [](const TableSpec& t) { return t.name == "pattern"; });
  const KeySpec type_key = *pattern_spec.find("type");
  const TomlValue* pattern_table = table("pattern");
  if (pattern_table == nullptr || !pattern_table->contains("type")) {
    throw JobError(source_name, "pattern.type",
                   fmt::format("missing; must be {}", type_key.allowedText()));
  }
  const auto type =
      std::get<std::string>(convert(type_key, pattern_table->at("type"), "pattern.type"));
  const NoiseInfo& noise = *findNoise(type);
  for (const KeySpec& key : noiseKeys(noise)) pattern_spec.keys.push_back(key);

  std::map<std::string, Resolved> values;
  for (const TableSpec& spec : tables) {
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
  job.output.width = static_cast<int>(std::get<std::int64_t>(out.at("width")));
  job.output.height = static_cast<int>(std::get<std::int64_t>(out.at("height")));
  job.output.frames = FrameSet::parse(std::get<std::string>(out.at("frames")));
  job.output.fps = std::get<double>(out.at("fps"));
  job.output.pixel = pixelType(std::get<std::string>(out.at("pixel")));
  job.output.channels = channels(std::get<std::string>(out.at("channels")));
  job.output.compression = compression(std::get<std::string>(out.at("compression")));
  job.output.derivatives = std::get<bool>(out.at("derivatives"));
  if (static_cast<std::int64_t>(job.output.width) * job.output.height > kMaxPixels) {
    throw JobError(where("output", "width"), "output.width",
                   fmt::format("{} x {} is more than the {} pixels a frame may have",
                               job.output.width, job.output.height, kMaxPixels));
  }
  checkPath(job.output, where("output", "path"));

  Resolved& pat = values["pattern"];
  const bool dimensions_given = pattern_table->contains("dimensions");
  if (!dimensions_given) {
    pat["dimensions"] = std::int64_t{noise.supports(3) ? 3 : noise.dimensions.back()};
  }
  const int dimensions = static_cast<int>(std::get<std::int64_t>(pat.at("dimensions")));
  try {
    job.pattern.noise = makeNoiseSpec(
        noise, dimensions, static_cast<std::uint32_t>(std::get<std::int64_t>(pat.at("seed"))), pat,
        "pattern.");
  } catch (const JobError& error) {
    // makeNoiseSpec knows the key, the job knows where it was written.
    const std::string key = error.key().substr(std::string_view("pattern.").size());
    throw JobError(where("pattern", key), error.key(),
                   std::string(error.what()).substr(error.key().size() + 2));
  }
  job.pattern.frequency = std::get<double>(pat.at("frequency"));
  job.pattern.offset = fourVector(pat.at("offset"));
  job.pattern.velocity = fourVector(pat.at("velocity"));
  // Missing axes are zero: canonicalise, so [1, 2] and [1, 2, 0, 0] are the same job.
  pat["offset"] = std::vector<double>(job.pattern.offset.begin(), job.pattern.offset.end());
  pat["velocity"] = std::vector<double>(job.pattern.velocity.begin(), job.pattern.velocity.end());
  const auto& period = job.pattern.noise.period;
  pat["period"] = std::vector<double>(period.begin(), period.end());

  const Resolved& preview = values["preview"];
  job.preview.png = std::get<bool>(preview.at("png"));
  job.preview.exposure = std::get<double>(preview.at("exposure"));

  job.canonical = canonicalText(tables, values, false);
  job.hash = detail::hexDigits(detail::fnv1a64(canonicalText(tables, values, true)));
  return job;
}

Job loadJob(const std::filesystem::path& file, std::span<const std::string> overrides) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) {
    throw JobError("", file.string(), "cannot read the job file (missing or unreadable)");
  }
  std::ostringstream text;
  text << stream.rdbuf();
  return parseJob(text.str(), file.string(), overrides);
}

void checkOutputLocation(const Job& job) {
  const std::filesystem::path first = job.output.framePath(job.output.frames.frames().front());
  std::filesystem::path folder = std::filesystem::absolute(first).parent_path();
  // The nearest existing ancestor must be a writable folder: render creates the rest.
  std::filesystem::path existing = folder;
  std::error_code error;
  while (!std::filesystem::exists(existing, error) && existing.has_parent_path() &&
         existing != existing.parent_path()) {
    existing = existing.parent_path();
  }
  if (!std::filesystem::is_directory(existing, error)) {
    throw JobError(job.source, "output.path",
                   fmt::format("cannot create the folder '{}': '{}' is not a folder",
                               folder.string(), existing.string()));
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    throw JobError(job.source, "output.path",
                   fmt::format("the folder '{}' is not writable", existing.string()));
  }
  if (std::filesystem::is_directory(first, error)) {
    throw JobError(job.source, "output.path",
                   fmt::format("'{}' is a folder, not a file name", first.string()));
  }
}

}  // namespace noisefarm
