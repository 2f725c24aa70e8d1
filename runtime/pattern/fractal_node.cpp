// SPDX-License-Identifier: Apache-2.0
// Fractal nodes: octaves of a basis node, their scales, offsets and amplitudes as __constant
// tables and one loop over them (kernels/fractal/fractal.cl accumulates).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "common/hash.h"
#include "noisefarm/error.h"
#include "pattern/node_type.h"
#include "pattern/source_writer.h"

namespace noisefarm {
namespace {

using detail::Affine;
using detail::clLiteral;
using detail::FixedScale;
using detail::fixedScale;
using detail::floatLiteral;
using detail::normalization;
using detail::SourceWriter;

// Octave i's offset along `axis` is h / 2^20 with this hash: in [0, 4096), exact in float.
std::uint32_t octaveOffsetHash(std::uint32_t octave, std::uint32_t axis, std::uint32_t seed) {
  return nf_hash_u32(octave + nf_hash_u32(axis + nf_hash_u32(seed)));
}

// The most octaves whose scale lacunarity^(octaves - 1) stays below 2^31 (the octave point's
// fixed-point scale), at most 16.
double maxOctaves(double lacunarity) {
  return std::min(16.0, std::floor(31.0 / std::log2(lacunarity)) + 1.0);
}

// The fractal's range before its own normalisation.
Range ownRange(const PatternNode& node, double footprint) {
  const FractalSpec& fractal = node.fractal;
  const std::vector<double> a = fractal.amplitudes(fractal.octaveCount(footprint, node.path));
  return fractal.fractal->range(node.children.front().range(footprint), a, fractal.params);
}

std::string writeFractal(const PatternNode& node, SourceWriter& writer) {
  const FractalSpec& spec = node.fractal;
  const std::string child = writer.node(node.children.front());
  std::string name = writer.newFunctionName();
  writer.include("fractal/fractal.cl");
  const std::vector<double> amplitudes =
      spec.amplitudes(spec.octaveCount(writer.footprint(), node.path));
  std::string params;
  for (std::size_t i = 0; i < 2; ++i) {
    params += ", " + (i < spec.fractal->params.size()
                          ? clLiteral(spec.fractal->params[i],
                                      spec.params.at(spec.fractal->params[i].name))
                          : std::string("0.0f"));
  }
  // The octaves' constants as tables, which NF_FRACTAL_NODE loops over.
  std::vector<std::string> wholes, lows, scales, cells, fracs, weights;
  for (std::size_t i = 0; i < amplitudes.size(); ++i) {
    const FixedScale scale = fixedScale(std::pow(spec.lacunarity, static_cast<double>(i)));
    std::array<std::uint32_t, 4> offset_cell{};
    std::array<std::string, 4> offset_frac{"0.0f", "0.0f", "0.0f", "0.0f"};
    if (i > 0) {
      for (std::uint32_t axis = 0; axis < 4; ++axis) {
        const std::uint32_t h = octaveOffsetHash(static_cast<std::uint32_t>(i), axis, spec.seed);
        offset_cell[axis] = h >> 20;
        offset_frac[axis] = floatLiteral((h & 0xfffffu) * 0x1p-20);
      }
    }
    wholes.push_back(scale.whole);
    lows.push_back(scale.low);
    scales.push_back(scale.scale);
    cells.push_back(fmt::format("(int4)({})", fmt::join(offset_cell, ", ")));
    fracs.push_back(fmt::format("(float4)({})", fmt::join(offset_frac, ", ")));
    weights.push_back(floatLiteral(amplitudes[i]));
  }
  const std::size_t n = amplitudes.size();
  writer.define(
      fmt::format("__constant uint {0}_whole[{1}] = {{{2}}};\n"
                  "__constant uint {0}_low[{1}] = {{{3}}};\n"
                  "__constant float {0}_scale[{1}] = {{{4}}};\n"
                  "__constant int4 {0}_offset_cell[{1}] = {{{5}}};\n"
                  "__constant float4 {0}_offset_frac[{1}] = {{{6}}};\n"
                  "__constant float {0}_amplitude[{1}] = {{{7}}};\n",
                  name, n, fmt::join(wholes, ", "), fmt::join(lows, ", "), fmt::join(scales, ", "),
                  fmt::join(cells, ", "), fmt::join(fracs, ", "), fmt::join(weights, ", ")));
  const Affine normal = normalization(spec.normalize, ownRange(node, writer.footprint()));
  writer.define(fmt::format("// {}: {} octaves of {}, lacunarity {}, gain {}{}\n", node.path, n,
                            child, spec.lacunarity, spec.gain,
                            writer.lanes() > 1 ? ", over lanes" : ""));
  writer.define(fmt::format("{}({}, {}, {}, {}{}, {}, {})\n",
                            writer.lanes() > 1 ? "NF_FRACTAL_LANES_NODE" : "NF_FRACTAL_NODE", name,
                            child, n, spec.fractal->accumulator, params, floatLiteral(normal.shift),
                            floatLiteral(normal.scale)));
  return name;
}

class FractalNodes final : public NodeType {
 public:
  std::vector<std::string> names() const override {
    std::vector<std::string> names;
    for (const FractalInfo& fractal : fractalRegistry()) names.push_back(fractal.name);
    return names;
  }
  const std::string& name(const PatternNode& node) const override {
    return node.fractal.fractal->name;
  }
  std::vector<KeySpec> keys(const std::string& type) const override {
    return fractalKeys(*findFractal(type));
  }
  std::vector<ChildSlot> childSlots(const std::string&,
                                    const std::string& default_basis) const override {
    return {{"noise", default_basis.empty() ? kDefaultBasis : default_basis}};
  }
  void read(PatternNode& node, const std::string& type, std::map<std::string, Value>& values,
            const NodeReading& reading) const override {
    node.fractal = makeFractalSpec(*findFractal(type), reading.seed, values, reading.place);
  }

  Range range(const PatternNode& node, double footprint) const override {
    if (node.fractal.normalize) return {-1.0f, 1.0f};
    return ownRange(node, footprint);
  }
  Range displayRange(const PatternNode& node, double footprint) const override {
    const FractalSpec& fractal = node.fractal;
    const FractalInfo& info = *fractal.fractal;
    if (!info.display_range) return range(node, footprint);
    const std::vector<double> a = fractal.amplitudes(fractal.octaveCount(footprint, node.path));
    const Range display =
        info.display_range(node.children.front().displayRange(footprint), a, fractal.params);
    return fractal.normalize ? detail::normalizedDisplay(display, ownRange(node, footprint))
                             : display;
  }
  double childEvaluations(const PatternNode& node, std::size_t /*child*/) const override {
    // Auto octaves follow the frame: counted at their most.
    return std::ceil(node.fractal.auto_octaves ? maxOctaves(node.fractal.lacunarity)
                                               : node.fractal.octaves);
  }
  bool hasLaneForm(const PatternNode& node) const override {
    return node.children.front().kind->hasLaneForm(node.children.front());
  }
  // Fractals share their keys but for a few of their own.
  std::vector<PatternKeys> schema() const override {
    std::vector<PatternKeys> sections = {
        {fmt::format("[pattern] keys of every fractal (type = {}): its basis noise is the child "
                     "table [pattern.noise], any pointwise noise with its keys (default {})",
                     fmt::join(names(), " | "), kDefaultBasis),
         fractalKeys(FractalInfo{})}};
    for (const FractalInfo& fractal : fractalRegistry()) {
      if (fractal.params.empty()) continue;
      sections.push_back(
          {fmt::format("[pattern] keys of type = \"{}\"", fractal.name), fractal.params});
    }
    return sections;
  }
  std::string write(const PatternNode& node, SourceWriter& writer) const override {
    return writeFractal(node, writer);
  }
};

}  // namespace

const NodeType& fractalNodeType() {
  static const FractalNodes kType;
  return kType;
}

FractalSpec makeFractalSpec(const FractalInfo& fractal, std::uint32_t seed,
                            const std::map<std::string, Value>& values, const KeyPlace& place) {
  FractalSpec spec;
  spec.fractal = &fractal;
  spec.seed = seed;
  auto value = [&](const KeySpec& key) -> const Value& {
    auto it = values.find(key.name);
    return it == values.end() ? key.default_value : it->second;
  };
  std::map<std::string, Value> all;
  for (const KeySpec& key : fractalKeys(fractal)) all[key.name] = value(key);
  for (const KeySpec& key : fractal.params) spec.params[key.name] = all.at(key.name);
  spec.lacunarity = std::get<double>(all.at("lacunarity"));
  spec.gain = std::get<double>(all.at("gain"));
  if (const auto* hurst = std::get_if<double>(&all.at("hurst"))) {
    spec.gain = std::pow(spec.lacunarity, -*hurst);
  }
  spec.normalize = std::get<bool>(all.at("normalize"));
  if (const auto* octaves = std::get_if<double>(&all.at("octaves"))) {
    spec.octaves = *octaves;
    if (std::ceil(spec.octaves) > maxOctaves(spec.lacunarity)) {
      throw place.error(
          "octaves", fmt::format("{} octaves at lacunarity {} reach a scale beyond 2^31: at most "
                                 "{} octaves",
                                 spec.octaves, spec.lacunarity, maxOctaves(spec.lacunarity)));
    }
  } else {
    spec.auto_octaves = true;
  }
  return spec;
}

double FractalSpec::octaveCount(double footprint, const std::string& path) const {
  if (!auto_octaves) return octaves;
  if (footprint <= 0) {
    throw JobError("", path + ".octaves",
                   "octaves = \"auto\" needs a frame (its pixels' size in noise space): give a "
                   "number of octaves to sample points");
  }
  // k + 1 octaves, k the smallest integer with lacunarity^-(k+1) < footprint.
  const double k = std::floor(std::log(1.0 / footprint) / std::log(lacunarity));
  return std::clamp(k, 0.0, maxOctaves(lacunarity) - 1.0) + 1.0;
}

std::vector<double> FractalSpec::amplitudes(double octave_count) const {
  std::vector<double> result;
  const int count = static_cast<int>(std::ceil(octave_count));
  result.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) result.push_back(std::pow(gain, i));
  const double fraction = octave_count - std::floor(octave_count);
  if (fraction > 0) result.back() *= fraction;
  return result;
}

}  // namespace noisefarm
