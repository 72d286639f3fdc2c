// The block encoder's endpoint searches on the quantised profile palette (block_fit.h): for fixed codes the
// exactly best fields of each channel, and a coordinate descent over the six raw endpoint fields.
#include <algorithm>
#include <array>
#include <cmath>

#include "codec/block_fit.h"

namespace pvtc::detail {

// For the codes of `best` fixed, the exactly best raw fields of each channel under the profile: with
// n_e, S_e, Q_e the count, sum and sum of squares of the targets coded e, a channel's error for a pair
// is Σ_e n_e·v_e² − 2·v_e·S_e + Q_e, four terms per pair. `window` < 0 searches every pair, else the
// pairs within ±window of the current fields. The fields must keep the mode's word order (4-colour:
// c0 > c1; 3-colour: c0 ≤ c1), decided by R, then G, then B; the best pair per channel is kept for each
// order (a > b, a = b, a < b) and the best valid combination is taken. The codes are then re-chosen.
bool BlockFit::optimise_channels(Mode mode, Candidate& best, int window) {
  if (best.err == UINT64_MAX || best.err == 0) return false;
  targets_from(epvtc_ ? &best : nullptr);
  Fields f;
  if (!channel_fit(mode, epvtc_ || best.c0 > best.c1, best.codes, Fields::of(best.c0, best.c1), window, f))
    return false;
  return try_words(f.word(0), f.word(1), mode, best);
}

// The fields of optimise_channels for the codes `codes` (of a palette in 4-colour mode if `four`) against
// the current targets, within ±window of `cur` (every pair if window < 0).
bool BlockFit::channel_fit(Mode mode, bool four, uint32_t codes, const Fields& cur, int window, Fields& f) const {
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
    // The channel's palette (channel_palette() in palette.h) written out with E0 hoisted: this is the
    // hottest loop of max, and the call measured about 20% slower there.
    for (int a = alo; a <= ahi; ++a) {
      const float ea = float(expand_bits(a, kBits[c]));
      for (int b = blo; b <= bhi; ++b) {
        const ChannelEntries& en = channel_entries_lut(p_.profile, a, b, kBits[c]);
        const float v[4] = {ea, float(expand_bits(b, kBits[c])), float(four ? en.p2 : en.mid), float(four ? en.p3 : 0)};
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
  for (int x = 0; x < 27; ++x) {
    const std::array<int, 3> ord = order_combination(x);
    const int decide = deciding_order(ord.data());
    if (!(decide == want || (mode == Mode::Three && decide == 1))) continue;
    float total = 0;
    for (int c = 0; c < 3; ++c) total += float(w_[c]) * bestc[c][ord[c]];
    if (total < best_total) best_total = total, choice[0] = ord[0], choice[1] = ord[1], choice[2] = ord[2];
  }
  if (choice[0] < 0) return false;
  for (int c = 0; c < 3; ++c) f.f[0][c] = pair[c][choice[c]][0], f.f[1][c] = pair[c][choice[c]][1];
  return true;
}

void BlockFit::optimise(Mode mode, Candidate& best, int window, int iterations) {
  for (int it = 0; it < iterations && optimise_channels(mode, best, window); ++it) {
  }
}

// Coordinate descent over the six raw endpoint fields on the true (quantised, profile) error.
void BlockFit::descend(Mode mode, Candidate& best, bool wide) const {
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

}  // namespace pvtc::detail
