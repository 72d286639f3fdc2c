// What the running CPU offers beyond the build's baseline, asked once: the kernels that use AVX2 (codec's
// decoders, reference's packet loop) are compiled with a target attribute and called only where this says so.
#pragma once

namespace pvtc {

inline bool cpu_has_avx2() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

}  // namespace pvtc
