// Job files: the schema, TOML parsing with file:line locations, `--set` overrides, validation,
// and the canonical text and hash that identify a job.
#include "noisefarm/job.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wconversion"
#include <toml.hpp>
#include <utility>
#pragma GCC diagnostic pop

#include "core/hash.h"
#include "noisefarm/error.h"
#include "noisefarm/fractal_registry.h"
#include "noisefarm/function_registry.h"
#include "noisefarm/material_registry.h"
#include "noisefarm/noise_registry.h"
#include "noisefarm/ramp.h"
#include "pattern/node_type.h"

namespace noisefarm {
namespace {

constexpr std::string_view kOverrideSource = "--set";

// The built-in default job's frames, shared by its two forms.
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

// What `--set pattern.type=...` on the default job starts from: the pattern drifts and evolves.
constexpr std::string_view kDefaultPattern = R"(
[pattern]
seed = 1
frequency = 4.0
velocity = [0.25, 0.0, 0.5]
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
               .summary = "the node: a noise, or a fractal of the noise in its [.noise] table",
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
               .summary = "write an 8-bit sRGB PNG of the first frame next to the EXR files",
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
               .summary = "stops of exposure applied to previews before the sRGB transfer",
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
      if (value.is_string() && !spec.choices.empty()) {
        result = value.as_string().str;  // one of the words, or an error from checkValue
        break;
      }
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

Resolved resolveTable(const TableSpec& spec, const TomlValue* table, const std::string& where,
                      const std::vector<std::string>& child_tables = {}) {
  Resolved resolved;
  if (table != nullptr) {
    for (const auto& [key, value] : orderedEntries(*table)) {
      const std::string path = spec.name + "." + key;
      if (std::find(child_tables.begin(), child_tables.end(), key) != child_tables.end()) {
        if (!value->is_table()) {
          throw JobError(whereOf(*value), path, fmt::format("must be a table: [{}]", path));
        }
        continue;
      }
      const KeySpec* key_spec = spec.find(key);
      if (key_spec == nullptr) {
        std::string tables;
        for (const std::string& child : child_tables)
          tables += fmt::format(" and [{}.{}]", spec.name, child);
        throw JobError(
            whereOf(*value), path,
            fmt::format("unknown key; [{}] takes {}{}", spec.name, keysText(spec), tables));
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

// One table of the pattern tree as resolved, for the canonical text.
struct NodeTable {
  std::string path;
  std::vector<KeySpec> keys;
  Resolved values;
};

// Builds the pattern tree from [pattern] and its child tables, depth first, each node's keys
// decided by its type.
class PatternReader {
 public:
  PatternReader(std::string source_name, std::filesystem::path folder, std::int64_t max_pixels,
                std::vector<NodeTable>& tables)
      : source_(std::move(source_name)),
        folder_(std::move(folder)),
        max_pixels_(max_pixels),
        tables_(tables) {}

  PatternNode read(const TomlValue* table, const std::string& path, const TableSpec& root_keys,
                   std::int64_t parent_seed, int dimensions,
                   const std::string& default_type = kDefaultBasis,
                   const std::string& default_basis = "") {
    const bool root = path == "pattern";
    const KeySpec& type_key = *root_keys.find("type");
    auto where = [&](const std::string& key) {
      return table != nullptr && table->contains(key) ? whereOf(table->at(key)) : source_;
    };
    std::string type = default_type;
    if (table != nullptr && table->contains("type")) {
      type = std::get<std::string>(convert(type_key, table->at("type"), path + ".type"));
    } else if (root) {
      throw JobError(source_, "pattern.type",
                     fmt::format("missing; must be {}", type_key.allowedText()));
    }

    // The table's keys: type and seed (defaulting to the parent's), the root's own, the type's.
    TableSpec spec{path, "", {type_key, *root_keys.find("seed")}};
    spec.keys[0].required = root;
    spec.keys[0].default_value = type;
    spec.keys[1].default_value = parent_seed;
    if (root) {
      for (const KeySpec& key : root_keys.keys) {
        if (key.name != "type" && key.name != "seed") spec.keys.push_back(key);
      }
    }
    const NodeType& kind = *findNodeType(type);
    const std::vector<KeySpec> own = kind.keys(type);
    spec.keys.insert(spec.keys.end(), own.begin(), own.end());
    const std::vector<ChildSlot> slots = kind.childSlots(type, default_basis);
    std::vector<std::string> children;
    children.reserve(slots.size());
    for (const ChildSlot& slot : slots) children.push_back(slot.name);
    Resolved values = resolveTable(spec, table, source_, children);
    if (root) dimensions = static_cast<int>(std::get<std::int64_t>(values.at("dimensions")));
    const auto seed = std::get<std::int64_t>(values.at("seed"));

    PatternNode node;
    node.path = path;
    node.kind = &kind;
    node.dims = dimensions;
    const std::size_t table_index = tables_.size();
    tables_.push_back({path, spec.keys, {}});
    try {
      for (const ChildSlot& slot : slots) {
        const std::string child_path = path + "." + slot.name;
        const TomlValue* child =
            table != nullptr && table->contains(slot.name) ? &table->at(slot.name) : nullptr;
        node.children.push_back(read(child, child_path, root_keys, seed, dimensions,
                                     slot.default_type, slot.default_basis));
        if (node.children.back().wholeImage()) {
          throw JobError(childWhere(child), child_path + ".type",
                         fmt::format("{} is a whole-image noise; a {} needs a pointwise node, "
                                     "evaluated at any point",
                                     node.children.back().noise.noise->name, type));
        }
      }
      kind.read(node, type, values,
                {.path = path,
                 .type_where = where(root ? "dimensions" : "type"),
                 .dimensions = dimensions,
                 .seed = static_cast<std::uint32_t>(seed),
                 .folder = folder_,
                 .max_pixels = max_pixels_});
    } catch (const JobError& error) {
      // The specs know the key, the reader where it was written.
      if (!error.where().empty() || !error.key().starts_with(path + ".")) throw;
      throw JobError(where(error.key().substr(path.size() + 1)), error.key(), error.message());
    }
    tables_[table_index].values = std::move(values);
    return node;
  }

  // The first noise in the tree, depth first, defaults included: what the default dimensions
  // follow. Null when the tree has none (explicit functions only).
  static const NoiseInfo* leafNoise(const TomlValue* table, const std::string& default_type,
                                    const std::string& default_basis = "") {
    std::string type = default_type;
    if (table != nullptr && table->contains("type") && table->at("type").is_string()) {
      type = table->at("type").as_string().str;
    }
    if (const NoiseInfo* noise = findNoise(type)) return noise;
    // A type no kind has is reported when the tree is read.
    for (const ChildSlot& slot : childSlots(type, default_basis)) {
      const TomlValue* child =
          table != nullptr && table->contains(slot.name) && table->at(slot.name).is_table()
              ? &table->at(slot.name)
              : nullptr;
      if (const NoiseInfo* noise = leafNoise(child, slot.default_type, slot.default_basis)) {
        return noise;
      }
    }
    return nullptr;
  }

 private:
  std::string childWhere(const TomlValue* child) const {
    return child != nullptr && child->contains("type") ? whereOf(child->at("type")) : source_;
  }

  std::string source_;
  std::filesystem::path folder_;  // what input images' paths are relative to
  std::int64_t max_pixels_;       // of an input image
  std::vector<NodeTable>& tables_;
};

// Gives images without a size the frame's width (`frame_width` noise-space units) and their own
// aspect.
void placeImages(PatternNode& node, double frame_width) {
  for (PatternNode& child : node.children) placeImages(child, frame_width);
  if (node.image.data == nullptr) return;
  std::array<double, 2>& size = node.image.size;
  if (size[0] == 0) size[0] = frame_width;
  if (size[1] == 0) size[1] = size[0] * node.image.data->height / node.image.data->width;
}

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

std::vector<TableSpec> jobSchema() { return {outputTable(), patternTable(), previewTable()}; }

std::string_view defaultJobText() {
  static const std::string kText = fmt::format(
      "# The built-in default job: a row of flames, 2 seconds that loop seamlessly.\n"
      "[output]\npath = \"out/fire.####.exr\"\n{}{}",
      kDefaultFrames, kDefaultFire);
  return kText;
}

std::string_view defaultJobWithoutPattern() {
  static const std::string kText =
      fmt::format("[output]\npath = \"out/noise.####.exr\"\n{}{}", kDefaultFrames, kDefaultPattern);
  return kText;
}

Job parseJob(std::string_view toml_text, const std::string& source_name,
             std::span<const std::string> overrides, const std::filesystem::path& folder,
             const JobLimits& limits) {
  checkUtf8(toml_text, source_name);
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
  job.output.width = static_cast<int>(std::get<std::int64_t>(out.at("width")));
  job.output.height = static_cast<int>(std::get<std::int64_t>(out.at("height")));
  job.output.frames = FrameSet::parse(std::get<std::string>(out.at("frames")));
  job.output.fps = std::get<double>(out.at("fps"));
  job.output.pixel = pixelType(std::get<std::string>(out.at("pixel")));
  job.output.channels = channels(std::get<std::string>(out.at("channels")));
  job.output.compression = compression(std::get<std::string>(out.at("compression")));
  job.output.zip_level = static_cast<int>(std::get<std::int64_t>(out.at("zip_level")));
  job.output.derivatives = std::get<bool>(out.at("derivatives"));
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
  // cppcheck-suppress containerOutOfBounds ; read() appends the root's table before any other
  Resolved& pat = pattern_tables.front().values;
  try {
    job.pattern.ramp =
        makeRamp(std::get<std::string>(pat.at("ramp")), std::get<Matrix>(pat.at("ramp_stops")),
                 std::get<std::string>(pat.at("ramp_interpolation")),
                 std::get<double>(pat.at("ramp_period")), "pattern.");
    setBackground(job.pattern.ramp, std::get<Matrix>(pat.at("background")), "pattern.");
  } catch (const JobError& error) {
    const std::string key = error.key().substr(std::string_view("pattern.").size());
    const TomlValue* at = pattern_table != nullptr && pattern_table->contains(key)
                              ? &pattern_table->at(key)
                              : nullptr;
    throw JobError(at != nullptr ? whereOf(*at) : source_name, error.key(), error.message());
  }
  job.pattern.frequency = std::get<double>(pat.at("frequency"));
  placeImages(job.pattern.root, job.pattern.frequency);
  job.pattern.offset = axesOf(pat.at("offset"), 0.0);
  job.pattern.velocity = axesOf(pat.at("velocity"), 0.0);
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

Job loadJob(const std::filesystem::path& file, std::span<const std::string> overrides,
            const JobLimits& limits) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) {
    throw JobError("", file.string(), "cannot read the job file (missing or unreadable)");
  }
  std::ostringstream text;
  text << stream.rdbuf();
  return parseJob(text.str(), file.string(), overrides, file.parent_path(), limits);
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
                   fmt::format("the folder '{}' is not writable ({})", existing.string(),
                               std::strerror(errno)));
  }
  if (std::filesystem::is_directory(first, error)) {
    throw JobError(job.source, "output.path",
                   fmt::format("'{}' is a folder, not a file name", first.string()));
  }
}

}  // namespace noisefarm
