#include "data/generators/noise.h"

#include <cmath>

namespace pvtc::data {

namespace {
inline float smooth(float t) { return t * t * (3.0f - 2.0f * t); }
inline float lerp(float a, float b, float t) { return a + (b - a) * t; }
// floor() for the lattice cell, inline (without SSE4.1 std::floor is a library call).
inline int32_t cell(float v) {
  int32_t i = int32_t(v);
  return i - (v < float(i));
}
}  // namespace

float value_noise(float x, float y, float z, uint32_t seed) {
  const int32_t ix = cell(x), iy = cell(y), iz = cell(z);
  const float tx = smooth(x - float(ix)), ty = smooth(y - float(iy)), tz = smooth(z - float(iz));
  // The corners share their x and (x, y) hash stages: 14 stages instead of 24.
  const uint32_t hx[2] = {hash_stage_x(ix, seed), hash_stage_x(ix + 1, seed)};
  float c[2][2];
  for (int dy = 0; dy < 2; ++dy) {
    const uint32_t h0 = hash_stage_y(hx[0], iy + dy), h1 = hash_stage_y(hx[1], iy + dy);
    for (int dz = 0; dz < 2; ++dz)
      c[dz][dy] = lerp(hash_to_unit(hash_stage_z(h0, iz + dz)), hash_to_unit(hash_stage_z(h1, iz + dz)), tx);
  }
  return lerp(lerp(c[0][0], c[0][1], ty), lerp(c[1][0], c[1][1], ty), tz);
}

float fbm(float x, float y, float z, uint32_t seed, int octaves, float gain) {
  float sum = 0, amplitude = 1, norm = 0;
  for (int o = 0; o < octaves; ++o) {
    sum += amplitude * value_noise(x, y, z, seed + uint32_t(o) * 0x632BE5ABu);
    norm += amplitude;
    amplitude *= gain;
    x *= 2.0f;
    y *= 2.0f;
    z *= 2.0f;
  }
  return norm > 0 ? sum / norm : 0.0f;
}

}  // namespace pvtc::data
