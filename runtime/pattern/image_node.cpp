// SPDX-License-Identifier: Apache-2.0
// Image nodes: an input image placed in noise space, bilinear between its texel centres.
#include <fmt/format.h>

#include <algorithm>

#include "noisefarm/error.h"
#include "pattern/node_type.h"
#include "pattern/source_writer.h"

namespace noisefarm {
namespace {

using detail::Affine;
using detail::floatLiteral;
using detail::ImagePlacement;
using detail::SourceWriter;

// The image node's file, read, and its placement.
ImageSpec readImageNode(const std::map<std::string, Value>& values, const NodeReading& reading) {
  auto text = [&](const char* key) { return std::get<std::string>(values.at(key)); };
  const std::vector<std::string>& channels = imageChannelNames();
  const auto channel = static_cast<ImageChannel>(
      std::find(channels.begin(), channels.end(), text("channel")) - channels.begin());
  const std::filesystem::path file = reading.folder / text("path");
  ImageSpec spec;
  spec.data = std::make_shared<const InputImage>(
      readInputImage(file, channel, reading.max_pixels, reading.place, "path"));
  static const std::vector<std::string> kEdges = {"clamp", "repeat", "mirror"};
  spec.edge = static_cast<ImageSpec::Edge>(std::find(kEdges.begin(), kEdges.end(), text("edge")) -
                                           kEdges.begin());
  const std::array<double, 4> size = axesOf(values.at("size"), 0.0);
  const std::array<double, 4> center = axesOf(values.at("center"), 0.0);
  spec.size = {size[0], size[1]};
  spec.center = {center[0], center[1]};
  return spec;
}

// Bilinear texels at the point's place in the image.
std::string writeImage(const PatternNode& node, SourceWriter& writer) {
  return writeImageSampler(node, fmt::format("the image '{}'", printable(node.image.data->path)),
                           {}, writer);
}

std::vector<KeySpec> imageKeys() {
  return {
      keys::text("path", "the PNG or OpenEXR file, relative to the job file's folder"),
      keys::choice("channel", "luminance", imageChannelNames(),
                   "what the value is: Rec. 709 luminance or one channel, linear light"),
      keys::choice("edge", "clamp", {"clamp", "repeat", "mirror"},
                   "beyond the image: its edge texels, repeated tiles, or mirrored tiles"),
      keys::numbers("size", {0, 0}, 0.0, 1e6, 2,
                    "the noise-space width and height it covers (width 0: the frame's; height "
                    "0: the image's aspect)"),
      keys::numbers("center", {0, 0}, -1e9, 1e9, 2, "the noise-space point of its centre"),
  };
}

class ImageNodes final : public OneTypeNodeType {
 public:
  ImageNodes() : OneTypeNodeType("image") {}
  std::vector<KeySpec> keys(const std::string&) const override { return imageKeys(); }
  void read(PatternNode& node, const std::string&, std::map<std::string, Value>& values,
            const NodeReading& reading) const override {
    node.image = readImageNode(values, reading);
  }
  Range range(const PatternNode&, double) const override {
    return {0.0f, 1.0f};  // what shading shows: an EXR's may exceed it
  }
  std::vector<PatternKeys> schema() const override {
    return {{"[pattern] keys of type = \"image\": an input image", imageKeys()}};
  }
  std::string write(const PatternNode& node, SourceWriter& writer) const override {
    return writeImage(node, writer);
  }
};

}  // namespace

std::string writeImageSampler(const PatternNode& node, const std::string& what,
                              const Affine& normal, SourceWriter& writer) {
  const InputImage& data = *node.image.data;
  const ImagePlacement at = writer.placement(node.image);
  std::string name = writer.newFunctionName();
  writer.define(fmt::format(
      // `what` escaped by the caller: a newline in a file name would end the comment.
      "// {}: {} ({} x {})\n"
      "NF_INLINE float {}(int4 cell, float4 frac, float4* gradient, nf_context ctx) {{\n"
      "{}"
      "  float2 slope;\n"
      "  float v = nf_image_bilinear({}, p.x * {} - 0.5f, p.y * {} - 0.5f, &slope);\n"
      "  *gradient = (float4)(slope.x * {}, slope.y * {}, 0.0f, 0.0f) * {};\n"
      "  return (v + {}) * {};\n"
      "}}\n",
      node.path, what, data.width, data.height, name, at.point, at.texels, at.su, at.sv, at.su,
      at.sv, floatLiteral(normal.scale), floatLiteral(normal.shift), floatLiteral(normal.scale)));
  return name;
}

const NodeType& imageNodeType() {
  static const ImageNodes kType;
  return kType;
}

}  // namespace noisefarm
