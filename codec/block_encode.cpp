// The block encoders: the quality levels of block_encode.h as one search per block (BlockFit::run), the
// closed forms of constant and single-colour blocks, and the tables they read. The parts of the search are
// in block_error.cpp, block_cluster_fit.cpp and block_descent.cpp (block_fit.h lists them).
#include "codec/block_encode.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "codec/block_fit.h"
#include "codec/ccc.h"
#include "util/endian.h"

namespace pvtc {

namespace detail {

// Nearest raw field for each 8-bit value (ties to the lower field).
NearestField::NearestField() {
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
const NearestField& nearest_field() {
  static const NearestField t;
  return t;
}

namespace {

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

}  // namespace

BlockFit::BlockFit(const BlockTexels& t, const BlockEncodeParams& p, bool epvtc) : p_(p), epvtc_(epvtc) {
  for (int i = 0; i < 16; ++i)
    for (int c = 0; c < 3; ++c) o_[c][i] = t[i][c];
  for (int c = 0; c < 3; ++c) w_[c] = p.weights[c], wf_[c] = float(p.weights[c]);
  for (int i = 0; i < 16; ++i)
    for (int c = 0; c < 3; ++c) ov_[c][i / 4][i % 4] = float(o_[c][i]);
  wsum_ = w_[0] + w_[1] + w_[2];
  for (int k = 0; k < 16; ++k) off_[k] = ccc_offset(p.ccc, k);
}

Candidate BlockFit::run() {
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

// A constant PVTC block (common: background) in closed form. Every texel takes the same code, so the
// optimum is the best single code: E0 on the nearest fields (the other word free, so any order; it also
// covers black, 0 being an endpoint value), or P2, P3 (4-colour) or the midpoint (3-colour) from the
// single-colour tables, each over the field orders its mode allows. The error is 16 × one texel's.
Candidate BlockFit::constant_block() const {
  const auto& nf = nearest_field().q;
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
    const Fields g = best_single_fields(v, e, e == 2 ? Mode::Three : Mode::Four, &err);
    if (err == INT_MAX || 16 * uint64_t(err) >= best.err) continue;
    best.c0 = g.word(0), best.c1 = g.word(1), best.codes = kAllCodes[e], best.err = 16 * uint64_t(err);
  }
  return best;
}

// The fields of entry e of the single-colour tables for the colour v, combined over the per-channel field
// orders that give `mode` (the first unequal channel decides: 4-colour a > b; 3-colour a < b or all
// equal); *err_out: the weighted squared error of one texel (INT_MAX if no order fits).
Fields BlockFit::best_single_fields(const int v[3], int e, Mode mode, int* err_out) const {
  const SingleColour& sc = single_colour(p_.profile);
  int best_err = INT_MAX;
  Fields bf{};
  for (int x = 0; x < 27; ++x) {
    const std::array<int, 3> ord = order_combination(x);
    const int decide = deciding_order(ord.data());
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

// The best 4-colour interpolated entry for one colour m, per channel from the single-colour tables,
// over the orders of the fields that give c0 > c1.
void BlockFit::single(const Vec3& m, Candidate& best) const {
  int v[3];
  for (int c = 0; c < 3; ++c) v[c] = int(std::lround(std::clamp(m[c], 0.0f, 255.0f)));
  for (int e = 0; e < 2; ++e) {  // 4-colour BC1 needs c0 > c1, and BC2 is written with c0 > c1
    int err;
    const Fields bf = best_single_fields(v, e, Mode::Four, &err);
    if (err != INT_MAX) try_words(bf.word(0), bf.word(1), Mode::Four, best);
  }
}

}  // namespace detail

namespace {
using detail::BlockFit;
using detail::Candidate;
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
