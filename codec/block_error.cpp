// The block encoder's error metric (block_fit.h): a candidate's palette is the decoder's own (palette.h),
// the error the weighted sum of squares of the best code (and for E-PVTC the best CCC) of every texel. The
// plain error is vectorised over four texels at a time in exact float arithmetic.
#include <algorithm>
#include <climits>
#include <cmath>

#include "codec/block_fit.h"

namespace pvtc::detail {

// The decoder's palette (palette.h; BC2 is always 4-colour), by channel.
void BlockFit::palette(uint16_t c0, uint16_t c1, int pal[3][4]) const {
  const std::array<Rgba8, 4> rgba = bc1_palette(c0, c1, p_.profile, epvtc_);
  for (int e = 0; e < 4; ++e) pal[0][e] = rgba[e].r, pal[1][e] = rgba[e].g, pal[2][e] = rgba[e].b;
}

// Weighted squared error of the best code (and for E-PVTC the best CCC) of every texel.
uint64_t BlockFit::eval(uint16_t c0, uint16_t c1, uint32_t* codes, uint64_t* alpha) const {
  int pal[3][4];
  palette(c0, c1, pal);
  return epvtc_ ? eval_ccc(pal, codes, alpha) : eval_plain(pal, codes);
}

// The error alone (no codes): most candidates of the searches lose, and only a winner needs its codes.
uint64_t BlockFit::eval_err(uint16_t c0, uint16_t c1) const {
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
uint64_t BlockFit::eval_plain(const int pal[3][4], uint32_t* codes) const {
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

int BlockFit::ccc_error(const int p[3], int i, int k) const {
  int err = 0;
  for (int c = 0; c < 3; ++c) {
    const int d = std::clamp(p[c] + off_[k], 0, 255) - o_[c][i];
    err += w_[c] * d * d;
  }
  return err;
}

// Best CCC code of texel i for palette entry p: exhaustive, or (in the search) the three codes around
// the unclamped optimum, the weighted mean of the residuals (exact wherever no corrected value clamps).
int BlockFit::best_ccc(const int p[3], int i, int* k_out) const {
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

uint64_t BlockFit::eval_ccc(const int pal[3][4], uint32_t* codes, uint64_t* alpha) const {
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

// Evaluates the endpoint words a, b in `mode`; keeps the result in `best` if it is lower. BC1 orders
// the words by mode (c0 > c1: 4-colour); BC2 must still write c0 > c1 (SPEC §2).
bool BlockFit::try_words(uint16_t a, uint16_t b, Mode mode, Candidate& best) const {
  uint16_t c0, c1;
  if (mode == Mode::Four) {
    c0 = std::max(a, b), c1 = std::min(a, b);
    if (c0 == c1 && epvtc_) {
      // A constant colour: E0 (or E1 for word 0) carries it exactly; the other word only keeps c0 > c1.
      if (c0 > 0)
        c1 = uint16_t(c0 - 1);
      else
        c0 = 1;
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

bool BlockFit::try_points(const Vec3& a, const Vec3& b, Mode mode, Candidate& best) const {
  const auto& q = nearest_field().q;
  int fa[3], fb[3];
  for (int c = 0; c < 3; ++c) {
    fa[c] = q[c][int(std::lround(std::clamp(a[c], 0.0f, 255.0f)))];
    fb[c] = q[c][int(std::lround(std::clamp(b[c], 0.0f, 255.0f)))];
  }
  return try_words(pack565(fa[0], fa[1], fa[2]), pack565(fb[0], fb[1], fb[2]), mode, best);
}

void BlockFit::fill_cache(const Candidate& best, ChannelCache& cc) const {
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
bool BlockFit::try_channel(const Fields& f, int c, Mode mode, Candidate& best, ChannelCache& cc) const {
  const uint16_t a = f.word(0), b = f.word(1);
  const bool same_order = mode == Mode::Four ? a > b && best.c0 > best.c1 : a < b && best.c0 < best.c1;
  if (epvtc_ || !same_order) return try_words(a, b, mode, best);
  if (!cc.valid || cc.c0 != best.c0 || cc.c1 != best.c1) fill_cache(best, cc);
  const std::array<int, 4> pal = channel_palette(p_.profile, f.f[0][c], f.f[1][c], kBits[c], mode == Mode::Four);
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

}  // namespace pvtc::detail
