// A pattern: the tree of nodes a job renders (for now a basis noise), and the OpenCL program
// generated from it, with the tree's structure and constants fixed at build time.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>

#include "noisefarm/noise_registry.h"
#include "noisefarm/schema.h"

namespace noisefarm {

// One basis noise with its seed and parameters, validated against the registry.
struct NoiseSpec {
  const NoiseInfo* noise = nullptr;
  int dimensions = 3;
  std::uint32_t seed = 0;
  std::map<std::string, Value> params;  // every parameter of the noise, defaults filled in
};

// Validates `name`, `dimensions` and `params` (raw "key" -> "value" text, as given on the
// command line) against the registry. Throws JobError naming the key and the allowed values.
NoiseSpec makeNoiseSpec(const std::string& name, int dimensions, std::uint32_t seed,
                        const std::map<std::string, std::string>& params);

// The generated OpenCL source (before includes are resolved) defining nf_value and nf_pixel,
// followed by the entry points of kernels/render.cl.
std::string generatePatternSource(const NoiseSpec& spec);

// The 512-entry table used by noises with a permutation: Ken Perlin's published permutation,
// repeated, for seed 0; a Fisher-Yates shuffle of it driven by nf_hash_u32 otherwise.
std::array<std::uint8_t, 512> permutationTable(std::uint32_t seed);

}  // namespace noisefarm
