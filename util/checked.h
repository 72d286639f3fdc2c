// Overflow-checked size arithmetic for values read from files: every product of untrusted sizes goes
// through these, so a lying header gives an error instead of a wrapped allocation size.
#pragma once

#include <cstdint>
#include <optional>

namespace pvtc {

inline std::optional<uint64_t> checked_mul(uint64_t a, uint64_t b) {
  uint64_t r;
  if (__builtin_mul_overflow(a, b, &r)) return std::nullopt;
  return r;
}

inline std::optional<uint64_t> checked_add(uint64_t a, uint64_t b) {
  uint64_t r;
  if (__builtin_add_overflow(a, b, &r)) return std::nullopt;
  return r;
}

template <typename... T>
std::optional<uint64_t> checked_product(uint64_t first, T... rest) {
  std::optional<uint64_t> r = first;
  ((r = r ? checked_mul(*r, uint64_t(rest)) : std::nullopt), ...);
  return r;
}

}  // namespace pvtc
