// Stage-1 benchmark (SPEC §5, §10): LZO1X-1 and LZO1X-999 compression ratio and compress / decompress
// throughput against memcpy, on group payloads exactly as the container stores them (raw: one step per
// group; PVTC / E-PVTC: three steps per group, when the codec can encode them). One thread, buffers
// allocated once, each timing the best of --repeat runs in this thread's CPU time (MB/s = 10^6 payload
// bytes per CPU second; the wall time is kept in the JSON); every decompressed group is compared with the
// original. Input: a built-in data set (default: the 128³ × 98 vortex) or any file io::load_animation reads.
#include <lzo/lzo1x.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "codec/format.h"
#include "codec/group_codec.h"
#include "data/generators/datasets.h"
#include "io/load.h"
#include "util/atomic_file.h"

using namespace pvtc;
using Clock = std::chrono::steady_clock;

namespace {

struct Payloads {
  Format format;
  std::vector<std::vector<uint8_t>> groups;
  uint64_t bytes() const {
    uint64_t n = 0;
    for (const auto& g : groups) n += g.size();
    return n;
  }
};

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Best of `repeat` runs, in CPU time of this thread: on a machine shared with other jobs, wall time also
// counts the time the thread waited for a core. The wall time of the same run is kept beside it.
struct Timing {
  double cpu = 1e300, wall = 0;
};
template <typename F>
Timing best_time(int repeat, F&& f) {
  Timing best;
  for (int r = 0; r < repeat; ++r) {
    auto w0 = Clock::now();
    double c0 = thread_cpu_seconds();
    f();
    double cpu = thread_cpu_seconds() - c0;
    if (cpu < best.cpu) best = {cpu, std::chrono::duration<double>(Clock::now() - w0).count()};
  }
  return best;
}

Payloads make_payloads(const Animation& a, Format f) {
  Payloads p{f, {}};
  EncodeOptions opt;
  opt.format = f;
  const uint32_t per_group = format_info(f).steps_per_group;
  for (uint32_t g = 0; g < group_count(f, a.step_count()); ++g) {
    std::vector<std::span<const uint8_t>> steps;
    for (uint32_t c = 0; c < per_group; ++c) steps.push_back(a.step(group_step(f, g, c, a.step_count())));
    p.groups.push_back(encode_group(opt, a.extent, steps));
  }
  return p;
}

struct Result {
  std::string codec;
  uint64_t in_bytes = 0, out_bytes = 0;
  Timing compress, decompress;
};

nlohmann::json to_json(const Result& r) {
  double mb = double(r.in_bytes) / 1e6;
  return {{"codec", r.codec},
          {"input_bytes", r.in_bytes},
          {"stored_bytes", r.out_bytes},
          {"ratio", double(r.in_bytes) / double(r.out_bytes)},
          {"compress_cpu_seconds", r.compress.cpu},
          {"compress_wall_seconds", r.compress.wall},
          {"decompress_cpu_seconds", r.decompress.cpu},
          {"decompress_wall_seconds", r.decompress.wall},
          {"compress_MBps", mb / r.compress.cpu},
          {"decompress_MBps", mb / r.decompress.cpu}};
}

void print(const Result& r) {
  double mb = double(r.in_bytes) / 1e6;
  if (r.codec == "memcpy")
    std::printf("  %-10s %13llu bytes                      copy %9.1f MB/s\n", r.codec.c_str(),
                (unsigned long long)r.in_bytes, mb / r.compress.cpu);
  else
    std::printf("  %-10s %13llu -> %13llu  %6.3f:1  compress %9.1f MB/s  decompress %9.1f MB/s\n", r.codec.c_str(),
                (unsigned long long)r.in_bytes, (unsigned long long)r.out_bytes,
                double(r.in_bytes) / double(r.out_bytes), mb / r.compress.cpu, mb / r.decompress.cpu);
}

std::vector<Result> bench(const Payloads& p, int repeat, int repeat_999) {
  size_t largest = 0;
  for (const auto& g : p.groups) largest = std::max(largest, g.size());
  std::vector<uint8_t> copy(largest);
  std::vector<std::vector<uint8_t>> stored(p.groups.size());
  for (size_t i = 0; i < p.groups.size(); ++i) stored[i].resize(p.groups[i].size() + p.groups[i].size() / 16 + 67);
  std::vector<size_t> stored_len(p.groups.size());
  std::vector<Result> out;

  Result mem{"memcpy", p.bytes(), p.bytes(), {}, {}};
  mem.compress = best_time(repeat, [&] {
    for (const auto& g : p.groups) {
      std::memcpy(copy.data(), g.data(), g.size());
      asm volatile("" : : "r"(copy.data()) : "memory");  // keep the copy from being optimised away
    }
  });
  mem.decompress = mem.compress;
  out.push_back(mem);

  struct Level {
    const char* name;
    size_t work_bytes;
    int (*compress)(const lzo_bytep, lzo_uint, lzo_bytep, lzo_uintp, lzo_voidp);
    int repeat;
  };
  for (Level lv : {Level{"lzo1x-1", LZO1X_1_MEM_COMPRESS, lzo1x_1_compress, repeat},
                   Level{"lzo1x-999", LZO1X_999_MEM_COMPRESS, lzo1x_999_compress, repeat_999}}) {
    std::vector<lzo_align_t> work(lv.work_bytes / sizeof(lzo_align_t) + 1);
    Result r{lv.name, p.bytes(), 0, {}, {}};
    r.compress = best_time(lv.repeat, [&] {
      for (size_t i = 0; i < p.groups.size(); ++i) {
        lzo_uint n = stored[i].size();
        if (lv.compress(p.groups[i].data(), p.groups[i].size(), stored[i].data(), &n, work.data()) != LZO_E_OK)
          throw std::runtime_error(std::string(lv.name) + " failed");
        stored_len[i] = n;
      }
    });
    for (size_t n : stored_len) r.out_bytes += n;
    r.decompress = best_time(repeat, [&] {
      for (size_t i = 0; i < p.groups.size(); ++i) {
        lzo_uint n = p.groups[i].size();
        if (lzo1x_decompress_safe(stored[i].data(), stored_len[i], copy.data(), &n, nullptr) != LZO_E_OK ||
            n != p.groups[i].size())
          throw std::runtime_error(std::string(lv.name) + ": the safe decoder rejected a stream");
      }
    });
    for (size_t i = 0; i < p.groups.size(); ++i) {  // round trip, outside the timing
      lzo_uint n = p.groups[i].size();
      lzo1x_decompress_safe(stored[i].data(), stored_len[i], copy.data(), &n, nullptr);
      if (std::memcmp(copy.data(), p.groups[i].data(), n) != 0)
        throw std::runtime_error(std::string(lv.name) + ": group " + std::to_string(i) + " did not round-trip");
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"LZO1X-1 / LZO1X-999 against memcpy on container group payloads (one thread)"};
  std::string input, dataset = "vortex", size, json_path, formats = "raw,pvtc,epvtc";
  uint32_t steps = 0;
  int repeat = 3, repeat_999 = 1;
  app.add_option("--input", input,
                 "Any file io::load_animation reads (NRRD, NIfTI, container...) instead of a data set");
  app.add_option("--dataset", dataset, "Built-in data set (pvtc generate --list)")->capture_default_str();
  app.add_option("--size", size, "Data set size XxYxZ (default: the data set's)");
  app.add_option("--steps", steps, "Data set steps (default: the data set's)");
  app.add_option("--formats", formats, "Payload formats, comma-separated (PVTC/E-PVTC need the codec)")
      ->capture_default_str();
  app.add_option("--repeat", repeat, "Runs per timing (best kept); memcpy, LZO1X-1, decompression")
      ->capture_default_str();
  app.add_option("--repeat-999", repeat_999, "Runs of the (slow) LZO1X-999 compression")->capture_default_str();
  app.add_option("--json", json_path, "Also write the results as JSON here");
  CLI11_PARSE(app, argc, argv);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress visible when redirected to a file
  if (lzo_init() != LZO_E_OK) {
    std::fprintf(stderr, "lzo_init failed\n");
    return 1;
  }

  try {
    Animation anim;
    std::string source;
    if (!input.empty()) {
      anim = io::load_animation(input);
      source = input;
    } else {
      data::GenerateOptions g;
      if (!size.empty()) {
        Extent3 e;
        if (std::sscanf(size.c_str(), "%ux%ux%u", &e.x, &e.y, &e.z) != 3) throw std::runtime_error("bad --size");
        g.size = e;
      }
      if (steps) g.steps = steps;
      anim = quantize(data::generate(dataset, g));
      source = dataset;
    }
    std::printf("input %s: %s x %u steps, %llu bytes of 8-bit voxels\n", source.c_str(),
                anim.extent.to_string().c_str(), anim.step_count(),
                (unsigned long long)(anim.extent.voxels() * anim.step_count()));
    nlohmann::json j = {{"input", source},
                        {"extent", {anim.extent.x, anim.extent.y, anim.extent.z}},
                        {"steps", anim.step_count()},
                        {"formats", nlohmann::json::array()}};
    std::string rest = formats;
    while (!rest.empty()) {
      std::string name = rest.substr(0, rest.find(','));
      rest = rest.find(',') == std::string::npos ? "" : rest.substr(rest.find(',') + 1);
      auto f = parse_format(name);
      if (!f) throw std::runtime_error("unknown format " + name);
      Payloads p;
      auto t0 = Clock::now();
      try {
        p = make_payloads(anim, *f);
      } catch (const std::invalid_argument& e) {
        std::printf("%s: skipped (%s)\n", name.c_str(), e.what());
        continue;
      }
      std::printf("%s: %zu groups of %llu bytes (built in %.1f s)\n", name.c_str(), p.groups.size(),
                  (unsigned long long)p.groups.front().size(),
                  std::chrono::duration<double>(Clock::now() - t0).count());
      nlohmann::json fj = {{"format", name}, {"groups", p.groups.size()}, {"results", nlohmann::json::array()}};
      for (const Result& r : bench(p, repeat, repeat_999)) {
        print(r);
        fj["results"].push_back(to_json(r));
      }
      j["formats"].push_back(fj);
    }
    if (!json_path.empty()) {
      std::string text = j.dump(2) + "\n";
      write_file_atomic(json_path, {reinterpret_cast<const uint8_t*>(text.data()), text.size()});
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lzo_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
