// The reference renderer's stages on one step of a container file, in process and repeated (best of
// --reps), as process CPU time and wall clock: the empty-space tables, the texel decode and the pixel loop of
// render_frame(FrameGroup) (decode on demand), against the full decode (frame_volume_group) and
// render_frame(FrameVolume) that `pvtc render` ran before. The first repetition is printed apart: later ones
// reuse memory the allocator kept, which a one-shot process does not have. Both images must be byte-identical (exit 1
// otherwise). docs/bench-render.md, "One-shot frame".
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include <CLI/CLI.hpp>

#include "container/container.h"
#include "reference/renderer.h"
#include "reference/transfer_function.h"

using namespace pvtc;

namespace {

struct Times {
  double wall_ms = 0, cpu_ms = 0;
};

double cpu_ms_now() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

template <typename F>
Times timed(F&& f) {
  const auto t = std::chrono::steady_clock::now();
  const double c = cpu_ms_now();
  f();
  return {std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count(), cpu_ms_now() - c};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Reference renderer stages on one step of a container file: decode on demand vs full decode");
  std::string input;
  uint32_t step = 0, width = 512, height = 512, slices = 0;
  std::vector<double> rotate{30, 20, 0};
  int reps = 5;
  app.add_option("FILE", input, "Container file")->required();
  app.add_option("--step", step, "Step")->capture_default_str();
  app.add_option("--width", width)->capture_default_str();
  app.add_option("--height", height)->capture_default_str();
  app.add_option("--slices", slices, "Slices (0: the volume's diagonal)")->capture_default_str();
  app.add_option("--rotate", rotate, "Rotation in degrees")->expected(3);
  app.add_option("--reps", reps, "Repetitions (best of)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const ContainerReader reader = ContainerReader::open(input);
  const ContainerHeader& h = reader.header();
  reference::SceneParams p;
  p.rotation_deg = {rotate[0], rotate[1], rotate[2]};
  p.width = width;
  p.height = height;
  p.slices = slices;
  const reference::Scene scene = reference::make_scene(
      h.extent, h.spacing, reference::resolve_transfer_function(std::string(reference::kDefaultTransferFunction)), p);
  const std::vector<uint8_t> payload = reader.read_group(group_of_step(h.format, step));
  const reference::FrameGroup group{h.format, h.extent, payload, channel_of_step(h.format, step)};

  Times best_old_decode{1e30, 1e30}, best_old_render{1e30, 1e30}, best_new{1e30, 1e30};
  Times first_old{}, first_new{};  // the first repetition: what a one-shot process pays (pages not yet touched)
  reference::RenderTimings best_t{1e30, 1e30, 1e30};
  reference::RenderStats stats;
  std::vector<uint8_t> old_img, new_img;
  for (int r = 0; r < reps; ++r) {
    reference::FrameVolume vol;
    const Times d = timed([&] {
      vol = reference::frame_volume_group(h.format, h.extent, payload, group.channel, DecodeProfile::Llvmpipe);
    });
    const Times o = timed([&] { old_img = reference::render_frame(scene, vol); });
    reference::RenderTimings t;
    reference::RenderOptions ro;
    ro.timings = &t;
    ro.stats = &stats;
    const Times n = timed([&] { new_img = reference::render_frame(scene, group, ro); });
    const auto keep = [](Times& b, const Times& x) {
      b = {std::min(b.wall_ms, x.wall_ms), std::min(b.cpu_ms, x.cpu_ms)};
    };
    if (r == 0) {
      first_old = {d.wall_ms + o.wall_ms, d.cpu_ms + o.cpu_ms};
      first_new = n;
    }
    keep(best_old_decode, d);
    keep(best_old_render, o);
    keep(best_new, n);
    best_t = {std::min(best_t.empty_space_ms, t.empty_space_ms), std::min(best_t.decode_ms, t.decode_ms),
              std::min(best_t.render_ms, t.render_ms)};
  }
  std::printf("%s step %u, %ux%u, %s\n", input.c_str(), step, width, height, scene.to_string().c_str());
  std::printf(
      "  before (full decode, then render_frame(FrameVolume)): decode %.1f ms (CPU %.1f), render %.1f ms "
      "(CPU %.1f), total %.1f ms (CPU %.1f)\n",
      best_old_decode.wall_ms, best_old_decode.cpu_ms, best_old_render.wall_ms, best_old_render.cpu_ms,
      best_old_decode.wall_ms + best_old_render.wall_ms, best_old_decode.cpu_ms + best_old_render.cpu_ms);
  std::printf(
      "  after (render_frame(FrameGroup), decode on demand): empty space %.1f ms, decode %.1f ms, render "
      "%.1f ms; total %.1f ms (CPU %.1f); %llu of %llu blocks decoded\n",
      best_t.empty_space_ms, best_t.decode_ms, best_t.render_ms, best_new.wall_ms, best_new.cpu_ms,
      (unsigned long long)stats.blocks_decoded, (unsigned long long)stats.blocks);
  std::printf("  first repetition: before %.1f ms (CPU %.1f), after %.1f ms (CPU %.1f)\n", first_old.wall_ms,
              first_old.cpu_ms, first_new.wall_ms, first_new.cpu_ms);
  const bool same = old_img == new_img;
  std::printf("  images %s (best of %d)\n", same ? "byte-identical" : "DIFFER", reps);
  return same ? 0 : 1;
}
