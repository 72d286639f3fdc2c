// Decode benchmark (docs/bench-codec.md, "Decode speed"): decode_group_into() of PVTC (BC1) and E-PVTC
// (BC2) groups under every decode profile, every kernel (codec/decode_kernel.h) and every CCC mode, in
// decoded bytes per second against memcpy of the same number of bytes in the same run, single-threaded
// (thread CPU time, best of --repeat, decode and memcpy interleaved); then the RGBA texels the reference
// renderer used to decode (decode_group_texels) and one step as it decodes now (decode_group_channel), and multi-thread
// scaling of the fastest kernel (wall clock).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "codec/block_decode.h"
#include "codec/decode_kernel.h"
#include "codec/group_codec.h"
#include "data/generators/datasets.h"
#include "data/generators/resample.h"
#include "util/atomic_file.h"

namespace pvtc::bench {
namespace {

double thread_cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Runs fn at least `min_s` seconds (by `clock`) and returns the time of one run, the best of `repeat`
// such batches; `peer` is timed the same way in between (interleaved), its best returned in *peer_s.
template <class Fn, class Peer>
double best_of(int repeat, double min_s, double (*clock)(), Fn&& fn, Peer&& peer, double* peer_s) {
  double best = INFINITY, best_peer = INFINITY;
  for (int r = 0; r < repeat; ++r) {
    for (int which = 0; which < 2; ++which) {
      int n = 0;
      const double t0 = clock();
      double t = 0;
      do {
        which == 0 ? fn() : peer();
        ++n;
        t = clock() - t0;
      } while (t < min_s);
      (which == 0 ? best : best_peer) = std::min(which == 0 ? best : best_peer, t / n);
    }
  }
  *peer_s = best_peer;
  return best;
}

// The peer of every row: memcpy of as many bytes as the decoder writes, each copy used (a byte of it feeds
// the next source) so that it is not optimised away.
class MemcpyPeer {
 public:
  explicit MemcpyPeer(size_t bytes, uint8_t fill = 7) : src_(bytes, fill), dst_(bytes, 1) {}
  void operator()() {
    std::memcpy(dst_.data(), src_.data(), src_.size());
    ++src_[dst_[src_.size() / 2] % src_.size()];
  }

 private:
  std::vector<uint8_t> src_, dst_;
};

std::string ccc_name(Format f, int mode) {
  if (f == Format::PVTC) return "-";
  return mode == 0 ? "off" : mode == 1 ? "exact" : "thesis";
}

}  // namespace
}  // namespace pvtc::bench

int main(int argc, char** argv) {
  using namespace pvtc;
  using namespace pvtc::bench;
  CLI::App app{"decode benchmark: BC1/BC2 group decode against memcpy of the same bytes"};
  std::string dataset = "vortex", json_out;
  double scale = 1.0, min_s = 0.05;
  int repeat = 5;
  std::vector<std::string> only_kernels;
  bool all_profiles = true;
  app.add_option("--dataset", dataset, "data set (pvtc::data)")->capture_default_str();
  app.add_option("--scale", scale, "scale factor of the data set's default size")->capture_default_str();
  app.add_option("--repeat", repeat, "best of this many interleaved batches")->capture_default_str();
  app.add_option("--min-time", min_s, "seconds per batch")->capture_default_str();
  app.add_option("--kernels", only_kernels, "only these kernels (default: all this CPU runs)");
  app.add_option("--all-profiles", all_profiles, "every profile (false: ideal only)")->capture_default_str();
  app.add_option("--json", json_out, "write the results as JSON to this file");
  CLI11_PARSE(app, argc, argv);

  const data::DatasetInfo* info = data::find_dataset(dataset);
  if (!info) {
    std::fprintf(stderr, "unknown data set %s\n", dataset.c_str());
    return 64;
  }
  data::GenerateOptions g;
  g.size = data::scaled_extent(info->default_size, scale);
  g.steps = 3;
  const Animation a = quantize(data::generate(dataset, g));
  const Extent3 e = a.extent;
  std::vector<std::span<const uint8_t>> steps(a.steps.begin(), a.steps.end());
  std::vector<DecodeKernel> kernels;
  for (DecodeKernel k : available_kernels())
    if (only_kernels.empty() || std::find(only_kernels.begin(), only_kernels.end(), to_string(k)) != only_kernels.end())
      kernels.push_back(k);

  std::printf("%s %s, one group (3 steps); threads available: %d; best kernel: %s\n", dataset.c_str(),
              e.to_string().c_str(), tbb::info::default_concurrency(),
              std::string(to_string(resolve_kernel(DecodeKernel::Best))).c_str());
  nlohmann::ordered_json results = nlohmann::ordered_json::array();
  const size_t decoded = 3 * e.voxels();
  std::vector<std::vector<uint8_t>> out(3, std::vector<uint8_t>(e.voxels(), 1));
  std::vector<std::span<uint8_t>> spans(out.begin(), out.end());
  MemcpyPeer copy(decoded);

  std::printf("\nsingle thread (thread CPU time), decoded bytes per second against memcpy of %zu bytes\n", decoded);
  std::printf("  %-6s %-9s %-6s %-6s %10s %12s %8s\n", "format", "profile", "ccc", "kernel", "dec GB/s", "memcpy GB/s",
              "ratio");
  for (Format f : {Format::PVTC, Format::EPVTC}) {
    EncodeOptions eo;
    eo.format = f;
    eo.quality = Quality::Fast;
    const std::vector<uint8_t> payload = encode_group(eo, e, steps);
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    for (const auto& prof : kProfiles) {
      if (!all_profiles && prof.profile != DecodeProfile::Ideal) continue;
      for (int mode = 0; mode < (f == Format::EPVTC ? 3 : 1); ++mode) {
        DecodeOptions opt;
        opt.profile = prof.profile;
        opt.apply_ccc = f == Format::EPVTC && mode != 0;
        opt.ccc = mode == 2 ? CccFormula::Thesis : CccFormula::Exact;
        for (DecodeKernel k : kernels) {
          double tc = 0;
          const double td = best_of(
              repeat, min_s, thread_cpu_seconds, [&] { decode_group_into(f, e, payload, opt, spans, k); }, copy, &tc);
          const double gd = double(decoded) / td * 1e-9, gc = double(decoded) / tc * 1e-9;
          std::printf("  %-6s %-9s %-6s %-6s %10.3f %12.3f %7.1f%%\n", std::string(to_string(f)).c_str(),
                      std::string(prof.name).c_str(), ccc_name(f, mode).c_str(), std::string(to_string(k)).c_str(), gd,
                      gc, 100 * gd / gc);
          std::fflush(stdout);
          results.push_back({{"test", "planar-1t"},
                             {"format", to_string(f)},
                             {"profile", prof.name},
                             {"ccc", ccc_name(f, mode)},
                             {"kernel", to_string(k)},
                             {"decode_gbps", gd},
                             {"memcpy_gbps", gc},
                             {"ratio", gd / gc}});
        }
      }
    }
  }

  // RGBA texels of the padded extent (4 bytes a texel), llvmpipe profile.
  std::printf("\nsingle thread, RGBA texels (decode_group_texels, llvmpipe profile) against memcpy of as many bytes\n");
  for (Format f : {Format::PVTC, Format::EPVTC}) {
    EncodeOptions eo;
    eo.format = f;
    eo.quality = Quality::Fast;
    const std::vector<uint8_t> payload = encode_group(eo, e, steps);
    const size_t bytes = 4 * padded_extent(f, e).voxels();
    MemcpyPeer copy2(bytes, 3);
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    for (DecodeKernel k : kernels) {
      double tc = 0;
      size_t sink = 0;
      const double td = best_of(
          repeat, min_s, thread_cpu_seconds,
          [&] { sink += decode_group_texels(f, e, payload, DecodeProfile::Llvmpipe, k)[sink % 8].r; }, copy2, &tc);
      const double gd = double(bytes) / td * 1e-9, gc = double(bytes) / tc * 1e-9;
      std::printf("  %-6s %-6s %10.3f GB/s  memcpy %8.3f GB/s  %6.1f%%  (allocation included)\n",
                  std::string(to_string(f)).c_str(), std::string(to_string(k)).c_str(), gd, gc, 100 * gd / gc);
      results.push_back({{"test", "rgba-1t"},
                         {"format", to_string(f)},
                         {"profile", "llvmpipe"},
                         {"kernel", to_string(k)},
                         {"decode_gbps", gd},
                         {"memcpy_gbps", gc},
                         {"ratio", gd / gc},
                         {"sink", sink % 2}});
    }
  }

  // What the reference renderer decodes since decode_group_channel: one step (and E-PVTC's alpha) into a
  // caller's buffer, llvmpipe profile.
  std::printf("\nsingle thread, one step of the texels (decode_group_channel, llvmpipe profile) against memcpy\n");
  for (Format f : {Format::PVTC, Format::EPVTC}) {
    EncodeOptions eo;
    eo.format = f;
    eo.quality = Quality::Fast;
    const std::vector<uint8_t> payload = encode_group(eo, e, steps);
    const size_t bytes = padded_extent(f, e).voxels() * (f == Format::EPVTC ? 2 : 1);
    std::vector<uint8_t> texels(bytes, 1);
    MemcpyPeer copy2(bytes, 3);
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    for (DecodeKernel k : kernels) {
      double tc = 0;
      const double td = best_of(
          repeat, min_s, thread_cpu_seconds,
          [&] { decode_group_channel(f, e, payload, DecodeProfile::Llvmpipe, 1, texels, k); }, copy2, &tc);
      const double gd = double(bytes) / td * 1e-9, gc = double(bytes) / tc * 1e-9;
      std::printf("  %-6s %-6s %10.3f GB/s  memcpy %8.3f GB/s  %6.1f%%\n", std::string(to_string(f)).c_str(),
                  std::string(to_string(k)).c_str(), gd, gc, 100 * gd / gc);
      results.push_back({{"test", "channel-1t"},
                         {"format", to_string(f)},
                         {"profile", "llvmpipe"},
                         {"kernel", to_string(k)},
                         {"decode_gbps", gd},
                         {"memcpy_gbps", gc},
                         {"ratio", gd / gc}});
    }
  }

  // Multi-thread scaling of the fastest kernel, wall clock.
  std::printf("\nthreads: wall clock, kernel %s, ideal profile (E-PVTC exact CCC)\n",
              std::string(to_string(resolve_kernel(DecodeKernel::Best))).c_str());
  for (Format f : {Format::PVTC, Format::EPVTC}) {
    EncodeOptions eo;
    eo.format = f;
    eo.quality = Quality::Fast;
    const std::vector<uint8_t> payload = encode_group(eo, e, steps);
    DecodeOptions opt;
    double t[3] = {};
    for (int threads = 1; threads <= std::min(2, tbb::info::default_concurrency()); ++threads) {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, size_t(threads));
      double tc = 0;
      t[threads] = best_of(
          repeat, min_s, wall_seconds, [&] { decode_group_into(f, e, payload, opt, spans); }, copy, &tc);
      std::printf("  %-6s %d thread(s): %8.3f GB/s decoded (memcpy, one thread, %8.3f GB/s)%s\n",
                  std::string(to_string(f)).c_str(), threads, double(decoded) / t[threads] * 1e-9,
                  double(decoded) / tc * 1e-9, threads > 1 ? "" : "");
      results.push_back({{"test", "planar-mt"},
                         {"format", to_string(f)},
                         {"threads", threads},
                         {"decode_gbps", double(decoded) / t[threads] * 1e-9}});
    }
    if (t[2] > 0) std::printf("  %-6s scaling 1 -> 2 threads: %.2fx\n", std::string(to_string(f)).c_str(), t[1] / t[2]);
  }
  if (!json_out.empty()) {
    const std::string j = results.dump(2) + "\n";
    write_file_atomic(json_out, {reinterpret_cast<const uint8_t*>(j.data()), j.size()});
  }
  return 0;
}
