// Renders one frame both ways in the same run (SPEC §10, issue 5): the GL slice renderer on llvmpipe and the
// CPU reference renderer, on a generated, encoded volume; checks the two images are byte-identical and
// reports the reference's speed-up. Sweeps of image size, slice count and volume size with --sweep.
// bench/render.sh runs it for docs/bench-render.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "codec/block_decode.h"
#include "codec/group_codec.h"
#include "data/generators/datasets.h"
#include "gpu/context.h"
#include "gpu/slice_renderer.h"
#include "gpu/volume_texture.h"
#include "reference/renderer.h"
#include "reference/transfer_function.h"

using namespace pvtc;
using clock_type = std::chrono::steady_clock;

namespace {

double seconds_since(clock_type::time_point t) { return std::chrono::duration<double>(clock_type::now() - t).count(); }

struct Group {
  Extent3 extent;
  Format format;
  std::vector<uint8_t> payload;
};

// Steps 0..2 of the data set at `extent`, quantised and encoded at quality fast for llvmpipe's decoder.
Group make_group(const std::string& dataset, Extent3 extent, Format format) {
  data::GenerateOptions g;
  g.size = extent;
  g.steps = 3;
  const Animation anim = quantize(data::generate(dataset, g));
  Group out{extent, format, {}};
  if (format == Format::Raw) {
    out.payload = anim.steps[1];
    return out;
  }
  const std::span<const uint8_t> spans[] = {anim.steps[0], anim.steps[1], anim.steps[2]};
  EncodeOptions opt;
  opt.format = format;
  opt.quality = Quality::Fast;
  opt.profile = DecodeProfile::Llvmpipe;
  out.payload = encode_group(opt, extent, spans);
  return out;
}

struct Result {
  double gl_s = 0, ref_s = 0, ref_scalar_s = 0, ref_embree_s = 0, ref_noskip_s = 0, decode_s = 0;
  size_t differing_bytes = 0, scalar_differing_bytes = 0, embree_differing_bytes = 0, visible = 0;
};

reference::RenderOptions options(reference::SliceRangeMethod range, bool skip, reference::PixelLoop loop) {
  reference::RenderOptions o{range, skip};
  o.loop = loop;
  return o;
}

// Best of `reps` timed frames each (after one untimed GL frame that compiles the shader); the reference with
// `loop` and, interleaved, with the scalar loop (its model).
Result run_case(gpu::GlContext& ctx, const Group& grp, const reference::Scene& scene, int reps, bool embree,
                reference::PixelLoop loop) {
  const uint32_t channel = grp.format == Format::Raw ? 0 : 1;
  Result r;
  gpu::GroupTexture tex(ctx, grp.format, grp.extent);
  tex.upload(grp.payload);
  gpu::SliceRenderer renderer(ctx, scene);
  std::vector<uint8_t> gl = renderer.render(tex, channel);
  r.gl_s = 1e30;
  for (int i = 0; i < reps; ++i) {
    const auto t = clock_type::now();
    gl = renderer.render(tex, channel);
    r.gl_s = std::min(r.gl_s, seconds_since(t));
  }
  const auto td = clock_type::now();
  const reference::FrameVolume vol =
      reference::frame_volume_group(grp.format, grp.extent, grp.payload, channel, DecodeProfile::Llvmpipe);
  r.decode_s = seconds_since(td);
  std::vector<uint8_t> ref, scalar;
  r.ref_s = r.ref_scalar_s = r.ref_embree_s = 1e30;
  for (int i = 0; i < reps; ++i) {
    auto t = clock_type::now();
    ref = reference::render_frame(scene, vol, options(reference::SliceRangeMethod::Analytic, true, loop));
    r.ref_s = std::min(r.ref_s, seconds_since(t));
    t = clock_type::now();
    scalar = reference::render_frame(
        scene, vol, options(reference::SliceRangeMethod::Analytic, true, reference::PixelLoop::Scalar));
    r.ref_scalar_s = std::min(r.ref_scalar_s, seconds_since(t));
  }
  for (size_t i = 0; i < gl.size(); ++i) r.differing_bytes += gl[i] != ref[i];
  for (size_t i = 0; i < gl.size(); ++i) r.scalar_differing_bytes += gl[i] != scalar[i];
  for (size_t i = 3; i < gl.size(); i += 4) r.visible += gl[i] != 0;
  if (embree) {
    std::vector<uint8_t> emb;
    for (int i = 0; i < reps; ++i) {
      auto t = clock_type::now();
      emb = reference::render_frame(scene, vol, options(reference::SliceRangeMethod::Embree, true, loop));
      r.ref_embree_s = std::min(r.ref_embree_s, seconds_since(t));
    }
    for (size_t i = 0; i < gl.size(); ++i) r.embree_differing_bytes += gl[i] != emb[i];
    // Without empty-space skipping: the per-pixel slice ranges alone.
    r.ref_noskip_s = 1e30;
    for (int i = 0; i < reps; ++i) {
      auto t = clock_type::now();
      emb = reference::render_frame(scene, vol, options(reference::SliceRangeMethod::Analytic, false, loop));
      r.ref_noskip_s = std::min(r.ref_noskip_s, seconds_since(t));
    }
    for (size_t i = 0; i < gl.size(); ++i) r.embree_differing_bytes += gl[i] != emb[i];
  }
  return r;
}

// The reference frame alone, without a GL context (for profiling, e.g. under callgrind): best of `reps`.
double reference_only(const Group& grp, const reference::Scene& scene, int reps, reference::PixelLoop loop,
                      double& decode_s) {
  const uint32_t channel = grp.format == Format::Raw ? 0 : 1;
  const auto td = clock_type::now();
  const reference::FrameVolume vol =
      reference::frame_volume_group(grp.format, grp.extent, grp.payload, channel, DecodeProfile::Llvmpipe);
  decode_s = seconds_since(td);
  double best = 1e30, best_cpu = 1e30;
  reference::RenderStats stats;
  for (int i = 0; i < reps; ++i) {
    stats = {};
    const auto t = clock_type::now();
    const std::clock_t c = std::clock();  // CPU time of all threads: less sensitive to other load than wall time
    reference::RenderOptions o = options(reference::SliceRangeMethod::Analytic, true, loop);
    o.stats = &stats;
    const std::vector<uint8_t> img = reference::render_frame(scene, vol, o);
    best_cpu = std::min(best_cpu, double(std::clock() - c) / CLOCKS_PER_SEC);
    best = std::min(best, seconds_since(t));
  }
  std::printf("reference frame CPU time (all threads): %.1f ms; samples tested %llu, filtered %llu, empty by level",
              best_cpu * 1e3, (unsigned long long)stats.samples_tested, (unsigned long long)stats.samples_filtered);
  for (uint64_t j : stats.jumps) std::printf(" %llu", (unsigned long long)j);
  std::printf("\n");
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Reference renderer vs the GL slice renderer on llvmpipe: one frame each, same scene"};
  std::string dataset = "vortex", format_name = "epvtc", tf{reference::kDefaultTransferFunction}, json_path,
              loop_name = "best";
  uint32_t volume = 256, size = 512, slices = 443;
  int reps = 2;
  bool sweep = false, sweep_512 = false, ref_only = false;
  std::vector<double> rotate{20, 30, 0};
  app.add_option("--dataset", dataset, "Generated data set (pvtc generate --list)")->capture_default_str();
  app.add_option("--format", format_name, "raw, pvtc or epvtc")
      ->capture_default_str()
      ->check(CLI::IsMember({"raw", "pvtc", "epvtc"}));
  app.add_option("--volume", volume, "Cubic volume size N (N³ voxels)")->capture_default_str();
  app.add_option("--size", size, "Square image size in pixels")->capture_default_str();
  app.add_option("--slices", slices, "Slices")->capture_default_str();
  app.add_option("--rotate", rotate, "View rotation about X, Y, Z, degrees")->expected(3)->capture_default_str();
  app.add_option("--tf", tf, "Transfer function preset")->capture_default_str();
  app.add_option("--reps", reps, "Timed frames per renderer (the best is reported)")->capture_default_str();
  app.add_flag("--sweep", sweep, "Also vary image size, slice count and volume size (64³..256³)");
  app.add_flag("--sweep-512", sweep_512, "With --sweep, include a 512³ volume");
  app.add_option("--json", json_path, "Write the results as JSON");
  app.add_option("--loop", loop_name, "The reference's pixel loop (the scalar loop is timed beside it)")
      ->capture_default_str()
      ->check(CLI::IsMember(reference::pixel_loop_names()));
  app.add_flag("--reference-only", ref_only, "Time the reference frame alone (no GL, nothing compared), for profiling");
  CLI11_PARSE(app, argc, argv);
  const reference::PixelLoop loop = reference::resolve_pixel_loop(*reference::parse_pixel_loop(loop_name));
  // The benchmark's view of a volume: the --rotate and --tf given, a square image, unit spacing.
  auto scene_of = [&](Extent3 extent, uint32_t image, uint32_t slice_count) {
    reference::SceneParams p;
    p.rotation_deg = {rotate[0], rotate[1], rotate[2]};
    p.width = p.height = image;
    p.slices = slice_count;
    return reference::make_scene(extent, {}, reference::resolve_transfer_function(tf), p);
  };

  if (ref_only) {
    const auto t = clock_type::now();
    const Group grp = make_group(dataset, {volume, volume, volume}, *parse_format(format_name));
    std::fprintf(stderr, "  generated and encoded %s %u^3 in %.1f s\n", dataset.c_str(), volume, seconds_since(t));
    const reference::Scene scene = scene_of(grp.extent, size, slices);
    double decode_s = 0;
    const double ref_s = reference_only(grp, scene, reps, loop, decode_s);
    std::printf("reference only: %u^3 %s, %u^2, %u slices: %.1f ms (texel decode %.1f ms, not included)\n", volume,
                format_name.c_str(), size, slices, ref_s * 1e3, decode_s * 1e3);
    return 0;
  }

  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  if (!std::getenv("LP_NUM_THREADS")) setenv("LP_NUM_THREADS", std::to_string(cores).c_str(), 1);
  gpu::GlContext ctx(gpu::ContextOptions{});
  const Format format = *parse_format(format_name);
  std::printf("renderer: %s, LP_NUM_THREADS=%s; reference: %u TBB threads, %s pixel loop\n",
              ctx.info().renderer.c_str(), std::getenv("LP_NUM_THREADS"), cores,
              std::string(reference::to_string(loop)).c_str());
  std::printf("%-8s %-7s %-7s %-7s %10s %10s %10s %10s %8s %8s %10s %6s\n", "volume", "format", "image", "slices",
              "gl_ms", "ref_ms", "scalar_ms", "embree_ms", "speedup", "packet", "diff_bytes", "cover");
  std::map<uint32_t, Group> groups;
  nlohmann::json out = nlohmann::json::array();
  int failures = 0;
  auto one = [&](uint32_t n, uint32_t img, uint32_t sl, bool embree) {
    if (!groups.count(n)) {
      const auto t = clock_type::now();
      groups.emplace(n, make_group(dataset, {n, n, n}, format));
      std::fprintf(stderr, "  generated and encoded %s %u^3 in %.1f s\n", dataset.c_str(), n, seconds_since(t));
    }
    const reference::Scene scene = scene_of({n, n, n}, img, sl);
    const Result r = run_case(ctx, groups.at(n), scene, reps, embree, loop);
    const double cover = double(r.visible) / (double(img) * img);
    char emb[32] = "-";
    if (embree) std::snprintf(emb, sizeof emb, "%.1f", r.ref_embree_s * 1e3);
    const size_t differing = r.differing_bytes + r.scalar_differing_bytes + r.embree_differing_bytes;
    std::printf("%-8s %-7s %-7s %-7u %10.1f %10.1f %10.1f %10s %7.1fx %7.2fx %10zu %5.0f%%\n",
                (std::to_string(n) + "^3").c_str(), format_name.c_str(), (std::to_string(img) + "^2").c_str(), sl,
                r.gl_s * 1e3, r.ref_s * 1e3, r.ref_scalar_s * 1e3, emb, r.gl_s / r.ref_s, r.ref_scalar_s / r.ref_s,
                differing, 100 * cover);
    if (embree)
      std::printf("  (this case without empty-space skipping: reference %.1f ms, %.1fx; texel decode %.1f ms)\n",
                  r.ref_noskip_s * 1e3, r.gl_s / r.ref_noskip_s, r.decode_s * 1e3);
    std::fflush(stdout);
    failures += differing != 0;
    out.push_back({{"volume", n},
                   {"format", format_name},
                   {"image", img},
                   {"slices", sl},
                   {"gl_s", r.gl_s},
                   {"pixel_loop", reference::to_string(loop)},
                   {"reference_s", r.ref_s},
                   {"reference_scalar_s", r.ref_scalar_s},
                   {"reference_embree_s", embree ? r.ref_embree_s : -1.0},
                   {"reference_no_skip_s", embree ? r.ref_noskip_s : -1.0},
                   {"texel_decode_s", r.decode_s},
                   {"speedup", r.gl_s / r.ref_s},
                   {"differing_bytes", r.differing_bytes},
                   {"scalar_differing_bytes", r.scalar_differing_bytes},
                   {"embree_differing_bytes", r.embree_differing_bytes},
                   {"covered_pixels", r.visible}});
  };
  one(volume, size, slices, true);
  if (sweep) {
    for (uint32_t img : {128u, 256u, 1024u}) one(volume, img, slices, false);
    for (uint32_t sl : {111u, 222u, 886u}) one(volume, size, sl, false);
    std::vector<uint32_t> volumes{64, 128};
    if (sweep_512) volumes.push_back(512);
    for (uint32_t n : volumes) {
      groups.clear();  // one volume in memory at a time
      one(n, size, std::max(1u, uint32_t(std::ceil(n * std::sqrt(3.0)))), false);
    }
  }
  if (!json_path.empty()) {
    FILE* f = std::fopen(json_path.c_str(), "w");
    if (f) {
      std::fputs(out.dump(2).c_str(), f);
      std::fclose(f);
    }
  }
  if (failures) std::printf("FAIL: %d case(s) with differing bytes\n", failures);
  return failures ? 1 : 0;
}
