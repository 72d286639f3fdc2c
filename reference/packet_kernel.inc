// The packet loop's body (packet_loop.h), written once over a lane backend V and included by
// packet_loop_sse2.cpp and packet_loop_avx2.cpp after each defines V, the second under an AVX2 target
// region. Everything here has internal linkage, so the two copies never meet at link time.
//
// V provides: I (eight int32 lanes) and F (eight fp32 lanes) with set/add/sub/mul/and/andnot/compare/select,
// min/max, shifts, fp32 → int32 conversion in the current rounding mode (round to nearest even, as
// round_even), movemask, hmin, load/store; fetch_word (the 32 bits at byte offsets idx, clamped to a limit and
// shifted down, so byte 0 is the texel at idx and no byte past the buffer is read), gather (32-bit table
// entries) and madd (pmaddwd); a Color of eight RGBA pixels in 16-bit lanes, with blend (premultiplied over
// of eight RGBA8 source words) and store.

namespace pvtc::reference {
namespace {

// lerp8 (fast_taps.h) of a and b per lane as one multiply-add: `pair` holds a in its low 16 bits and b in its
// high 16, `weights` 256 − w and w likewise; ((256 − w)·a + w·b + 128) >> 8 equals a + ((w·(b − a) + 128) >> 8)
// since 256·a is a multiple of 256 (fixed8_color.h), and every operand fits a signed 16-bit lane.
template <class V>
typename V::I packet_lerp(typename V::I weights, typename V::I pair) {
  return V::template srli<8>(V::add(V::madd(pair, weights), V::set(int32_t(128))));
}

template <class V>
typename V::I packet_weights(typename V::I w) {
  return V::bor(V::sub(V::set(int32_t(256)), w), V::template slli<16>(w));
}

// Two lanes' 8-bit values as one lerp's pair.
template <class V>
typename V::I packet_pair(typename V::I a, typename V::I b) {
  return V::bor(a, V::template slli<16>(b));
}

template <class V>
struct PacketAxis {
  typename V::I i0, i1, w;
};

// clamp_taps (fast_taps.h) per lane.
template <class V>
PacketAxis<V> packet_taps(typename V::F s, float scale, int32_t size) {
  using I = typename V::I;
  const I u = V::sub(V::cvt_rne(V::mul(s, V::set(scale))), V::set(int32_t(128)));
  const I i = V::template srai<8>(u);
  const I lo = V::set(int32_t(0)), hi = V::set(size - 1);
  return {V::clamp(i, lo, hi), V::clamp(V::add(i, V::set(int32_t(1))), lo, hi), V::band(u, V::set(int32_t(255)))};
}

// The y lerps of each layer's two x lerps v[layer][row], then the z (layer) lerp.
template <class V>
typename V::I packet_lerp_yz(typename V::I wy, typename V::I wz, const typename V::I (&v)[2][2]) {
  return packet_lerp<V>(wz, packet_pair<V>(packet_lerp<V>(wy, packet_pair<V>(v[0][0], v[0][1])),
                                           packet_lerp<V>(wy, packet_pair<V>(v[1][0], v[1][1]))));
}

// The filtered value's index into PacketFrame::source: the x, y, then z (or layer) lerps of Fixed8Filter
// (sample_fetch.h), on the channel and for E-PVTC the CCC alpha. A word fetched at the first x tap holds both x
// taps' texels (bytes 0 and C); where the second tap is clamped onto the first, the x weight is 0, which gives
// the first texel as lerp8(w, a, a) does.
template <class V, Format Fmt>
typename V::I packet_value_index(const PacketFrame& f, const PacketAxis<V>& x, const PacketAxis<V>& y,
                                 const PacketAxis<V>& z) {
  using I = typename V::I;
  constexpr int C = Fmt == Format::EPVTC ? 2 : 1;
  const I bytes02 = V::set(int32_t(0x00FF00FF));
  const I col = C == 2 ? V::add(x.i0, x.i0) : x.i0;
  const I wx = packet_weights<V>(V::band(V::gt(x.i1, x.i0), x.w)), wy = packet_weights<V>(y.w),
          wz = packet_weights<V>(z.w);
  const I rows[2] = {V::mullo(y.i0, V::set(f.row_stride)), V::mullo(y.i1, V::set(f.row_stride))};
  const I layers[2] = {V::mullo(z.i0, V::set(f.layer_stride)), V::mullo(z.i1, V::set(f.layer_stride))};
  I ch[2][2], al[2][2];
  for (int l = 0; l < 2; ++l)
    for (int r = 0; r < 2; ++r) {
      const I w = V::fetch_word(f.texels, V::add(V::add(layers[l], rows[r]), col), f.bytes - 4);
      if constexpr (C == 1) {
        const I t = V::band(w, V::set(int32_t(0xFFFF)));  // the two taps' texels, bytes 0 and 1
        ch[l][r] = packet_lerp<V>(wx, V::band(V::bor(t, V::template slli<8>(t)), bytes02));
      } else {
        ch[l][r] = packet_lerp<V>(wx, V::band(w, bytes02));
        al[l][r] = packet_lerp<V>(wx, V::band(V::template srli<8>(w), bytes02));
      }
    }
  const I c = packet_lerp_yz<V>(wy, wz, ch);
  if constexpr (C == 1)
    return c;
  else
    return V::bor(V::template slli<8>(c), packet_lerp_yz<V>(wy, wz, al));
}

template <class V, Format Fmt>
void packet_loop(const PacketFrame& f, Packet& p) {
  using I = typename V::I;
  using F = typename V::F;
  // The shader's x = fx·du and y = fy·dv, which do not depend on the slice (renderer.cpp).
  const F fx = V::add(V::to_float(V::add(V::set(int32_t(p.px)), V::lane_index())), V::set(0.5f));
  const float fy = float(p.py) + 0.5f;
  F xu[3], yv[3];
  for (int a = 0; a < 3; ++a) {
    xu[a] = V::mul(fx, V::set(f.du[a]));
    yv[a] = V::set(fy * f.dv[a]);
  }
  I next = V::load(p.first);
  const I last = V::load(p.last);
  I pending = V::gt(last, next);
  typename V::Color dst = V::clear();
  while (V::movemask(pending)) {
    const int32_t k = V::hmin(V::select(pending, next, V::set(INT32_MAX)));
    const I kv = V::set(k);
    I active = V::band(V::eq(next, kv), pending);
    F v[3];
    for (int a = 0; a < 3; ++a) v[a] = V::add(V::add(V::set(f.base[a][k]), xu[a]), yv[a]);
    F s0 = v[0], s1 = v[1];
    if constexpr (Fmt != Format::Raw) {
      s0 = V::mul(s0, V::set(f.st_scale[0]));
      s1 = V::mul(s1, V::set(f.st_scale[1]));
    }
    const PacketAxis<V> tx = packet_taps<V>(s0, f.tap_scale[0], f.size[0]);
    const PacketAxis<V> ty = packet_taps<V>(s1, f.tap_scale[1], f.size[1]);
    const PacketAxis<V> tz = packet_taps<V>(v[2], f.tap_scale[2], f.size[2]);
    int active_bits = V::movemask(active);
    p.tested += uint64_t(__builtin_popcount(unsigned(active_bits)));
    if (f.empty) {
      const uint32_t sh = f.empty_shift;
      const I brick =
          V::add(V::mullo(V::add(V::mullo(V::srl(tz.i0, sh), V::set(int32_t(f.empty_ny))), V::srl(ty.i0, sh)),
                          V::set(int32_t(f.empty_nx))),
                 V::srl(tx.i0, sh));
      const I flag = V::band(V::fetch_word(f.empty, brick, INT32_MAX), V::set(int32_t(255)));
      const I in_empty = V::andnot(V::eq(flag, V::set(int32_t(0))), active);
      if (const int empty_bits = V::movemask(in_empty)) {
        alignas(32) int32_t n[kPacketLanes], i[kPacketLanes], j[kPacketLanes], l[kPacketLanes];
        V::store(n, next);
        V::store(i, tx.i0);
        V::store(j, ty.i0);
        V::store(l, tz.i0);
        for (uint32_t lane = 0; lane < kPacketLanes; ++lane)
          if (empty_bits & (1 << lane))
            n[lane] = int32_t(f.jump(p.jump_context, lane, uint32_t(k), i[lane], j[lane], l[lane])) + 1;
        next = V::load(n);
        active = V::andnot(in_empty, active);
        active_bits &= ~empty_bits;
      }
    }
    next = V::select(active, V::add(kv, V::set(int32_t(1))), next);
    if (active_bits) {
      p.filtered += uint64_t(__builtin_popcount(unsigned(active_bits)));
      const I index = packet_value_index<V, Fmt>(f, tx, ty, tz);
      V::blend(dst, V::band(V::gather(f.source, index), active));
    }
    pending = V::gt(last, next);
  }
  V::store_pixels(dst, p.out, p.lanes);
}

void packet_dispatch(Format format, const PacketFrame& f, Packet& p) {
  switch (format) {
    case Format::Raw:
      return packet_loop<Lanes, Format::Raw>(f, p);
    case Format::PVTC:
      return packet_loop<Lanes, Format::PVTC>(f, p);
    case Format::EPVTC:
      return packet_loop<Lanes, Format::EPVTC>(f, p);
    default:  // ASTC: sampled as PVTC (sampled_format.h; render_texels passes PVTC already)
      return packet_loop<Lanes, Format::PVTC>(f, p);
  }
}

}  // namespace
}  // namespace pvtc::reference
