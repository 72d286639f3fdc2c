#include "codec/block_encode.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <utility>

#include "codec/ccc.h"
#include "codec/palette.h"
#include "util/endian.h"

namespace pvtc {

namespace {

constexpr int kBits[3] = {5, 6, 5};
constexpr int kFieldMax[3] = {31, 63, 31};

// Nearest raw field for each 8-bit value (ties to the lower field).
struct NearestField {
  uint8_t q[3][256];
  NearestField() {
    for (int c = 0; c < 3; ++c)
      for (int v = 0; v < 256; ++v) {
        int best = 0, bd = INT_MAX;
        for (int f = 0; f <= kFieldMax[c]; ++f) {
          int d = std::abs(expand_bits(f, kBits[c]) - v);
          if (d < bd) bd = d, best = f;
        }
        q[c][v] = uint8_t(best);
      }
  }
};
const NearestField& nearest_field() {
  static const NearestField t;
  return t;
}

enum class Mode { Four, Three };

// Single-colour tables: for an 8-bit value v and a channel, the endpoint fields (a, b) whose palette entry
// e (0: P2, 1: P3, 2: the 3-colour midpoint) under a profile is nearest to v, separately for a > b, a == b
// and a < b (the order of the R fields, then G, B decides c0 > c1). Built once per profile from the
// profile's own palette.
struct SingleColour {
  struct Pair {
    uint8_t a, b, err;
  };
  Pair t[2][3][3][256];  // [bits 5/6][entry P2/P3/mid][order][v]
  explicit SingleColour(DecodeProfile p) {
    for (int bi = 0; bi < 2; ++bi) {
      const int bits = bi ? 6 : 5, n = 1 << bits;
      for (int e = 0; e < 3; ++e)
        for (int ord = 0; ord < 3; ++ord) {
          int have[256];
          Pair pair[256];
          for (int v = 0; v < 256; ++v) have[v] = 0;
          for (int a = 0; a < n; ++a)
            for (int b = 0; b < n; ++b) {
              if ((ord == 0 && !(a > b)) || (ord == 1 && a != b) || (ord == 2 && !(a < b))) continue;
              const ChannelEntries& c = channel_entries_lut(p, a, b, bits);
              const int x = e == 0 ? c.p2 : e == 1 ? c.p3 : c.mid;
              if (!have[x]) have[x] = 1, pair[x] = {uint8_t(a), uint8_t(b), 0};
            }
          for (int v = 0; v < 256; ++v) {
            Pair best{0, 0, 255};
            for (int d = 0; d < 256 && best.err == 255; ++d)
              for (int x : {v - d, v + d})
                if (x >= 0 && x < 256 && have[x] && best.err == 255) best = {pair[x].a, pair[x].b, uint8_t(d)};
            t[bi][e][ord][v] = best;
          }
        }
    }
  }
};
template <size_t... P>
std::array<SingleColour, sizeof...(P)> single_colour_tables(std::index_sequence<P...>) {
  return {SingleColour(DecodeProfile(P))...};
}
const SingleColour& single_colour(DecodeProfile p) {
  static const auto t = single_colour_tables(std::make_index_sequence<kProfileCount>());
  return t[size_t(p)];
}

struct Fields {
  int f[2][3];  // raw fields of the two endpoints (R5, G6, B5)
  uint16_t word(int e) const { return pack565(f[e][0], f[e][1], f[e][2]); }
  static Fields of(uint16_t a, uint16_t b) { return {{{r5_of(a), g6_of(a), b5_of(a)}, {r5_of(b), g6_of(b), b5_of(b)}}}; }
};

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

// The 4-cluster least-squares fit of 16 texels, per partition (i, j, k): clusters [0, i) → E0, [i, j) → P2,
// [j, k) → P3, [k, 16) → E1, weights α = 1, 2/3, 1/3, 0 of E0 and β = 1 − α of E1. With the targets
// centred on their mean (Σt = 0, so Σβt = −Σαt) the least-squares fit explains
//   q = Σ_c w_c (Σ α t_c)² · Σ(α + β)² / det = 16 · Σ_c w_c (Σ α t_c)² / det,  det = Σα²·Σβ² − (Σαβ)²,
// of the squared error, so the best partition is the one of the largest Σ_c w_c (S_i + S_j + S_k)²_c / det
// (S: prefix sums of the centred targets; the constant 16/9 dropped). The table holds 1/det (0 for the
// singular partitions, which the single-colour fit covers). Centring keeps q small, so that float
// rounding does not decide between partitions whose true residuals differ.
struct PartitionTable {
  static constexpr int kCount = 969;  // C(19, 3)
  static constexpr int kPadded = 972;  // a multiple of 4
  float inv_det[kCount];
  std::array<uint8_t, 3> ijk[kCount];
  int offset[17][17];
  PartitionTable() {
    int x = 0;
    for (int i = 0; i <= 16; ++i)
      for (int j = i; j <= 16; ++j) {
        offset[i][j] = x;
        for (int k = j; k <= 16; ++k, ++x) {
          inv_det[x] = inverse_det4(float(i), float(j - i), float(k - j), float(16 - k));
          ijk[x] = {uint8_t(i), uint8_t(j), uint8_t(k)};
        }
      }
  }
  // n0, n2, n3, n1: the sizes of the clusters E0, P2, P3, E1.
  static float inverse_det4(float n0, float n2, float n3, float n1) {
    const float a = n0 + n2 * (4.0f / 9.0f) + n3 * (1.0f / 9.0f);
    const float b = n1 + n2 * (1.0f / 9.0f) + n3 * (4.0f / 9.0f);
    const float ab = (n2 + n3) * (2.0f / 9.0f);
    const float det = a * b - ab * ab;
    return det > 1e-4f ? 1.0f / det : 0.0f;
  }
};
const PartitionTable& partition_table() {
  static const PartitionTable t;
  return t;
}

class BlockFit {
public:
  BlockFit(const BlockTexels& t, const BlockEncodeParams& p, bool epvtc) : p_(p), epvtc_(epvtc) {
    for (int i = 0; i < 16; ++i)
      for (int c = 0; c < 3; ++c) o_[c][i] = t[i][c];
    for (int c = 0; c < 3; ++c) w_[c] = p.weights[c], wf_[c] = float(p.weights[c]);
    for (int i = 0; i < 16; ++i)
      for (int c = 0; c < 3; ++c) ov_[c][i / 4][i % 4] = float(o_[c][i]);
    wsum_ = w_[0] + w_[1] + w_[2];
    for (int k = 0; k < 16; ++k) off_[k] = ccc_offset(p.ccc, k);
  }

  Candidate run() {
    const Quality q = p_.quality;
    bool constant = true;
    for (int i = 1; i < 16 && constant; ++i)
      for (int c = 0; c < 3; ++c) constant = constant && o_[c][i] == o_[c][0];
    if (constant && !epvtc_) return constant_block();
    targets_from(nullptr);
    const Vec3 axis = principal_axis();
    // 4-colour mode (the only mode of E-PVTC).
    minmax(axis, Mode::Four, best4_);
    single(mean(), best4_);
    if (constant && best4_.err == 0) return best4_;  // E-PVTC: exact without a correction
    if (q != Quality::Fast && best4_.err > 0) cluster_fit4(axis, 1, best4_);
    refine(Mode::Four, best4_, q == Quality::Fast ? 1 : 2);
    // The endpoint searches only where the fit is not already within about one LSB per value (3·16);
    // max keeps exactly high's path up to its extra rounds, so that it is never worse than high.
    if (q != Quality::Fast && best4_.err > 48) {
      optimise(Mode::Four, best4_, 1, 2);
      descend(Mode::Four, best4_, false);
    }
    // 3-colour mode (with black), PVTC only, kept only where it lowers the error.
    const bool three = !epvtc_ && best4_.err > 0;
    if (three) {
      targets_from(nullptr);
      minmax(axis, Mode::Three, best3_);
      // the 3-colour search proper only where black is the best entry for some texel (or at max)
      if (q != Quality::Fast && (cluster_fit3(best4_, best3_) || q == Quality::Max)) {
        refine(Mode::Three, best3_, 3);
        descend(Mode::Three, best3_, false);
      }
    }
    // max continues from high's result, so it is never worse: more partitions, a second ordering along
    // the endpoints found (for E-PVTC against the CCC-corrected targets), a wider descent.
    const Candidate high4 = best4_;
    if (q == Quality::Max) {
      for (int round = 0; round < 2 && best4_.err > 0; ++round) {
        targets_from(epvtc_ && round > 0 ? &best4_ : nullptr);
        cluster_fit4(principal_axis(), 4, best4_);
        cluster_fit4(endpoint_axis(best4_), 4, best4_);
        refine(Mode::Four, best4_, 3);
        optimise(Mode::Four, best4_, -1, 8);
        descend(Mode::Four, best4_, true);
      }
      if (three) descend(Mode::Three, best3_, true);
    }
    if (!epvtc_) return best3_.err < best4_.err ? best3_ : best4_;
    // E-PVTC: the final CCC choice is exact (every code of every texel); the search used three codes.
    exhaustive_ccc_ = true;
    Candidate best = best4_;
    best.err = eval(best.c0, best.c1, &best.codes, &best.alpha);
    if (q == Quality::Max) {
      Candidate h = high4;
      h.err = eval(h.c0, h.c1, &h.codes, &h.alpha);
      if (h.err < best.err) best = h;
    }
    return best;
  }

private:
  // A constant PVTC block (common: background) in closed form. Every texel takes the same code, so the
  // optimum is the best single code: E0 on the nearest fields (the other word free, so any order; it also
  // covers black, 0 being an endpoint value), or P2, P3 (4-colour) or the midpoint (3-colour) from the
  // single-colour tables, each over the field orders its mode allows. The error is 16 × one texel's.
  Candidate constant_block() const {
    const auto& nf = nearest_field().q;
    const SingleColour& sc = single_colour(p_.profile);
    const int v[3] = {o_[0][0], o_[1][0], o_[2][0]};
    Candidate best;
    Fields f{};
    int err = 0;
    for (int c = 0; c < 3; ++c) {
      f.f[0][c] = f.f[1][c] = nf[c][v[c]];
      const int d = expand_bits(f.f[0][c], kBits[c]) - v[c];
      err += w_[c] * d * d;
    }
    best.c0 = best.c1 = f.word(0), best.codes = 0, best.err = 16 * uint64_t(err);
    constexpr uint32_t kAllCodes[3] = {0xAAAAAAAAu, 0xFFFFFFFFu, 0xAAAAAAAAu};  // code 2, 3, 2 (midpoint)
    for (int e = 0; e < 3 && best.err > 0; ++e) {
      const Fields g = best_single_fields(sc, v, e, e == 2 ? Mode::Three : Mode::Four, &err);
      if (err == INT_MAX || 16 * uint64_t(err) >= best.err) continue;
      best.c0 = g.word(0), best.c1 = g.word(1), best.codes = kAllCodes[e], best.err = 16 * uint64_t(err);
    }
    return best;
  }

  // The fields of entry e of the single-colour tables for the colour v, combined over the per-channel field
  // orders that give `mode` (the first unequal channel decides: 4-colour a > b; 3-colour a < b or all
  // equal); *err_out: the weighted squared error of one texel (INT_MAX if no order fits).
  Fields best_single_fields(const SingleColour& sc, const int v[3], int e, Mode mode, int* err_out) const {
    int best_err = INT_MAX;
    Fields bf{};
    for (int o0 = 0; o0 < 3; ++o0)
      for (int o1 = 0; o1 < 3; ++o1)
        for (int o2 = 0; o2 < 3; ++o2) {
          const int ord[3] = {o0, o1, o2};
          int decide = 1;
          for (int c = 0; c < 3 && decide == 1; ++c) decide = ord[c];
          if (mode == Mode::Four ? decide != 0 : decide == 0) continue;
          Fields f;
          int err = 0;
          for (int c = 0; c < 3; ++c) {
            const auto& pr = sc.t[c == 1][e][ord[c]][v[c]];
            f.f[0][c] = pr.a, f.f[1][c] = pr.b;
            err += w_[c] * pr.err * pr.err;
          }
          if (err < best_err) best_err = err, bf = f;
        }
    *err_out = best_err;
    return bf;
  }

  // ---- error of a palette -------------------------------------------------------------------------------
  // The decoder's palette (palette.h; BC2 is always 4-colour), by channel.
  void palette(uint16_t c0, uint16_t c1, int pal[3][4]) const {
    const std::array<Rgba8, 4> rgba = bc1_palette(c0, c1, p_.profile, epvtc_);
    for (int e = 0; e < 4; ++e) pal[0][e] = rgba[e].r, pal[1][e] = rgba[e].g, pal[2][e] = rgba[e].b;
  }

  // Weighted squared error of the best code (and for E-PVTC the best CCC) of every texel.
  uint64_t eval(uint16_t c0, uint16_t c1, uint32_t* codes, uint64_t* alpha) const {
    int pal[3][4];
    palette(c0, c1, pal);
    return epvtc_ ? eval_ccc(pal, codes, alpha) : eval_plain(pal, codes);
  }

  // The error alone (no codes): most candidates of the searches lose, and only a winner needs its codes.
  uint64_t eval_err(uint16_t c0, uint16_t c1) const {
    int pal[3][4];
    palette(c0, c1, pal);
    if (epvtc_) {
      uint32_t codes;
      uint64_t alpha;
      return eval_ccc(pal, &codes, &alpha);
    }
    V4f best[4];
    for (int v = 0; v < 4; ++v) best[v] = V4f{} + INFINITY;
    for (int e = 0; e < 4; ++e) {
      const float p0 = float(pal[0][e]), p1 = float(pal[1][e]), p2 = float(pal[2][e]);
      for (int v = 0; v < 4; ++v) {
        const V4f d0 = p0 - ov_[0][v], d1 = p1 - ov_[1][v], d2 = p2 - ov_[2][v];
        const V4f err = wf_[0] * d0 * d0 + wf_[1] * d1 * d1 + wf_[2] * d2 * d2;
        best[v] = err < best[v] ? err : best[v];
      }
    }
    const V4f s = (best[0] + best[1]) + (best[2] + best[3]);  // exact: integers below 2^24
    return uint64_t((s[0] + s[1]) + (s[2] + s[3]));
  }

  // In float, which SSE2 vectorises (it has no 32-bit integer multiply): every value is an integer below
  // 2^24 (at most 3·16·255² per texel), so the arithmetic is exact and the result the same as in integers.
  uint64_t eval_plain(const int pal[3][4], uint32_t* codes) const {
    V4f best[4];
    V4i code[4];
    for (int v = 0; v < 4; ++v) best[v] = V4f{} + INFINITY, code[v] = V4i{};
    for (int e = 0; e < 4; ++e) {
      const float p0 = float(pal[0][e]), p1 = float(pal[1][e]), p2 = float(pal[2][e]);
      for (int v = 0; v < 4; ++v) {
        const V4f d0 = p0 - ov_[0][v], d1 = p1 - ov_[1][v], d2 = p2 - ov_[2][v];
        const V4f err = wf_[0] * d0 * d0 + wf_[1] * d1 * d1 + wf_[2] * d2 * d2;
        const V4i better = err < best[v];
        best[v] = (V4f)(((V4i)err & better) | ((V4i)best[v] & ~better));
        code[v] = (code[v] & ~better) | (better & e);
      }
    }
    uint64_t total = 0;
    uint32_t cw = 0;
    for (int i = 0; i < 16; ++i) total += uint64_t(best[i / 4][i % 4]), cw |= uint32_t(code[i / 4][i % 4]) << (2 * i);
    *codes = cw;
    return total;
  }

  int ccc_error(const int p[3], int i, int k) const {
    int err = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::clamp(p[c] + off_[k], 0, 255) - o_[c][i];
      err += w_[c] * d * d;
    }
    return err;
  }

  // Best CCC code of texel i for palette entry p: exhaustive, or (in the search) the three codes around
  // the unclamped optimum, the weighted mean of the residuals (exact wherever no corrected value clamps).
  int best_ccc(const int p[3], int i, int* k_out) const {
    int lo = 0, hi = 15;
    if (!exhaustive_ccc_) {
      float m = 0;
      for (int c = 0; c < 3; ++c) m += float(w_[c] * (o_[c][i] - p[c]));
      m /= float(wsum_);
      const float kf = p_.ccc == CccFormula::Exact ? m + 7.0f : (m + 7.0f) * (16.0f / 17.0f);
      const int kg = std::clamp(int(std::lround(kf)), 0, 15);
      lo = std::max(0, kg - 1), hi = std::min(15, kg + 1);
    }
    int best = INT_MAX, bk = 7;
    for (int k = lo; k <= hi; ++k) {
      const int err = ccc_error(p, i, k);
      if (err < best) best = err, bk = k;
    }
    *k_out = bk;
    return best;
  }

  uint64_t eval_ccc(const int pal[3][4], uint32_t* codes, uint64_t* alpha) const {
    uint64_t total = 0, aw = 0;
    uint32_t cw = 0;
    for (int i = 0; i < 16; ++i) {
      int best = INT_MAX, bc = 0, bk = 7;
      for (int e = 0; e < 4; ++e) {
        const int p[3] = {pal[0][e], pal[1][e], pal[2][e]};
        int k;
        const int err = best_ccc(p, i, &k);
        if (err < best) best = err, bc = e, bk = k;
      }
      total += uint64_t(best);
      cw |= uint32_t(bc) << (2 * i);
      aw |= uint64_t(bk) << (4 * i);
    }
    *codes = cw;
    *alpha = aw;
    return total;
  }

  // ---- candidates ----------------------------------------------------------------------------------------
  // Evaluates the endpoint words a, b in `mode`; keeps the result in `best` if it is lower. BC1 orders
  // the words by mode (c0 > c1: 4-colour); BC2 must still write c0 > c1 (SPEC §2).
  bool try_words(uint16_t a, uint16_t b, Mode mode, Candidate& best) const {
    uint16_t c0, c1;
    if (mode == Mode::Four) {
      c0 = std::max(a, b), c1 = std::min(a, b);
      if (c0 == c1 && epvtc_) {
        // A constant colour: E0 (or E1 for word 0) carries it exactly; the other word only keeps c0 > c1.
        if (c0 > 0) c1 = uint16_t(c0 - 1);
        else c0 = 1;
      }
    } else {
      c0 = std::min(a, b), c1 = std::max(a, b);
    }
    if (epvtc_) {
      Candidate c;
      c.c0 = c0, c.c1 = c1;
      c.err = eval(c0, c1, &c.codes, &c.alpha);
      if (!(c.err < best.err)) return false;
      best = c;
      return true;
    }
    const uint64_t err = eval_err(c0, c1);
    if (!(err < best.err)) return false;
    best.c0 = c0, best.c1 = c1;
    best.err = eval(c0, c1, &best.codes, &best.alpha);
    return true;
  }

  bool try_points(const Vec3& a, const Vec3& b, Mode mode, Candidate& best) const {
    const auto& q = nearest_field().q;
    int fa[3], fb[3];
    for (int c = 0; c < 3; ++c) {
      fa[c] = q[c][int(std::lround(std::clamp(a[c], 0.0f, 255.0f)))];
      fb[c] = q[c][int(std::lround(std::clamp(b[c], 0.0f, 255.0f)))];
    }
    return try_words(pack565(fa[0], fa[1], fa[2]), pack565(fb[0], fb[1], fb[2]), mode, best);
  }

  // Fit targets: the originals, or for E-PVTC the originals minus the CCC correction of a candidate.
  void targets_from(const Candidate* c) {
    for (int i = 0; i < 16; ++i) {
      const int off = c ? off_[(c->alpha >> (4 * i)) & 15] : 0;
      for (int c2 = 0; c2 < 3; ++c2) t_[c2][i] = float(o_[c2][i] - off);
    }
    for (int c = 0; c < 3; ++c) {
      float m = 0;
      for (int i = 0; i < 16; ++i) m += t_[c][i];
      mean_[c] = m / 16.0f;
    }
  }

  // The mean of the fit targets (kept by targets_from).
  const Vec3& mean() const { return mean_; }

  Vec3 principal_axis() const {
    const Vec3 m = mean();
    float cov[3][3] = {};
    for (int i = 0; i < 16; ++i)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) cov[a][b] += (t_[a][i] - m[a]) * (t_[b][i] - m[b]);
    // Start from the covariance column of the largest variance: a fixed start such as (1, 1, 1) is
    // orthogonal to some principal axes (e.g. (83, 57, −140)), where power iteration never finds them.
    int big = 0;
    for (int a = 1; a < 3; ++a)
      if (cov[a][a] > cov[big][big]) big = a;
    Vec3 v{cov[0][big], cov[1][big], cov[2][big]};
    for (int it = 0; it < 8; ++it) {
      Vec3 n{0, 0, 0};
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) n[a] += cov[a][b] * v[b];
      const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (!(len > 1e-12f)) return {0.57735027f, 0.57735027f, 0.57735027f};
      for (int a = 0; a < 3; ++a) v[a] = n[a] / len;
    }
    return v;
  }

  Vec3 endpoint_axis(const Candidate& c) const {
    const Fields f = Fields::of(c.c0, c.c1);
    Vec3 v;
    float len = 0;
    for (int a = 0; a < 3; ++a) {
      v[a] = float(expand_bits(f.f[1][a], kBits[a]) - expand_bits(f.f[0][a], kBits[a]));
      len += v[a] * v[a];
    }
    if (!(len > 0)) return principal_axis();
    for (int a = 0; a < 3; ++a) v[a] /= std::sqrt(len);
    return v;
  }

  // Endpoints at the extreme projections on the axis.
  void minmax(const Vec3& axis, Mode mode, Candidate& best) const {
    const Vec3 m = mean();
    float lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < 16; ++i) {
      float s = 0;
      for (int c = 0; c < 3; ++c) s += (t_[c][i] - m[c]) * axis[c];
      lo = std::min(lo, s), hi = std::max(hi, s);
    }
    Vec3 a, b;
    for (int c = 0; c < 3; ++c) a[c] = m[c] + lo * axis[c], b[c] = m[c] + hi * axis[c];
    try_points(a, b, mode, best);  // (b, a) would give the same words: try_words orders them by mode
  }

  // The best 4-colour interpolated entry for one colour m, per channel from the single-colour tables,
  // over the orders of the fields that give c0 > c1.
  void single(const Vec3& m, Candidate& best) const {
    const SingleColour& sc = single_colour(p_.profile);
    int v[3];
    for (int c = 0; c < 3; ++c) v[c] = int(std::lround(std::clamp(m[c], 0.0f, 255.0f)));
    for (int e = 0; e < 2; ++e) {  // 4-colour BC1 needs c0 > c1, and BC2 is written with c0 > c1
      int err;
      const Fields bf = best_single_fields(sc, v, e, Mode::Four, &err);
      if (err != INT_MAX) try_words(bf.word(0), bf.word(1), Mode::Four, best);
    }
  }

  void sort_along(const Vec3& axis, const bool* use, int order[16], int& n) const {
    float key[16];
    n = 0;
    for (int i = 0; i < 16; ++i) {
      if (use && !use[i]) continue;
      key[i] = t_[0][i] * axis[0] + t_[1][i] * axis[1] + t_[2][i] * axis[2];
      order[n++] = i;
    }
    std::sort(order, order + n, [&](int a, int b) { return key[a] < key[b] || (key[a] == key[b] && a < b); });
  }

  struct Partition {
    float err;
    Vec3 a, b;
  };
  // Least-squares endpoints of a partition (α: weight of endpoint a per cluster, n: counts, s: sums).
  // Returns false if the system is singular (one cluster only).
  bool solve(float aa, float bb, float ab, const Vec3& ax, const Vec3& total, Partition& out) const {
    const float det = aa * bb - ab * ab;
    if (!(det > 1e-4f)) return false;
    float err = 0;
    for (int c = 0; c < 3; ++c) {
      const float bx = total[c] - ax[c];
      out.a[c] = (ax[c] * bb - bx * ab) / det;
      out.b[c] = (bx * aa - ax[c] * ab) / det;
      err -= float(w_[c]) * (out.a[c] * ax[c] + out.b[c] * bx);  // residual minus the constant Σ w t²
    }
    out.err = err;
    return true;
  }

  // All ordered partitions of the 16 texels sorted along `axis` into the clusters {E0, P2, P3, E1}
  // (969 of them), scored as in PartitionTable from prefix sums of the centred targets; the loop over k
  // is contiguous. The `keep` best are solved and tried.
  void cluster_fit4(const Vec3& axis, int keep, Candidate& best) const {
    int order[16], n;
    sort_along(axis, nullptr, order, n);
    if (keep == 1 && cluster_fit4_unique(order, best)) return;
    const PartitionTable& pt = partition_table();
    const Vec3& m = mean();
    float pre[3][17];
    for (int c = 0; c < 3; ++c) {
      pre[c][0] = 0;
      for (int i = 0; i < 16; ++i) pre[c][i + 1] = pre[c][i] + (t_[c][order[i]] - m[c]);
    }
    float q[PartitionTable::kPadded];
    for (int i = 0; i <= 16; ++i)
      for (int j = i; j <= 16; ++j) {
        const int base = pt.offset[i][j];
        const float s[3] = {pre[0][i] + pre[0][j], pre[1][i] + pre[1][j], pre[2][i] + pre[2][j]};
        for (int k = j; k <= 16; ++k) {
          const int x = base + k - j;
          const float a0 = s[0] + pre[0][k], a1 = s[1] + pre[1][k], a2 = s[2] + pre[2][k];
          q[x] = (wf_[0] * a0 * a0 + wf_[1] * a1 * a1 + wf_[2] * a2 * a2) * pt.inv_det[x];
        }
      }
    // the `keep` partitions of the largest q (ties: the first in table order)
    int top[8], ntop = 0;
    if (keep == 1) {  // a vectorised maximum, then its first index
      for (int x = PartitionTable::kCount; x < PartitionTable::kPadded; ++x) q[x] = 0;
      V4f m{0, 0, 0, 0};
      for (int x = 0; x < PartitionTable::kPadded; x += 4) {
        V4f v;
        std::memcpy(&v, q + x, sizeof v);
        m = (V4f)(((V4i)v & (v > m)) | ((V4i)m & ~(v > m)));
      }
      const float mx = std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
      for (int x = 0; x < PartitionTable::kCount && mx > 0; ++x)
        if (q[x] == mx) {
          top[ntop++] = x;
          break;
        }
    }
    for (int x = 0; x < PartitionTable::kCount && keep > 1; ++x) {
      if (!(q[x] > 0)) continue;
      if (ntop == keep && !(q[x] > q[top[ntop - 1]])) continue;
      if (ntop < keep) ++ntop;
      int y = ntop - 1;
      for (; y > 0 && q[x] > q[top[y - 1]]; --y) top[y] = top[y - 1];
      top[y] = x;
    }
    for (int t = 0; t < ntop; ++t) {
      const auto [i, j, k] = pt.ijk[top[t]];
      Vec3 ax, total;
      for (int c = 0; c < 3; ++c) ax[c] = (pre[c][i] + pre[c][j] + pre[c][k]) * (1.0f / 3.0f), total[c] = pre[c][16];
      solve_centred4(float(i), float(j - i), float(k - j), float(16 - k), ax, total, m, best);
    }
  }

  // Least-squares endpoints of a 4-colour partition with cluster sizes n0 (E0), n2 (P2), n3 (P3), n1 (E1)
  // from the centred sums ax = Σαt and total = Σt (≈ 0), moved back by the mean m and tried.
  void solve_centred4(float n0, float n2, float n3, float n1, const Vec3& ax, const Vec3& total, const Vec3& m,
                      Candidate& best) const {
    Partition p;
    if (!solve(n0 + n2 * (4.0f / 9.0f) + n3 * (1.0f / 9.0f), n1 + n2 * (1.0f / 9.0f) + n3 * (4.0f / 9.0f),
               (n2 + n3) * (2.0f / 9.0f), ax, total, p))
      return;
    for (int c = 0; c < 3; ++c) p.a[c] += m[c], p.b[c] += m[c];
    try_points(p.a, p.b, Mode::Four, best);
  }

  // The same over the distinct texels only (identical neighbours in the order merged, with their counts):
  // far fewer partitions where a block has repeated values. Returns false (nothing done) when there are
  // more than 10 distinct texels, where the table version is cheaper.
  bool cluster_fit4_unique(const int order[16], Candidate& best) const {
    // cnt, pre: prefix counts and sums (of the centred targets) over the distinct texels, padded by 4 for
    // the vectors over k
    const Vec3& m = mean();
    float cnt[21], pre[3][21];
    int nu = 0;
    cnt[0] = 0, pre[0][0] = pre[1][0] = pre[2][0] = 0;
    for (int i = 0; i < 16; ++i) {
      const int x = order[i];
      const bool same = i > 0 && t_[0][x] == t_[0][order[i - 1]] && t_[1][x] == t_[1][order[i - 1]] &&
                        t_[2][x] == t_[2][order[i - 1]];
      if (!same) {
        ++nu;
        cnt[nu] = cnt[nu - 1];
        for (int c = 0; c < 3; ++c) pre[c][nu] = pre[c][nu - 1];
      }
      cnt[nu] += 1;
      for (int c = 0; c < 3; ++c) pre[c][nu] += t_[c][x] - m[c];
    }
    if (nu > 10) return false;
    for (int k = nu + 1; k < 21; ++k) {
      cnt[k] = cnt[nu];
      for (int c = 0; c < 3; ++c) pre[c][k] = pre[c][nu];
    }
    // Four partitions (i, j, k..k+3) at a time, scored as in PartitionTable (0 where singular).
    float best_q = 0;
    int bi = -1, bj = 0, bk = 0;
    const V4f lane{0, 1, 2, 3};
    for (int i = 0; i <= nu; ++i)
      for (int j = i; j <= nu; ++j) {
        const float n0 = cnt[i], n2 = cnt[j] - cnt[i];
        const float s[3] = {pre[0][i] + pre[0][j], pre[1][i] + pre[1][j], pre[2][i] + pre[2][j]};
        for (int k = j; k <= nu; k += 4) {
          V4f ck, pk[3];
          std::memcpy(&ck, cnt + k, sizeof ck);
          for (int c = 0; c < 3; ++c) std::memcpy(&pk[c], pre[c] + k, sizeof(V4f));
          const V4f n3 = ck - cnt[j], n1 = 16.0f - ck;
          const V4f aa = n0 + n2 * (4.0f / 9.0f) + n3 * (1.0f / 9.0f);
          const V4f bb = n1 + n2 * (1.0f / 9.0f) + n3 * (4.0f / 9.0f);
          const V4f ab = (n2 + n3) * (2.0f / 9.0f);
          const V4f det = aa * bb - ab * ab;
          const V4f a0 = s[0] + pk[0], a1 = s[1] + pk[1], a2 = s[2] + pk[2];
          const V4f num = wf_[0] * a0 * a0 + wf_[1] * a1 * a1 + wf_[2] * a2 * a2;
          const V4i ok = (det > 1e-4f) & (float(k) + lane <= float(nu));
          const V4f q = (V4f)((V4i)(num / det) & ok);
          for (int l = 0; l < 4; ++l)
            if (q[l] > best_q) best_q = q[l], bi = i, bj = j, bk = k + l;
        }
      }
    if (bi < 0) return true;
    Vec3 ax, total;
    for (int c = 0; c < 3; ++c) ax[c] = (pre[c][bi] + pre[c][bj] + pre[c][bk]) * (1.0f / 3.0f), total[c] = pre[c][nu];
    solve_centred4(cnt[bi], cnt[bj] - cnt[bi], cnt[bk] - cnt[bj], 16.0f - cnt[bk], ax, total, m, best);
    return true;
  }

  // 3-colour partitions {E0, midpoint, E1} of the texels that do not go to black more cheaply.
  // Returns whether black serves some texel better than the 4-colour palette `four`.
  bool cluster_fit3(const Candidate& four, Candidate& best) {
    // black can serve a texel better only if its error as black is below the whole block's 4-colour error
    int min_black = INT_MAX;
    for (int i = 0; i < 16; ++i) {
      int black = 0;
      for (int c = 0; c < 3; ++c) black += w_[c] * o_[c][i] * o_[c][i];
      min_black = std::min(min_black, black);
    }
    if (uint64_t(min_black) >= four.err) return false;
    bool use[16];
    int used = 0;
    int pal[3][4];
    palette(four.c0, four.c1, pal);
    for (int i = 0; i < 16; ++i) {
      int black = 0, err4 = INT_MAX;
      for (int c = 0; c < 3; ++c) black += w_[c] * o_[c][i] * o_[c][i];
      for (int e = 0; e < 4; ++e) {
        int s = 0;
        for (int c = 0; c < 3; ++c) s += w_[c] * (pal[c][e] - o_[c][i]) * (pal[c][e] - o_[c][i]);
        err4 = std::min(err4, s);
      }
      use[i] = black > err4;
      used += use[i];
    }
    if (used == 0) return true;
    int order[16], n;
    sort_along(principal_axis(), use, order, n);
    // centred on the mean of the used texels: the partition of the largest Σ_c w_c (Σαt)²_c / det
    // (weights α = 1, 1/2, 0), as in PartitionTable; solved once
    Vec3 m{0, 0, 0};
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) m[c] += t_[c][order[i]];
    for (int c = 0; c < 3; ++c) m[c] /= float(n);
    Vec3 pre[17];
    pre[0] = {0, 0, 0};
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) pre[i + 1][c] = pre[i][c] + (t_[c][order[i]] - m[c]);
    float best_q = 0;
    int bi = -1, bj = 0;
    for (int i = 0; i <= n; ++i)
      for (int j = i; j <= n; ++j) {
        const float n0 = float(i), n2 = float(j - i), n1 = float(n - j);
        const float aa = n0 + n2 * 0.25f, bb = n1 + n2 * 0.25f, ab = n2 * 0.25f;
        const float det = aa * bb - ab * ab;
        if (!(det > 1e-4f)) continue;
        float num = 0;
        for (int c = 0; c < 3; ++c) {
          const float ax = pre[i][c] + pre[j][c];  // 2·Σαt
          num += wf_[c] * ax * ax;
        }
        if (num > best_q * det) best_q = num / det, bi = i, bj = j;
      }
    Partition p;
    bool solved = false;
    if (bi >= 0) {
      const float n0 = float(bi), n2 = float(bj - bi), n1 = float(n - bj);
      Vec3 ax;
      for (int c = 0; c < 3; ++c) ax[c] = (pre[bi][c] + pre[bj][c]) * 0.5f;
      solved = solve(n0 + n2 * 0.25f, n1 + n2 * 0.25f, n2 * 0.25f, ax, pre[n], p);
    }
    if (!solved) {  // all used texels in one cluster: a constant plus black
      try_points(m, m, Mode::Three, best);
      return used < 16;
    }
    for (int c = 0; c < 3; ++c) p.a[c] += m[c], p.b[c] += m[c];
    try_points(p.a, p.b, Mode::Three, best);
    return used < 16;
  }

  // Least squares on the codes of `best` (for E-PVTC against its CCC-corrected targets), re-quantised.
  void refine(Mode mode, Candidate& best, int iterations) {
    for (int it = 0; it < iterations && best.err != UINT64_MAX && best.err > 0; ++it) {
      targets_from(epvtc_ ? &best : nullptr);
      const bool four = epvtc_ || best.c0 > best.c1;
      const float alpha4[4] = {1.0f, 0.0f, 2.0f / 3.0f, 1.0f / 3.0f};
      const float alpha3[4] = {1.0f, 0.0f, 0.5f, -1.0f};  // -1: black, not part of the fit
      float aa = 0, bb = 0, ab = 0;
      Vec3 ax{0, 0, 0}, total{0, 0, 0};
      for (int i = 0; i < 16; ++i) {
        const float a = (four ? alpha4 : alpha3)[(best.codes >> (2 * i)) & 3];
        if (a < 0) continue;
        const float b = 1.0f - a;
        aa += a * a, bb += b * b, ab += a * b;
        for (int c = 0; c < 3; ++c) ax[c] += a * t_[c][i], total[c] += t_[c][i];
      }
      Partition p;
      if (!solve(aa, bb, ab, ax, total, p)) break;
      if (!try_points(p.a, p.b, mode, best)) break;
    }
  }

  // For the codes of `best` fixed, the exactly best raw fields of each channel under the profile: with
  // n_e, S_e, Q_e the count, sum and sum of squares of the targets coded e, a channel's error for a pair
  // is Σ_e n_e·v_e² − 2·v_e·S_e + Q_e, four terms per pair. `window` < 0 searches every pair, else the
  // pairs within ±window of the current fields. The fields must keep the mode's word order (4-colour:
  // c0 > c1; 3-colour: c0 ≤ c1), decided by R, then G, then B; the best pair per channel is kept for each
  // order (a > b, a = b, a < b) and the best valid combination is taken. The codes are then re-chosen.
  bool optimise_channels(Mode mode, Candidate& best, int window) {
    if (best.err == UINT64_MAX || best.err == 0) return false;
    targets_from(epvtc_ ? &best : nullptr);
    Fields f;
    if (!channel_fit(mode, epvtc_ || best.c0 > best.c1, best.codes, Fields::of(best.c0, best.c1), window, f))
      return false;
    return try_words(f.word(0), f.word(1), mode, best);
  }

  // The fields of optimise_channels for the codes `codes` (of a palette in 4-colour mode if `four`) against
  // the current targets, within ±window of `cur` (every pair if window < 0).
  bool channel_fit(Mode mode, bool four, uint32_t codes, const Fields& cur, int window, Fields& f) const {
    float bestc[3][3];  // [channel][order] error
    int pair[3][3][2];
    for (int c = 0; c < 3; ++c) {
      float n[4] = {0, 0, 0, 0}, sum[4] = {0, 0, 0, 0};
      for (int i = 0; i < 16; ++i) {
        const int e = (codes >> (2 * i)) & 3;
        n[e] += 1, sum[e] += t_[c][i];
      }
      const int maxf = kFieldMax[c];
      const int alo = window < 0 ? 0 : std::max(0, cur.f[0][c] - window);
      const int ahi = window < 0 ? maxf : std::min(maxf, cur.f[0][c] + window);
      const int blo = window < 0 ? 0 : std::max(0, cur.f[1][c] - window);
      const int bhi = window < 0 ? maxf : std::min(maxf, cur.f[1][c] + window);
      for (int o = 0; o < 3; ++o) bestc[c][o] = INFINITY;
      for (int a = alo; a <= ahi; ++a) {
        for (int b = blo; b <= bhi; ++b) {
          const std::array<uint8_t, 4> pal = channel_palette(p_.profile, a, b, kBits[c], four);
          const float v[4] = {float(pal[0]), float(pal[1]), float(pal[2]), float(pal[3])};
          float err = 0;
          for (int e = 0; e < 4; ++e) err += v[e] * (n[e] * v[e] - 2.0f * sum[e]);
          const int o = a > b ? 0 : a == b ? 1 : 2;
          if (err < bestc[c][o]) bestc[c][o] = err, pair[c][o][0] = a, pair[c][o][1] = b;
        }
      }
    }
    // valid order combinations: the first unequal channel decides (4-colour: a > b; 3-colour: a < b or all equal)
    const int want = mode == Mode::Four ? 0 : 2;
    float best_total = INFINITY;
    int choice[3] = {-1, -1, -1};
    for (int o0 = 0; o0 < 3; ++o0)
      for (int o1 = 0; o1 < 3; ++o1)
        for (int o2 = 0; o2 < 3; ++o2) {
          const int ord[3] = {o0, o1, o2};
          int decide = 1;
          for (int c = 0; c < 3 && decide == 1; ++c) decide = ord[c];
          if (!(decide == want || (mode == Mode::Three && decide == 1))) continue;
          float total = 0;
          for (int c = 0; c < 3; ++c) total += float(w_[c]) * bestc[c][ord[c]];
          if (total < best_total) best_total = total, choice[0] = o0, choice[1] = o1, choice[2] = o2;
        }
    if (choice[0] < 0) return false;
    for (int c = 0; c < 3; ++c) f.f[0][c] = pair[c][choice[c]][0], f.f[1][c] = pair[c][choice[c]][1];
    return true;
  }

  void optimise(Mode mode, Candidate& best, int window, int iterations) {
    for (int it = 0; it < iterations && optimise_channels(mode, best, window); ++it) {
    }
  }

  // The weighted squared errors of a palette split by channel, for the trials of the descent that change
  // one channel's fields only: such a trial recomputes one channel and adds the other two from here.
  struct ChannelCache {
    uint16_t c0 = 0, c1 = 0;
    bool valid = false;
    V4f others[3][4][4];  // [changed channel][entry][texel quad]: the sum of the other two channels
  };
  void fill_cache(const Candidate& best, ChannelCache& cc) const {
    int pal[3][4];
    palette(best.c0, best.c1, pal);
    V4f e[3][4][4];
    for (int c = 0; c < 3; ++c)
      for (int en = 0; en < 4; ++en)
        for (int v = 0; v < 4; ++v) {
          const V4f d = float(pal[c][en]) - ov_[c][v];
          e[c][en][v] = wf_[c] * d * d;
        }
    for (int c = 0; c < 3; ++c)
      for (int en = 0; en < 4; ++en)
        for (int v = 0; v < 4; ++v) cc.others[c][en][v] = e[(c + 1) % 3][en][v] + e[(c + 2) % 3][en][v];
    cc.c0 = best.c0, cc.c1 = best.c1, cc.valid = true;
  }

  // try_words for fields f that differ from best's in channel c only. Where the words keep best's order
  // (so the mode and the other channels' entries stay), the error comes from the cache: the same exact
  // integer sums as eval (in float, every partial sum below 2^24), so the same decisions.
  bool try_channel(const Fields& f, int c, Mode mode, Candidate& best, ChannelCache& cc) const {
    const uint16_t a = f.word(0), b = f.word(1);
    const bool same_order = mode == Mode::Four ? a > b && best.c0 > best.c1 : a < b && best.c0 < best.c1;
    if (epvtc_ || !same_order) return try_words(a, b, mode, best);
    if (!cc.valid || cc.c0 != best.c0 || cc.c1 != best.c1) fill_cache(best, cc);
    const std::array<uint8_t, 4> pal = channel_palette(p_.profile, f.f[0][c], f.f[1][c], kBits[c], mode == Mode::Four);
    const float p[4] = {float(pal[0]), float(pal[1]), float(pal[2]), float(pal[3])};
    V4f bestv[4];
    for (int v = 0; v < 4; ++v) bestv[v] = V4f{} + INFINITY;
    for (int e = 0; e < 4; ++e)
      for (int v = 0; v < 4; ++v) {
        const V4f d = p[e] - ov_[c][v];
        const V4f err = cc.others[c][e][v] + wf_[c] * d * d;
        bestv[v] = err < bestv[v] ? err : bestv[v];
      }
    const V4f sum = (bestv[0] + bestv[1]) + (bestv[2] + bestv[3]);
    if (!(uint64_t((sum[0] + sum[1]) + (sum[2] + sum[3])) < best.err)) return false;
    best.c0 = a, best.c1 = b;
    best.err = eval(a, b, &best.codes, &best.alpha);
    return true;
  }

  // Coordinate descent over the six raw endpoint fields on the true (quantised, profile) error.
  void descend(Mode mode, Candidate& best, bool wide) const {
    if (best.err == UINT64_MAX) return;
    const int max_passes = wide ? 32 : 2;
    ChannelCache cc;
    for (int pass = 0; pass < max_passes && best.err > 0; ++pass) {
      bool improved = false;
      for (int c = 0; c < 3; ++c) {
        for (int e = 0; e < 2; ++e)
          for (int d : {1, -1, 2, -2}) {
            if (!wide && (d == 2 || d == -2)) continue;
            Fields f = Fields::of(best.c0, best.c1);
            f.f[e][c] += d;
            if (f.f[e][c] < 0 || f.f[e][c] > kFieldMax[c]) continue;
            improved |= try_channel(f, c, mode, best, cc);
          }
        if (wide)
          for (int d0 : {1, -1})
            for (int d1 : {1, -1}) {
              Fields f = Fields::of(best.c0, best.c1);
              f.f[0][c] += d0, f.f[1][c] += d1;
              if (f.f[0][c] < 0 || f.f[0][c] > kFieldMax[c] || f.f[1][c] < 0 || f.f[1][c] > kFieldMax[c]) continue;
              improved |= try_channel(f, c, mode, best, cc);
            }
      }
      if (!improved) break;
    }
  }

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

}  // namespace

namespace {
void write_block(const Candidate& c, bool bc2, uint8_t* out) {
  if (bc2) store_le64(out, c.alpha), out += 8;
  store_le16(out, c.c0);
  store_le16(out + 2, c.c1);
  store_le32(out + 4, c.codes);
}

uint64_t encode_block(const BlockTexels& texels, const BlockEncodeParams& p, bool bc2, uint8_t* out) {
  BlockEncodeParams q = p;
  if (p.even_precision) q.weights = kEvenPrecisionWeights;
  const Candidate c = BlockFit(texels, q, bc2).run();
  write_block(c, bc2, out);
  return c.err;
}
}  // namespace

uint64_t encode_pvtc_block(const BlockTexels& texels, const BlockEncodeParams& p, uint8_t out[8]) {
  return encode_block(texels, p, false, out);
}

uint64_t encode_epvtc_block(const BlockTexels& texels, const BlockEncodeParams& p, uint8_t out[16]) {
  return encode_block(texels, p, true, out);
}

}  // namespace pvtc
