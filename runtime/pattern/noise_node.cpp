// SPDX-License-Identifier: Apache-2.0
// Noise nodes: a registry noise with its seed, period and parameters, called with them as
// literals (and its seeded tables as __constant arrays).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "noisefarm/error.h"
#include "pattern/node_type.h"
#include "pattern/source_writer.h"

namespace noisefarm {
namespace {

using detail::Affine;
using detail::clLiteral;
using detail::floatLiteral;
using detail::kAxisNames;
using detail::normalization;
using detail::SourceWriter;
using detail::swizzle;
using detail::vectorType;

constexpr int kMaxPeriod = 1 << 24;
constexpr int kMinFieldWidth = 4, kMaxFieldWidth = 1 << 16;

// The name of the noise's seeded permutation table, defined here.
std::string permutation(const NoiseSpec& spec, const std::string& name, SourceWriter& writer) {
  writer.define(fmt::format("__constant uchar {}_perm[{}] = {{{}}};\n", name, kPermutationTableSize,
                            fmt::join(permutationTable(spec.seed), ",")));
  return name + "_perm";
}

// The noise's lane form: its value alone (lanes render values, never gradients).
std::string writeLaneNoise(const NoiseSpec& spec, const std::string& name, SourceWriter& writer) {
  const NoiseInfo& noise = *spec.noise;
  const int dims = spec.dimensions;
  std::vector<std::string> args;
  args.reserve(3 * static_cast<std::size_t>(dims) + 1 + noise.params.size());
  for (int a = 0; a < dims; ++a) args.push_back(fmt::format("p.cell_{}", kAxisNames[a]));
  for (int a = 0; a < dims; ++a) args.push_back(fmt::format("p.frac_{}", kAxisNames[a]));
  args.push_back(fmt::format("{}u", spec.seed));
  if (noise.uses_permutation) args.push_back(permutation(spec, name, writer));
  if (noise.tileable) {
    for (int a = 0; a < dims; ++a) args.push_back(std::to_string(spec.period[a]));
  }
  for (const KeySpec& param : noise.params) {
    args.push_back(clLiteral(param, spec.params.at(param.name)));
  }
  for (int a = 0; a < dims; ++a) args.push_back(fmt::format("&g[{}]", a));
  const Affine normal = normalization(spec.normalize, noise.range(dims, spec.params));
  writer.define(
      fmt::format("// {} noise, {}D, seed {}, over lanes\n"
                  "NF_INLINE nf_lf {}(nf_lpoint p, nf_context ctx) {{\n"
                  "  nf_lf g[{}];\n"
                  "  nf_lf v = {}{}_lanes({});\n"
                  "  return (v + {}) * {};\n"
                  "}}\n",
                  noise.name, dims, spec.seed, name, dims, noise.function, dims,
                  fmt::join(args, ", "), floatLiteral(normal.shift), floatLiteral(normal.scale)));
  return name;
}

// A noise's function: its value (normalised when asked) and noise-space gradient.
std::string writeNoise(const NoiseSpec& spec, SourceWriter& writer) {
  const NoiseInfo& noise = *spec.noise;
  const int dims = spec.dimensions;
  std::string name = writer.newFunctionName();
  writer.include(noise.source);
  if (writer.lanes() > 1) return writeLaneNoise(spec, name, writer);
  std::string call = fmt::format("{}{}(cell{}, frac{}, {}u", noise.function, dims, swizzle(dims),
                                 swizzle(dims), spec.seed);
  if (noise.uses_permutation) call += ", " + permutation(spec, name, writer);
  if (noise.uses_gradients) {
    std::vector<std::string> vectors;
    const std::vector<float> table = gradientTable(dims, spec.seed);
    for (std::size_t i = 0; i < table.size(); i += dims) {
      std::vector<std::string> components;
      components.reserve(static_cast<std::size_t>(dims));
      for (int a = 0; a < dims; ++a) components.push_back(floatLiteral(table[i + a]));
      vectors.push_back(dims == 1 ? components[0]
                                  : fmt::format("({})({})", vectorType("float", dims),
                                                fmt::join(components, ", ")));
    }
    writer.define(fmt::format("__constant {} {}_gradients[256] = {{{}}};\n",
                              vectorType("float", dims), name, fmt::join(vectors, ",\n  ")));
    call += fmt::format(", {}_gradients", name);
  }
  if (noise.tileable) {
    const std::vector<int> period(spec.period.begin(), spec.period.begin() + dims);
    call += dims == 1 ? fmt::format(", {}", period[0])
                      : fmt::format(", (int{})({})", dims, fmt::join(period, ", "));
  }
  for (const KeySpec& param : noise.params) {
    call += ", " + clLiteral(param, spec.params.at(param.name));
  }
  call += ", &g)";
  const Affine normal = normalization(spec.normalize, spec.noise->range(dims, spec.params));
  const std::string zeros[] = {"", ", 0.0f, 0.0f, 0.0f", ", 0.0f, 0.0f", ", 0.0f", ""};
  writer.define(fmt::format(
      "// {} noise, {}D, seed {}\n"
      "NF_INLINE float {}(int4 cell, float4 frac, float4* gradient, nf_context ctx) {{\n"
      "  {} g;\n"
      "  float v = {};\n"
      "  *gradient = (float4)(g{}) * {};\n"
      "  return (v + {}) * {};\n"
      "}}\n",
      noise.name, dims, spec.seed, name, vectorType("float", dims), call, zeros[dims],
      floatLiteral(normal.scale), floatLiteral(normal.shift), floatLiteral(normal.scale)));
  return name;
}

// A whole-image noise below the root: its field (computed into the pattern's texels by its
// stage before each frame's pointwise pass), sampled bilinearly; its kernel file brings the
// stage's kernels into the program.
std::string writeField(const PatternNode& node, SourceWriter& writer) {
  const NoiseSpec& spec = node.noise;
  writer.include(spec.noise->source);
  return writeImageSampler(
      node, fmt::format("{} noise's field, seed {}", spec.noise->name, spec.seed),
      normalization(spec.normalize, spec.noise->range(spec.dimensions, spec.params)), writer);
}

class NoiseNodes final : public NodeType {
 public:
  std::vector<std::string> names() const override {
    std::vector<std::string> names;
    for (const NoiseInfo& noise : noiseRegistry()) names.push_back(noise.name);
    return names;
  }
  const std::string& name(const PatternNode& node) const override { return node.noise.noise->name; }
  std::vector<KeySpec> keys(const std::string& type) const override {
    return noiseKeys(*findNoise(type));
  }

  void read(PatternNode& node, const std::string& type, std::map<std::string, Value>& values,
            const NodeReading& reading) const override {
    const NoiseInfo& noise = *findNoise(type);
    const bool root = reading.path == "pattern";
    // Below the root, a whole-image noise is a 2D field its parent samples at (x, y).
    const bool field = noise.wholeImage() && !root;
    if (field ? reading.dimensions == 1 : !noise.supports(reading.dimensions)) {
      throw JobError(reading.type_where, "pattern.dimensions",
                     field ? fmt::format("{} noise ([{}]) below the root is a 2D field, sampled "
                                         "at (x, y): the pattern must have 2 to 4 dimensions, "
                                         "got 1",
                                         noise.name, reading.path)
                           : fmt::format("{} noise{} has dimensions {}, got {}", noise.name,
                                         root ? "" : fmt::format(" ([{}])", reading.path),
                                         noise.dimensionsText(), reading.dimensions));
    }
    node.noise =
        makeNoiseSpec(noise, field ? 2 : reading.dimensions, reading.seed, values, reading.place);
    if (root && node.noise.field_width != 0) {
      throw reading.place.error("field_width",
                                fmt::format("{} noise at the root is computed on the frame's "
                                            "pixels; a field's width applies below the root",
                                            noise.name));
    }
    const auto& period = node.noise.period;
    values["period"] = std::vector<double>(period.begin(), period.end());
  }

  Range range(const PatternNode& node, double) const override { return node.noise.range(); }
  Range displayRange(const PatternNode& node, double) const override {
    return node.noise.displayRange();
  }
  bool hasLaneForm(const PatternNode& node) const override {
    const std::vector<int>& dims = node.noise.noise->lane_dimensions;
    return std::find(dims.begin(), dims.end(), node.noise.dimensions) != dims.end();
  }
  int laneVectors(const PatternNode& node) const override { return node.noise.noise->lane_vectors; }
  std::vector<PatternKeys> schema() const override {
    // The keys every noise takes once, then each noise's own.
    std::vector<PatternKeys> sections = {
        {fmt::format("[pattern] keys of every noise (type = {})", noiseNamesText()),
         commonNoiseKeys()}};
    std::string whole_image;
    for (const NoiseInfo& noise : noiseRegistry()) {
      if (noise.wholeImage()) whole_image += (whole_image.empty() ? "" : " | ") + noise.name;
    }
    sections.push_back(
        {fmt::format("[pattern] keys of every whole-image noise (type = {})", whole_image),
         wholeImageKeys()});
    for (const NoiseInfo& noise : noiseRegistry()) {
      if (noise.params.empty()) continue;
      sections.push_back({typeKeysTitle(*this, noise.name), noise.params});
    }
    return sections;
  }
  std::string write(const PatternNode& node, SourceWriter& writer) const override {
    if (node.wholeImage()) return writeField(node, writer);
    return writeNoise(node.noise, writer);
  }
};

}  // namespace

const NodeType& noiseNodeType() {
  static const NoiseNodes kType;
  return kType;
}

namespace {

// The noises that can tile, as `period` names them.
std::string tileableNames() {
  std::string names;
  for (const NoiseInfo& noise : noiseRegistry()) {
    if (noise.tileable) names += (names.empty() ? "" : " | ") + noise.name;
  }
  return names;
}

}  // namespace

std::vector<KeySpec> commonNoiseKeys() {
  return {
      keys::integers("period", {0, 0, 0, 0}, 0, kMaxPeriod, 4,
                     "lattice cells after which the noise repeats, per axis x, y, z, w (0, or an "
                     "axis left out: never), at most one entry a dimension; a period in z with a "
                     "velocity along z loops the animation; the noises that tile: " +
                         tileableNames()),
      keys::flag("normalize", false, "map the noise's documented range onto [-1, 1]"),
  };
}

std::vector<KeySpec> wholeImageKeys() {
  return {keys::integer("field_width", 0, 0, kMaxFieldWidth,
                        "below the root: the texels across its field (0: one a pixel of the "
                        "frame; fewer make its features larger, read bilinearly; at least 4), "
                        "its height as the frame's aspect; at the root 0")};
}

std::vector<KeySpec> noiseKeys(const NoiseInfo& noise) {
  std::vector<KeySpec> keys = commonNoiseKeys();
  if (noise.wholeImage()) {
    const std::vector<KeySpec> field = wholeImageKeys();
    keys.insert(keys.end(), field.begin(), field.end());
  }
  keys.insert(keys.end(), noise.params.begin(), noise.params.end());
  return keys;
}

Range NoiseSpec::range() const {
  if (normalize) return {-1.0f, 1.0f};
  return noise->range(dimensions, params);
}

Range NoiseSpec::displayRange() const {
  if (!noise->display_range) return range();
  const Range display = noise->display_range(dimensions, params);
  return normalize ? detail::normalizedDisplay(display, noise->range(dimensions, params)) : display;
}

NoiseSpec makeNoiseSpec(const NoiseInfo& noise, int dimensions, std::uint32_t seed,
                        const std::map<std::string, Value>& values, const KeyPlace& place) {
  if (!noise.supports(dimensions)) {
    throw place.error("dimensions", fmt::format("{} noise has dimensions {}, got {}", noise.name,
                                                noise.dimensionsText(), dimensions));
  }
  NoiseSpec spec;
  spec.noise = &noise;
  spec.dimensions = dimensions;
  spec.seed = seed;
  auto value = [&](const KeySpec& key) -> const Value& {
    auto it = values.find(key.name);
    return it == values.end() ? key.default_value : it->second;
  };
  for (const KeySpec& key : noise.params) spec.params[key.name] = value(key);
  const std::vector<KeySpec> common = commonNoiseKeys();
  const auto& period = std::get<std::vector<double>>(value(common[0]));
  std::copy(period.begin(), period.end(), spec.period.begin());
  const bool periodic =
      std::any_of(spec.period.begin(), spec.period.end(), [](int p) { return p; });
  if (periodic && !noise.tileable) {
    throw place.error("period", fmt::format("{} noise cannot tile; the noises that tile: {}",
                                            noise.name, tileableNames()));
  }
  if (periodic && static_cast<int>(period.size()) > dimensions) {
    throw place.error("period", fmt::format("{} entries for {}D noise", period.size(), dimensions));
  }
  spec.normalize = std::get<bool>(value(common[1]));
  if (noise.wholeImage()) {
    spec.field_width = static_cast<int>(std::get<std::int64_t>(value(wholeImageKeys()[0])));
    if (spec.field_width > 0 && spec.field_width < kMinFieldWidth) {
      throw place.error("field_width", fmt::format("must be 0 or at least {}, got {}",
                                                   kMinFieldWidth, spec.field_width));
    }
  }
  if (noise.check) noise.check(spec.params, place);
  return spec;
}

PatternNode noiseNode(const NoiseSpec& spec) {
  PatternNode node;
  node.kind = findNodeType(spec.noise->name);
  node.noise = spec;
  node.dims = spec.dimensions;
  return node;
}

const NoiseInfo& noiseForOption(const std::string& name) {
  const NoiseInfo* noise = findNoise(name);
  if (noise == nullptr) {
    throw JobError("", "--noise",
                   fmt::format("unknown noise '{}': must be {}", name, noiseNamesText()));
  }
  return *noise;
}

NoiseSpec parseNoiseSpec(const std::string& name, int dimensions, std::uint32_t seed,
                         const std::map<std::string, std::string>& params) {
  const NoiseInfo* noise = &noiseForOption(name);
  const std::vector<KeySpec> keys = noiseKeys(*noise);
  std::map<std::string, Value> values;
  for (const auto& [key, text] : params) {
    auto spec = std::find_if(keys.begin(), keys.end(),
                             [&key = key](const KeySpec& k) { return k.name == key; });
    if (spec == keys.end()) {
      std::string known;
      for (const KeySpec& k : keys) known += (known.empty() ? "" : " | ") + k.name;
      throw JobError("", "--param " + key,
                     fmt::format("{} noise has no parameter '{}'; it takes {}", name, key, known));
    }
    values[key] = parseValueText(*spec, text, "--param " + key, "");
  }
  return makeNoiseSpec(*noise, dimensions, seed, values, {.prefix = "--param "});
}

}  // namespace noisefarm
