// SPDX-License-Identifier: Apache-2.0
// The OpenCL source of a pattern as the node kinds write it: the includes (each once), then one
// function a node, children first, its constants as literals and __constant tables. The
// mathematics is in kernels/; the functions written here call it with those constants.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "noisefarm/pattern.h"

namespace noisefarm::detail {

// The axes' names in OpenCL C: components and nf_lpoint's members.
inline constexpr std::array<char, 4> kAxisNames = {'x', 'y', 'z', 'w'};

// ".xy" for 2: the components of a float4 a noise of `dimensions` takes.
const char* swizzle(int dimensions);
// "float3" for 3, "float" for 1.
std::string vectorType(const char* scalar, int dimensions);
// A float literal OpenCL C accepts: "2.0f", not "2f".
std::string floatLiteral(double value);
// "(float4)(a, b, c, d)".
std::string float4Literal(const std::array<double, 4>& v);
// A parameter value as an OpenCL C literal: enumerated strings become their index.
std::string clLiteral(const KeySpec& spec, const Value& value);

// Normalisation: (v + shift) * scale maps a range onto [-1, 1]; identity when not asked.
struct Affine {
  double shift = 0.0;
  double scale = 1.0;
};
Affine normalization(bool normalize, Range range);
// A display range after the normalisation that maps `own` onto [-1, 1].
Range normalizedDisplay(Range display, Range own);

// A scale as kernels/common/point.h takes it: a 32.32 fixed-point number's whole and low words,
// and the float, as OpenCL literals.
struct FixedScale {
  std::string whole, low, scale;
};
FixedScale fixedScale(double scale);

// An image's texels and placement as the generated code reads them: `point` declares float2 p,
// the point relative to the image's top-left corner (split, so the image is as precise far from
// the origin), and texel (i, j)'s centre is at u = p.x * su - 0.5 = i, v = p.y * sv - 0.5 = j;
// `texels` are nf_image_bilinear's first four arguments.
struct ImagePlacement {
  std::string point, texels, su, sv;
};

class SourceWriter {
 public:
  // lanes > 1: the lane forms of the nodes (hasLaneForm), NF_LANES pixels a call.
  SourceWriter(double footprint, int lanes) : footprint_(footprint), lanes_(lanes) {}

  // Writes the node's function (its kind's NodeType::write) and returns its name.
  std::string node(const PatternNode& node);
  // The same for `child`, evaluated at `scale` times its parent's points: a pixel spans that
  // much more of it, and its auto octaves follow.
  std::string scaledChild(const PatternNode& child, double scale);

  void include(const std::string& file);
  // Appends definitions (a node's function, its tables) to the source.
  void define(const std::string& text) { body_ += text; }
  // A name for the next node's OpenCL function.
  std::string newFunctionName() { return "nf_node_" + std::to_string(count_++); }
  // Where `spec`'s image is among the texels the program reads (patternImages' order).
  ImagePlacement placement(const ImageSpec& spec);

  double footprint() const { return footprint_; }  // noise-space units a pixel spans here
  int lanes() const { return lanes_; }
  std::string source() const;

 private:
  double footprint_;
  int lanes_;
  int count_ = 0;
  std::vector<const InputImage*> images_;  // as patternImages() packs them
  std::vector<std::string> includes_;
  std::string body_;
};

}  // namespace noisefarm::detail
