// A pattern: the tree of nodes a job renders (for now a basis noise), and the OpenCL program
// generated from it, with the tree's structure and constants fixed at build time.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "noisefarm/noise_registry.h"
#include "noisefarm/schema.h"

namespace noisefarm {

// One basis noise with its seed and parameters, validated against the registry.
struct NoiseSpec {
  const NoiseInfo* noise = nullptr;
  int dimensions = 3;
  std::uint32_t seed = 0;
  std::array<int, 4> period{};          // per axis; 0: not periodic
  bool normalize = false;               // map the documented range onto [-1, 1]
  std::map<std::string, Value> params;  // every parameter of the noise, defaults filled in

  // The documented range of the output, after normalisation.
  Range range() const;
  // The part of it shading maps onto black..white, after normalisation.
  Range displayRange() const;
};

// The keys every noise takes besides its own parameters (`period`, `normalize`).
std::vector<KeySpec> commonNoiseKeys();

// The common keys followed by the noise's own.
std::vector<KeySpec> noiseKeys(const NoiseInfo& noise);

// Builds a spec from validated values of noiseKeys(noise) (missing ones take their defaults)
// and checks what depends on the noise and dimension. `prefix` names the keys in errors
// ("pattern." or "--param "). Throws JobError.
NoiseSpec makeNoiseSpec(const NoiseInfo& noise, int dimensions, std::uint32_t seed,
                        const std::map<std::string, Value>& values, const std::string& prefix);

// The noise named on the command line (`--noise`); throws JobError listing the names.
const NoiseInfo& noiseForOption(const std::string& name);

// The same from command-line text: the noise by name, values as "key" -> "text".
NoiseSpec parseNoiseSpec(const std::string& name, int dimensions, std::uint32_t seed,
                         const std::map<std::string, std::string>& params);

// The generated OpenCL source (before includes are resolved): nf_normalize and nf_shade with the
// frame passes of kernels/frame.cl, and for a pointwise noise nf_value (with its gradient) and
// the entry points of kernels/render.cl. A whole-image noise's kernel file brings its own.
std::string generatePatternSource(const NoiseSpec& spec);

// The 512-entry table used by noises with a permutation: Ken Perlin's published permutation,
// repeated, for seed 0; a Fisher-Yates shuffle of it driven by nf_hash_u32 otherwise.
std::array<std::uint8_t, 512> permutationTable(std::uint32_t seed);

// The 256 unit gradients of perlin-classic in `dimensions` (1 to 4), `dimensions` floats each,
// uniformly distributed on the sphere (see docs/noise.md for the construction).
std::vector<float> gradientTable(int dimensions, std::uint32_t seed);

}  // namespace noisefarm
