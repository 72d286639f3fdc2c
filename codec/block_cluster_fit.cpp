// The block encoder's least-squares fits (block_fit.h): the fit targets and their principal axis, the
// extremes along an axis, the 4-cluster fit over every ordered partition (and over the distinct texels
// only), the 3-colour fit of the texels black does not serve, and least squares on a candidate's codes.
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>

#include "codec/block_fit.h"

namespace pvtc::detail {

namespace {

// The 4-cluster least-squares fit of 16 texels, per partition (i, j, k): clusters [0, i) → E0, [i, j) → P2,
// [j, k) → P3, [k, 16) → E1, weights α = 1, 2/3, 1/3, 0 of E0 and β = 1 − α of E1. With the targets
// centred on their mean (Σt = 0, so Σβt = −Σαt) the least-squares fit explains
//   q = Σ_c w_c (Σ α t_c)² · Σ(α + β)² / det = 16 · Σ_c w_c (Σ α t_c)² / det,  det = Σα²·Σβ² − (Σαβ)²,
// of the squared error, so the best partition is the one of the largest Σ_c w_c (S_i + S_j + S_k)²_c / det
// (S: prefix sums of the centred targets; the constant 16/9 dropped). The table holds 1/det (0 for the
// singular partitions, which the single-colour fit covers). Centring keeps q small, so that float
// rounding does not decide between partitions whose true residuals differ.
struct PartitionTable {
  static constexpr int kCount = 969;   // C(19, 3)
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

}  // namespace

// Fit targets: the originals, or for E-PVTC the originals minus the CCC correction of a candidate.
void BlockFit::targets_from(const Candidate* c) {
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

Vec3 BlockFit::principal_axis() const {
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

Vec3 BlockFit::endpoint_axis(const Candidate& c) const {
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
void BlockFit::minmax(const Vec3& axis, Mode mode, Candidate& best) const {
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

void BlockFit::sort_along(const Vec3& axis, const bool* use, int order[16], int& n) const {
  float key[16];
  n = 0;
  for (int i = 0; i < 16; ++i) {
    if (use && !use[i]) continue;
    key[i] = t_[0][i] * axis[0] + t_[1][i] * axis[1] + t_[2][i] * axis[2];
    order[n++] = i;
  }
  std::sort(order, order + n, [&](int a, int b) { return key[a] < key[b] || (key[a] == key[b] && a < b); });
}

// Least-squares endpoints of a partition (α: weight of endpoint a per cluster, n: counts, s: sums).
// Returns false if the system is singular (one cluster only).
bool BlockFit::solve(float aa, float bb, float ab, const Vec3& ax, const Vec3& total, Partition& out) const {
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
void BlockFit::cluster_fit4(const Vec3& axis, int keep, Candidate& best) const {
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
void BlockFit::solve_centred4(float n0, float n2, float n3, float n1, const Vec3& ax, const Vec3& total, const Vec3& m,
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
bool BlockFit::cluster_fit4_unique(const int order[16], Candidate& best) const {
  // cnt, pre: prefix counts and sums (of the centred targets) over the distinct texels, padded by 4 for
  // the vectors over k
  const Vec3& m = mean();
  float cnt[21], pre[3][21];
  int nu = 0;
  cnt[0] = 0, pre[0][0] = pre[1][0] = pre[2][0] = 0;
  for (int i = 0; i < 16; ++i) {
    const int x = order[i];
    const bool same =
        i > 0 && t_[0][x] == t_[0][order[i - 1]] && t_[1][x] == t_[1][order[i - 1]] && t_[2][x] == t_[2][order[i - 1]];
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
bool BlockFit::cluster_fit3(const Candidate& four, Candidate& best) {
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
void BlockFit::refine(Mode mode, Candidate& best, int iterations) {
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

}  // namespace pvtc::detail
