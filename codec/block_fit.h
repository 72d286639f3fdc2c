// The search behind the block encoders of block_encode.h: one BlockFit per block, its parts one file each.
//   block_encode.cpp       the quality levels (run), constant blocks, single-colour fits, the entry points
//   block_error.cpp        the error metric: the profile's palette, the best codes (and CCCs) of the 16
//                          texels, and its SIMD kernels; trying a candidate's endpoints
//   block_cluster_fit.cpp  fit targets, principal axis, the 4- and 3-cluster least-squares fits, refinement
//   block_descent.cpp      the exact per-channel endpoint fit and the coordinate descent over the fields
// Internal to codec/ (no other folder includes it); every part compiles with the flags of codec/CMakeLists.txt.
#pragma once

#include <array>
#include <cstdint>

#include "codec/block_encode.h"
#include "codec/palette.h"

namespace pvtc::detail {

inline constexpr int kBits[3] = {5, 6, 5};  // R, G, B field widths
inline constexpr int kFieldMax[3] = {31, 63, 31};

enum class Mode { Four, Three };

struct Fields {
  int f[2][3];  // raw fields of the two endpoints (R5, G6, B5)
  uint16_t word(int e) const { return pack565(f[e][0], f[e][1], f[e][2]); }
  static Fields of(uint16_t a, uint16_t b) {
    return {{{r5_of(a), g6_of(a), b5_of(a)}, {r5_of(b), g6_of(b), b5_of(b)}}};
  }
};

// The order of the words that per-channel field orders give (0: a > b, 1: a == b, 2: a < b): the first
// unequal channel decides, R then G then B; 1 if all three are equal. 4-colour BC1 needs 0, 3-colour 1 or 2.
inline int deciding_order(const int ord[3]) {
  int decide = 1;
  for (int c = 0; c < 3 && decide == 1; ++c) decide = ord[c];
  return decide;
}
// The 27 combinations of per-channel orders, R's slowest: ord[c] = order_combination(x)[c].
inline std::array<int, 3> order_combination(int x) { return {x / 9, x / 3 % 3, x % 3}; }

struct Candidate {
  uint16_t c0 = 0, c1 = 0;
  uint32_t codes = 0;
  uint64_t alpha = 0;  // E-PVTC: 4-bit CCC per texel
  uint64_t err = UINT64_MAX;
};

using Vec3 = std::array<float, 3>;
// GCC/Clang vector extensions (SSE2 on x86-64, NEON elsewhere) for the palette error of 16 texels.
using V4f = float __attribute__((vector_size(16)));
using V4i = int32_t __attribute__((vector_size(16)));

// Nearest raw field for each 8-bit value (ties to the lower field); block_encode.cpp.
struct NearestField {
  uint8_t q[3][256];
  NearestField();
};
const NearestField& nearest_field();

class BlockFit {
 public:
  BlockFit(const BlockTexels& t, const BlockEncodeParams& p, bool epvtc);
  Candidate run();  // the best block found at p.quality

 private:
  struct Partition {
    float err;
    Vec3 a, b;
  };
  // The weighted squared errors of a palette split by channel, for the trials of the descent that change
  // one channel's fields only: such a trial recomputes one channel and adds the other two from here.
  struct ChannelCache {
    uint16_t c0 = 0, c1 = 0;
    bool valid = false;
    V4f others[3][4][4];  // [changed channel][entry][texel quad]: the sum of the other two channels
  };

  // ---- block_encode.cpp: closed forms
  Candidate constant_block() const;
  Fields best_single_fields(const int v[3], int e, Mode mode, int* err_out) const;
  void single(const Vec3& m, Candidate& best) const;

  // ---- block_error.cpp: the error metric, candidates
  void palette(uint16_t c0, uint16_t c1, int pal[3][4]) const;
  uint64_t eval(uint16_t c0, uint16_t c1, uint32_t* codes, uint64_t* alpha) const;
  uint64_t eval_err(uint16_t c0, uint16_t c1) const;
  uint64_t eval_plain(const int pal[3][4], uint32_t* codes) const;
  int ccc_error(const int p[3], int i, int k) const;
  int best_ccc(const int p[3], int i, int* k_out) const;
  uint64_t eval_ccc(const int pal[3][4], uint32_t* codes, uint64_t* alpha) const;
  bool try_words(uint16_t a, uint16_t b, Mode mode, Candidate& best) const;
  bool try_points(const Vec3& a, const Vec3& b, Mode mode, Candidate& best) const;
  void fill_cache(const Candidate& best, ChannelCache& cc) const;
  bool try_channel(const Fields& f, int c, Mode mode, Candidate& best, ChannelCache& cc) const;

  // ---- block_cluster_fit.cpp: least-squares fits
  void targets_from(const Candidate* c);
  const Vec3& mean() const { return mean_; }  // of the fit targets (kept by targets_from)
  Vec3 principal_axis() const;
  Vec3 endpoint_axis(const Candidate& c) const;
  void minmax(const Vec3& axis, Mode mode, Candidate& best) const;
  void sort_along(const Vec3& axis, const bool* use, int order[16], int& n) const;
  bool solve(float aa, float bb, float ab, const Vec3& ax, const Vec3& total, Partition& out) const;
  void cluster_fit4(const Vec3& axis, int keep, Candidate& best) const;
  void solve_centred4(float n0, float n2, float n3, float n1, const Vec3& ax, const Vec3& total, const Vec3& m,
                      Candidate& best) const;
  bool cluster_fit4_unique(const int order[16], Candidate& best) const;
  bool cluster_fit3(const Candidate& four, Candidate& best);
  void refine(Mode mode, Candidate& best, int iterations);

  // ---- block_descent.cpp: endpoint searches on the quantised palette
  bool optimise_channels(Mode mode, Candidate& best, int window);
  bool channel_fit(Mode mode, bool four, uint32_t codes, const Fields& cur, int window, Fields& f) const;
  void optimise(Mode mode, Candidate& best, int window, int iterations);
  void descend(Mode mode, Candidate& best, bool wide) const;

  const BlockEncodeParams& p_;
  const bool epvtc_;
  bool exhaustive_ccc_ = false;
  int o_[3][16];
  V4f ov_[3][4];  // o_ as float (exact), four texels per vector, for the vectorised error
  float wf_[3];
  float t_[3][16];
  Vec3 mean_{};
  int w_[3];
  int wsum_;
  int off_[16];
  Candidate best4_, best3_;
};

}  // namespace pvtc::detail
