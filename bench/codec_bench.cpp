// Codec benchmark (docs/bench-codec.md): PSNR per format and quality level, encode speed single- and
// multi-threaded, decode speed against memcpy, for PVTC/E-PVTC and the peer encoders (libsquish, Mesa's own encoder
// through GL), on the synthetic vortex, jet and head data sets (pvtc::data). Results are printed as a table and as
// JSON.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include <squish.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bench/codec_peer.h"
#include "codec/block_decode.h"
#include "codec/block_encode.h"
#include "codec/ccc.h"
#include "codec/group_codec.h"
#include "codec/metrics.h"
#include "data/generators/datasets.h"
#include "data/generators/resample.h"
#include "gpu/context.h"
#include "gpu/mesa_encoder.h"
#include "util/endian.h"

namespace pvtc::bench {
namespace {

using Steps = std::span<const std::span<const uint8_t>>;

// The block texels of a group as RGBA (a = 255) in squish's input order, padding replicated.
void gather_rgba(Extent3 e, Steps steps, uint32_t i, uint32_t j, uint32_t z, uint8_t rgba[64]) {
  for (uint32_t r = 0; r < 4; ++r)
    for (uint32_t c = 0; c < 4; ++c) {
      const uint64_t v = e.index(std::min(4 * i + c, e.x - 1), std::min(4 * j + r, e.y - 1), z);
      uint8_t* p = rgba + 4 * (4 * r + c);
      p[0] = steps[0][v], p[1] = steps[1][v], p[2] = steps[2][v], p[3] = 255;
    }
}

// For a peer that knows nothing of the CCC: the best code per texel for the block's decoded DXT3 colour
// ("E-PVTC with a colour fitted to the uncorrected values"), written into the block's alpha.
void choose_ccc(uint8_t* block16, const uint8_t rgba[64]) {
  Rgba8 t[16];
  decode_bc2_block(block16, DecodeProfile::Ideal, t);
  uint64_t alpha = 0;
  for (int k = 0; k < 16; ++k) {
    int best = 1 << 30, bk = 7;
    for (int code = 0; code < 16; ++code) {
      const uint8_t ch[3] = {t[k].r, t[k].g, t[k].b};
      int err = 0;
      for (int c = 0; c < 3; ++c) {
        const int d = ccc_correct8(CccFormula::Exact, ch[c], code) - rgba[4 * k + c];
        err += d * d;
      }
      if (err < best) best = err, bk = code;
    }
    alpha |= uint64_t(bk) << (4 * k);
  }
  store_le64(block16, alpha);
}

// libsquish on every block; for BC2 its DXT3 colour with the best CCC per texel chosen afterwards
// (squish knows nothing of the CCC, so this is "E-PVTC with a colour fitted to the uncorrected values").
PeerEncoder squish_peer(std::string name, Format f, int flags) {
  PeerEncoder p;
  p.name = std::move(name);
  p.format = f;
  p.parallel = true;
  p.encode = [f, flags](Extent3 e, Steps steps) {
    const uint32_t bx = blocks_x(f, e), by = blocks_y(f, e);
    const size_t bb = format_info(f).block_bytes;
    std::vector<uint8_t> out(*group_bytes(f, e));
    const uint64_t n = uint64_t(bx) * by * e.z;
    tbb::parallel_for(tbb::blocked_range<uint64_t>(0, n, 16), [&](const tbb::blocked_range<uint64_t>& r) {
      uint8_t rgba[64];
      for (uint64_t b = r.begin(); b != r.end(); ++b) {
        const uint32_t i = uint32_t(b % bx), j = uint32_t(b / bx % by), z = uint32_t(b / (uint64_t(bx) * by));
        gather_rgba(e, steps, i, j, z, rgba);
        uint8_t* dst = out.data() + b * bb;
        squish::Compress(rgba, dst, flags);
        if (f == Format::EPVTC) choose_ccc(dst, rgba);
      }
    });
    return out;
  };
  return p;
}

// Mesa's own S3TC encoder through the GL driver (gpu/mesa_encoder.h; on llvmpipe Mesa's util/format
// packer), one GL context for the run, on the calling thread. For BC2 the CCC is chosen afterwards as for
// libsquish.
PeerEncoder mesa_peer(std::string name, Format f) {
  PeerEncoder p;
  p.name = std::move(name);
  p.format = f;
  p.parallel = false;
  p.encode = [f](Extent3 e, Steps steps) {
    static gpu::GlContext ctx;
    std::vector<uint8_t> out = gpu::mesa_encode_blocks(ctx, f, e, gpu::interleave_steps(e, steps));
    if (f == Format::EPVTC) {
      const uint32_t bx = blocks_x(f, e), by = blocks_y(f, e);
      uint8_t rgba[64];
      for (uint64_t b = 0; b < uint64_t(bx) * by * e.z; ++b) {
        gather_rgba(e, steps, uint32_t(b % bx), uint32_t(b / bx % by), uint32_t(b / (uint64_t(bx) * by)), rgba);
        choose_ccc(out.data() + b * 16, rgba);
      }
    }
    return out;
  };
  return p;
}

PeerEncoder pvtc_peer(Format f, Quality q, CccFormula ccc) {
  PeerEncoder p;
  p.name = std::string(f == Format::PVTC          ? "pvtc-"
                       : ccc == CccFormula::Exact ? "epvtc-"
                                                  : "epvtc-thesis-") +
           std::string(to_string(q));
  p.format = f;
  p.parallel = true;
  p.encode = [f, q, ccc](Extent3 e, Steps steps) {
    EncodeOptions o;
    o.format = f;
    o.quality = q;
    o.ccc = ccc;
    return encode_group(o, e, steps);
  };
  return p;
}

// The columns of the benchmark. Add peers here (see bench/codec_peer.h).
std::vector<PeerEncoder> peer_encoders() {
  std::vector<PeerEncoder> v;
  for (Quality q : {Quality::Fast, Quality::High, Quality::Max})
    v.push_back(pvtc_peer(Format::PVTC, q, CccFormula::Exact));
  v.push_back(squish_peer("squish-cluster", Format::PVTC, squish::kDxt1 | squish::kColourClusterFit));
  v.push_back(squish_peer("squish-iterative", Format::PVTC, squish::kDxt1 | squish::kColourIterativeClusterFit));
  v.push_back(mesa_peer("mesa-dxt1", Format::PVTC));
  for (Quality q : {Quality::Fast, Quality::High, Quality::Max}) {
    v.push_back(pvtc_peer(Format::EPVTC, q, CccFormula::Exact));
    v.push_back(pvtc_peer(Format::EPVTC, q, CccFormula::Thesis));
  }
  v.push_back(squish_peer("squish-dxt3-cluster+ccc", Format::EPVTC, squish::kDxt3 | squish::kColourClusterFit));
  v.push_back(mesa_peer("mesa-dxt3+ccc", Format::EPVTC));
  return v;
}

// CPU time of the calling thread: single-thread timings on a shared machine count only our own cycles
// (with max_allowed_parallelism 1, TBB runs the loop on the calling thread).
double thread_cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Groups {
  std::string name;
  Extent3 extent;
  std::vector<std::vector<std::vector<uint8_t>>> groups;  // [group][channel] voxels
};

// PVTC of one group with explicit channel weights (the even-precision study), padding replicated.
std::vector<uint8_t> encode_weighted(Extent3 e, Steps steps, Quality q, std::array<int, 3> w, bool even) {
  const uint32_t bx = blocks_x(Format::PVTC, e), by = blocks_y(Format::PVTC, e);
  std::vector<uint8_t> out(*group_bytes(Format::PVTC, e));
  BlockEncodeParams p;
  p.quality = q;
  p.weights = w;
  p.even_precision = even;
  const uint64_t n = uint64_t(bx) * by * e.z;
  tbb::parallel_for(tbb::blocked_range<uint64_t>(0, n, 16), [&](const tbb::blocked_range<uint64_t>& r) {
    uint8_t rgba[64];
    BlockTexels t;
    for (uint64_t b = r.begin(); b != r.end(); ++b) {
      gather_rgba(e, steps, uint32_t(b % bx), uint32_t(b / bx % by), uint32_t(b / (uint64_t(bx) * by)), rgba);
      for (int i = 0; i < 16; ++i) t[i] = {rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]};
      encode_pvtc_block(t, p, out.data() + b * 8);
    }
  });
  return out;
}

Groups make_data(const std::string& name, double scale, uint32_t steps) {
  data::GenerateOptions g;
  const data::DatasetInfo* info = data::find_dataset(name);
  if (!info) throw std::runtime_error("unknown data set " + name);
  g.size = data::scaled_extent(info->default_size, scale);
  g.steps = steps;
  const Animation a = quantize(data::generate(name, g));
  Groups out{name, a.extent, {}};
  for (uint32_t gi = 0; gi < group_count(Format::PVTC, a.step_count()); ++gi) {
    out.groups.emplace_back();
    for (uint32_t c = 0; c < 3; ++c)
      out.groups.back().push_back(a.steps[group_step(Format::PVTC, gi, c, a.step_count())]);
  }
  return out;
}

}  // namespace
}  // namespace pvtc::bench

int main(int argc, char** argv) {
  using namespace pvtc;
  using namespace pvtc::bench;
  CLI::App app{"codec benchmark: PVTC/E-PVTC encoders against libsquish (PSNR, encode and decode speed)"};
  std::vector<std::string> sets{"vortex", "jet", "head"};
  double scale = 0.5;
  uint32_t steps = 3;
  bool single = true;
  std::string json_out;
  std::vector<std::string> only;
  int repeat = 3;
  bool encode_only = false;
  app.add_option("--datasets", sets, "data sets (pvtc::data)")->capture_default_str();
  app.add_option("--scale", scale, "scale factor of the data sets' default sizes")->capture_default_str();
  app.add_option("--steps", steps, "time steps per data set (3 per group)")->capture_default_str();
  app.add_option("--single-thread", single, "also time every encoder on one thread")->capture_default_str();
  app.add_option("--repeat", repeat, "encode timings: the best of this many runs")->capture_default_str();
  app.add_flag("--encode-only", encode_only, "only the single-thread encode (for perf stat)");
  app.add_option("--only", only, "run only these columns (default: all)");
  app.add_option("--json", json_out, "write the results as JSON to this file");
  std::vector<std::string> weights{"1,1,1", "2,1,2", "1,2,1", "even"};
  bool precision = false;
  app.add_flag("--precision", precision, "run the uneven-precision study instead (per-step PSNR, PVTC high)");
  app.add_option("--weights", weights, "R,G,B weights of the precision study ('even': even_precision)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  if (precision) {
    // Per-step PSNR over the animation: steps in G (6-bit endpoints) against steps in R and B (5-bit).
    for (const auto& set : sets) {
      const Groups d = make_data(set, scale, steps);
      std::printf("\n%s %s x %zu steps (PVTC high, ideal profile)\n", set.c_str(), d.extent.to_string().c_str(),
                  d.groups.size() * 3);
      std::printf("  %-8s %8s %8s %8s %8s %8s %10s %10s %10s %10s\n", "weights", "PSNR", "R", "G", "B", "G-(R+B)/2",
                  "spread dB", "stddev dB", "jitter dB", "enc s");
      for (const auto& ws : weights) {
        std::array<int, 3> w{1, 1, 1};
        const bool even = ws == "even";  // EncodeOptions::even_precision
        if (!even && std::sscanf(ws.c_str(), "%d,%d,%d", &w[0], &w[1], &w[2]) != 3) return 64;
        AnimationStats st;
        ErrorStats ch[3];
        auto t0 = std::chrono::steady_clock::now();
        for (const auto& g : d.groups) {
          std::vector<std::span<const uint8_t>> s(g.begin(), g.end());
          const auto dec =
              decode_group(Format::PVTC, d.extent, encode_weighted(d.extent, s, Quality::High, w, even), {});
          for (int c = 0; c < 3; ++c) {
            st.steps.push_back(compare_voxels(g[c], dec[c]));
            st.overall += st.steps.back();
            ch[c] += st.steps.back();
          }
        }
        const double te = seconds_since(t0);
        std::printf("  %-8s %8.3f %8.3f %8.3f %8.3f %8.3f %10.3f %10.3f %10.3f %10.2f\n", ws.c_str(), st.overall.psnr(),
                    ch[0].psnr(), ch[1].psnr(), ch[2].psnr(), ch[1].psnr() - 0.5 * (ch[0].psnr() + ch[2].psnr()),
                    st.psnr_spread(), st.psnr_stddev(), st.psnr_jitter(), te);
        std::printf("    per-step PSNR:");
        for (const auto& s : st.steps) std::printf(" %.2f", s.psnr());
        std::printf("\n");
        std::fflush(stdout);
      }
    }
    return 0;
  }

  nlohmann::json results = nlohmann::json::array();
  const int hw = tbb::info::default_concurrency();
  std::printf("threads available: %d\n", hw);
  for (const auto& set : sets) {
    const Groups d = make_data(set, scale, steps);
    const uint64_t blocks =
        uint64_t(blocks_x(Format::PVTC, d.extent)) * blocks_y(Format::PVTC, d.extent) * d.extent.z * d.groups.size();
    std::printf("\n%s %s x %zu groups (%llu blocks)\n", set.c_str(), d.extent.to_string().c_str(), d.groups.size(),
                (unsigned long long)blocks);
    std::printf("  %-26s %8s %8s %8s %8s %12s %12s %10s %10s\n", "encoder", "PSNR", "PSNR-R", "PSNR-G", "PSNR-B",
                "enc 1T Mvox/s", "enc MT Mvox/s", "dec GB/s", "memcpy GB/s");
    for (const auto& peer : peer_encoders()) {
      if (!only.empty() && std::find(only.begin(), only.end(), peer.name) == only.end()) continue;
      std::vector<std::vector<uint8_t>> payloads;
      auto encode_all = [&] {
        payloads.clear();
        for (const auto& g : d.groups) {
          std::vector<std::span<const uint8_t>> s(g.begin(), g.end());
          payloads.push_back(peer.encode(d.extent, s));
        }
      };
      double t1 = 0;
      if (single) {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
        t1 = INFINITY;
        for (int r = 0; r < repeat; ++r) {  // the best of `repeat` runs: the least disturbed one
          const double c0 = thread_cpu_seconds();
          encode_all();
          t1 = std::min(t1, thread_cpu_seconds() - c0);
        }
      }
      double tm = INFINITY;
      for (int r = 0; r < (encode_only ? 0 : repeat); ++r) {
        auto t0 = std::chrono::steady_clock::now();
        encode_all();
        tm = std::min(tm, seconds_since(t0));
      }
      if (encode_only) {  // for counting cycles of the single-thread encode alone (perf stat)
        std::printf("  %-26s 1T %.3f s\n", peer.name.c_str(), t1);
        continue;
      }
      // quality under the ideal profile (the profile every encoder here targets), per channel
      ErrorStats ch[3], all;
      DecodeOptions dopt;
      std::vector<std::vector<uint8_t>> dec(3, std::vector<uint8_t>(d.extent.voxels()));
      std::vector<std::span<uint8_t>> dspans(dec.begin(), dec.end());
      for (size_t gi = 0; gi < d.groups.size(); ++gi) {
        decode_group_into(peer.format, d.extent, payloads[gi], dopt, dspans);
        for (int c = 0; c < 3; ++c) ch[c] += compare_voxels(d.groups[gi][c], dec[c]);
      }
      for (auto& c : ch) all += c;
      // decode speed (warm, into the same buffers) against memcpy of the same decoded bytes
      const size_t decoded_bytes = 3 * d.extent.voxels() * d.groups.size();
      int reps = 0;
      auto t2 = std::chrono::steady_clock::now();
      do {
        for (size_t gi = 0; gi < d.groups.size(); ++gi)
          decode_group_into(peer.format, d.extent, payloads[gi], dopt, dspans);
        ++reps;
      } while (seconds_since(t2) < 0.3);
      const double tdec = seconds_since(t2) / reps;
      std::vector<uint8_t> src(decoded_bytes, 1), dst(decoded_bytes, 0);
      int creps = 0;
      auto t3 = std::chrono::steady_clock::now();
      do {
        std::memcpy(dst.data(), src.data(), decoded_bytes);
        src[creps % decoded_bytes]++;
        ++creps;
      } while (seconds_since(t3) < 0.1);
      const double tcopy = seconds_since(t3) / creps;
      const double vox = double(d.extent.voxels()) * 3 * double(d.groups.size());
      std::printf("  %-26s %8.3f %8.3f %8.3f %8.3f %12.3f %12.3f %10.3f %10.3f\n", peer.name.c_str(), all.psnr(),
                  ch[0].psnr(), ch[1].psnr(), ch[2].psnr(), single ? vox / t1 / 1e6 : 0.0, vox / tm / 1e6,
                  double(decoded_bytes) / tdec / 1e9, double(decoded_bytes) / tcopy / 1e9);
      std::fflush(stdout);
      results.push_back({{"dataset", set},
                         {"extent", d.extent.to_string()},
                         {"groups", d.groups.size()},
                         {"encoder", peer.name},
                         {"format", to_string(peer.format)},
                         {"psnr", all.psnr()},
                         {"psnr_rgb", {ch[0].psnr(), ch[1].psnr(), ch[2].psnr()}},
                         {"rmse", all.rmse()},
                         {"max_abs", all.max_abs},
                         {"encode_1t_s", t1},
                         {"encode_mt_s", tm},
                         {"threads", hw},
                         {"decode_s", tdec},
                         {"memcpy_s", tcopy},
                         {"decoded_bytes", decoded_bytes}});
    }
  }
  if (!json_out.empty()) {
    FILE* f = std::fopen(json_out.c_str(), "w");
    if (!f) return 1;
    std::fputs(results.dump(2).c_str(), f);
    std::fclose(f);
  }
  return 0;
}
