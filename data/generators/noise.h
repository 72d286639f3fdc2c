// Hash-based noise for the synthetic data sets: a stateless integer hash of lattice points (so every
// voxel is a pure function of its position, the time and the seed, whatever the thread count), smooth
// value noise on that lattice, and its multi-octave sum.
#pragma once

#include <cstdint>

namespace pvtc::data {

// A well-mixed 32-bit hash of three lattice coordinates and a seed, built in stages (x, then y, then z)
// so that value noise can share the first stages between the corners of a lattice cell.
inline uint32_t hash_stage_x(int32_t x, uint32_t seed) {
  uint32_t h = (seed * 0x9E3779B9u) ^ (uint32_t(x) * 0x85EBCA6Bu);
  return (h ^ (h >> 15)) * 0x2C1B3C6Du;
}
inline uint32_t hash_stage_y(uint32_t h, int32_t y) {
  h ^= uint32_t(y) * 0xC2B2AE35u;
  return (h ^ (h >> 13)) * 0x297A2D39u;
}
inline uint32_t hash_stage_z(uint32_t h, int32_t z) {
  h ^= uint32_t(z) * 0x27D4EB2Fu;
  h = (h ^ (h >> 16)) * 0x85EBCA6Bu;
  return h ^ (h >> 16);
}
inline uint32_t hash3(int32_t x, int32_t y, int32_t z, uint32_t seed) {
  return hash_stage_z(hash_stage_y(hash_stage_x(x, seed), y), z);
}

// A hash as a float in [-1, 1).
inline float hash_to_unit(uint32_t h) { return float(h >> 8) * (2.0f / 16777216.0f) - 1.0f; }

// The hash as a float in [-1, 1).
inline float hash_unit(int32_t x, int32_t y, int32_t z, uint32_t seed) { return hash_to_unit(hash3(x, y, z, seed)); }

// Value noise: lattice values hash_unit() blended with a C1 smoothstep; range [-1, 1], period-free.
float value_noise(float x, float y, float z, uint32_t seed);

// Sum of `octaves` value-noise layers, each at twice the frequency and `gain` times the amplitude of the
// one before, normalised so the result stays in [-1, 1].
float fbm(float x, float y, float z, uint32_t seed, int octaves, float gain = 0.5f);

// A small deterministic generator for a data set's random parameters (SplitMix64).
class ParamRng {
 public:
  explicit ParamRng(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * double(next() >> 11) * 0x1.0p-53; }

 private:
  uint64_t state_;
};

}  // namespace pvtc::data
