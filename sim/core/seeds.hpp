#pragma once
// Independent random streams from one master seed. Each part of the world
// draws from its own stream, so adding draws to one part (more plants, a
// longer field) never changes another part's randomness.

#include <cstdint>

namespace rowsim {

enum class Stream : std::uint64_t {
  kTerrain = 1,
  kPlants = 2,
  kWeave = 3,
  kRangeNoise = 4,
  kMirrorPhase = 5,
  kUnevenness = 6,
};

// The SplitMix64 finaliser of seed + (stream + 1) x the golden ratio:
// well-mixed, portable. Also used for sub-streams inside a part.
constexpr std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

constexpr std::uint64_t streamSeed(std::uint64_t master, Stream stream) {
  return mixSeed(master, static_cast<std::uint64_t>(stream));
}

}  // namespace rowsim
