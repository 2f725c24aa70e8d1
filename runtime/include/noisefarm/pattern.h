// SPDX-License-Identifier: Apache-2.0
// A pattern: the tree of nodes a job renders (basis noises, fractal sums of them), and the
// OpenCL program generated from it, with the tree's structure and constants fixed at build
// time: no kernel interprets the tree or branches on its parameters per pixel.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "noisefarm/fractal_registry.h"
#include "noisefarm/function_registry.h"
#include "noisefarm/input_image.h"
#include "noisefarm/material_registry.h"
#include "noisefarm/noise_registry.h"
#include "noisefarm/ramp.h"
#include "noisefarm/schema.h"

namespace noisefarm {

// One basis noise with its seed and parameters, validated against the registry.
struct NoiseSpec {
  const NoiseInfo* noise = nullptr;
  int dimensions = 3;
  std::uint32_t seed = 0;
  std::array<int, 4> period{};          // per axis; 0: not periodic
  bool normalize = false;               // map the documented range onto [-1, 1]
  int field_width = 0;                  // a whole-image child's texels across; 0: the frame's
  std::map<std::string, Value> params;  // every parameter of the noise, defaults filled in

  // The documented range of the output, after normalisation.
  Range range() const;
  // The part of it shading maps onto black..white, after normalisation.
  Range displayRange() const;
};

// A fractal sum of a basis noise, validated against the fractal registry.
struct FractalSpec {
  const FractalInfo* fractal = nullptr;
  std::uint32_t seed = 0;
  double octaves = 6;  // at most 16; a fraction fades the last octave in
  bool auto_octaves = false;
  double lacunarity = 2;
  double gain = 0.5;  // after `hurst`
  bool normalize = false;
  std::map<std::string, Value> params;  // its own parameters, defaults filled in

  // The octaves summed when a pixel spans `footprint` noise-space units (auto octaves; 0: no
  // frame). Throws JobError naming `path`.octaves for auto octaves without a frame.
  double octaveCount(double footprint, const std::string& path) const;
  // Octave i's amplitude gain^i, the last one scaled by the fractional part of the count.
  std::vector<double> amplitudes(double octave_count) const;
};

// A domain warp: source(p_depth), p_0 = p, p_(k+1) = p + strength * t(scale p_k), t the
// displacement node evaluated once per axis at decorrelated offsets.
struct WarpSpec {
  std::array<double, 4> strength{};  // per axis
  double scale = 1.0;
  int depth = 1;
};

// The modulating form f(alpha p + beta t(gamma p)), f an explicit function and t scalar.
struct ModulateSpec {
  const FunctionInfo* function = nullptr;
  std::array<double, 4> alpha{}, beta{}, gamma{};  // per axis
};

// An input image placed in noise space: bilinear between its texel centres, and beyond its
// edges by `edge`.
struct ImageSpec {
  enum class Edge { kClamp, kRepeat, kMirror };
  std::shared_ptr<const InputImage> data;
  Edge edge = Edge::kClamp;
  std::array<double, 2> size{};    // the noise-space width and height it covers
  std::array<double, 2> center{};  // the noise-space point its centre is at
};

// A kind of node (noise, fractal, function, warp, modulate, material, image): its keys,
// children, ranges and code (runtime/pattern/node_type.h; opaque outside the library).
class NodeType;

// A node of the pattern tree. Children by kind: a fractal's {basis noise}, a warp's {source,
// displacement}, a modulation's {turbulence}, a material's {its field}.
struct PatternNode {
  std::string path = "pattern";  // where the node is in the job, for errors
  const NodeType* kind = nullptr;
  int dims = 3;                            // the pattern's dimensions, shared by every node
  NoiseSpec noise;                         // a noise
  FractalSpec fractal;                     // a fractal
  const FunctionInfo* function = nullptr;  // a function
  WarpSpec warp;                           // a warp
  ModulateSpec modulate;                   // a modulation
  ImageSpec image;                         // an image, a fire's mask, a whole-image child's field
  const MaterialInfo* material = nullptr;  // a material
  std::map<std::string, Value> params;     // a material's or blend's settings, defaults filled in
  std::vector<PatternNode> children;

  int dimensions() const { return dims; }
  const std::string& type() const;  // its `type` in the job
  bool wholeImage() const { return noise.noise != nullptr && noise.noise->wholeImage(); }
  // The documented range and the display range of the node's output, for a frame whose pixels
  // span `footprint` noise-space units (which auto octaves depend on).
  Range range(double footprint) const;
  Range displayRange(double footprint) const;
  // The nodes evaluated for one sample, each as often as its parents evaluate it (nested warps
  // and fractals multiply): what a job's pattern is bounded by (kMaxPatternCost).
  double cost() const;
};

// The most node evaluations a pattern may take a sample. The examples take 7 to 38; a 16-octave
// fractal of a 3D warp by a 16-octave displacement, 848; twenty warps each displacing the next,
// 10^10. The kernels inline every evaluation, so PoCL's compile time grows with it too (about
// 0.1 s each): the limit keeps a job within minutes.
inline constexpr double kMaxPatternCost = 1024;

// The basis of a fractal whose [.noise] table does not say: the hashed perlin, which PoCL
// vectorises (perlin-improved, the table-exact one, gathers from its table per corner).
inline constexpr const char* kDefaultBasis = "perlin";

struct ChildSlot {
  std::string name;
  std::string default_type;
  std::string default_basis;  // when the default is a fractal: its basis, if not the usual
};
// The child tables of a node of `type` (none for a type no kind has). A fractal's basis
// defaults to `default_basis` when one is given (its parent's choice, as fire's simplex).
std::vector<ChildSlot> childSlots(const std::string& type, const std::string& default_basis = "");

// A section of `noisefarm schema` and docs/jobs.md: the keys of a node type (or of the types
// that share them), with a title saying which and what child tables they have.
struct PatternKeys {
  std::string title;
  std::vector<KeySpec> keys;
};
// Every node kind's, in the order of `type`'s allowed values.
std::vector<PatternKeys> patternKeys();

// The keys every noise takes besides its own parameters (`period`, `normalize`).
std::vector<KeySpec> commonNoiseKeys();

// The keys whole-image noises take besides those (`field_width`).
std::vector<KeySpec> wholeImageKeys();

// The common keys (and a whole-image noise's) followed by the noise's own.
std::vector<KeySpec> noiseKeys(const NoiseInfo& noise);

// Builds a spec from validated values of noiseKeys(noise) (missing ones take their defaults)
// and checks what depends on the noise and dimension. `place` names the keys in errors
// ("pattern." or "--param "). Throws JobError.
NoiseSpec makeNoiseSpec(const NoiseInfo& noise, int dimensions, std::uint32_t seed,
                        const std::map<std::string, Value>& values, const KeyPlace& place);

// Builds a fractal from validated values of fractalKeys(fractal) (missing ones take their
// defaults), `place` naming the keys in errors. Throws JobError.
FractalSpec makeFractalSpec(const FractalInfo& fractal, std::uint32_t seed,
                            const std::map<std::string, Value>& values, const KeyPlace& place);

// The input images of a pattern, in the order they are packed into the one buffer its program
// reads them from (depth first, children before their parent).
std::vector<const InputImage*> patternImages(const PatternNode& root);

// The whole-image noises below the root, each once, in the order patternImages holds their
// fields (ImageSpec::data, whose texels their stages compute on the device before each frame's
// pointwise pass). A pattern with any can only be rendered in frames, not sampled at points.
std::vector<const PatternNode*> patternFields(const PatternNode& root);

// The node of a basis noise alone.
PatternNode noiseNode(const NoiseSpec& spec);

// The noise named on the command line (`--noise`); throws JobError listing the names.
const NoiseInfo& noiseForOption(const std::string& name);

// The same from command-line text: the noise by name, values as "key" -> "text".
NoiseSpec parseNoiseSpec(const std::string& name, int dimensions, std::uint32_t seed,
                         const std::map<std::string, std::string>& params);

// The generated OpenCL source (before includes are resolved): nf_normalize and nf_shade with the
// frame passes of kernels/frame.cl, and for a pointwise pattern one function per node, nf_value
// (the root's value with its gradient) and the entry points of kernels/render.cl, which take the
// texels of patternImages(root) one after another. A whole-image
// noise's kernel file brings its own. `footprint`: noise-space units a pixel spans (0: none);
// `ramp`: what nf_shade colours with (none: grey).
// `lanes` > 1: the program of the renderer's value pass, NF_LANES = lanes pixels a work-item
// (kernels/common/lanes.h); only for patterns whose patternLanes is that.
// `loop` > 0: the root moves with `velocity` (noise-space units a second) and repeats every
// `loop` frames, three copies blended (PatternSettings::loop); the frame's points stay put.
struct PatternLoop {
  int loop = 0;
  std::array<double, 4> velocity{};
};
std::string generatePatternSource(const PatternNode& root, double footprint,
                                  const Ramp* ramp = nullptr, int lanes = 1,
                                  const PatternLoop& loop = {});

// The pixels a work-item of the value pass evaluates on a device that takes `device_lanes` of
// them (DeviceInfo::lanes): those when every node of the pattern has a lane form (noises in
// their lane_dimensions, fractals of them), else 1.
int patternLanes(const PatternNode& root, int device_lanes);

// The vectors of those lanes a work-item evaluates: the noise's lane_vectors where the pattern
// is a noise alone, 1 under a fractal (its octaves' code already fills the registers).
int patternLaneVectors(const PatternNode& root);

// The table noises with a permutation use: Ken Perlin's published permutation, repeated, for
// seed 0 (a Fisher-Yates shuffle of it driven by nf_hash_u32 otherwise), then those 512 values
// mod 12 (Gustavson's permMod12, simplex's gradient index).
inline constexpr std::size_t kPermutationTableSize = 1024;
std::array<std::uint8_t, kPermutationTableSize> permutationTable(std::uint32_t seed);

// The 256 unit gradients of perlin-classic in `dimensions` (1 to 4), `dimensions` floats each,
// uniformly distributed on the sphere (see docs/noise.md for the construction).
std::vector<float> gradientTable(int dimensions, std::uint32_t seed);

}  // namespace noisefarm
