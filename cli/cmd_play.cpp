// pvtc play: the out-of-core player (SPEC §5, §6, §10, docs/player.md). Plays a container file headless:
// loader threads read and decompress groups into a bounded ring, the GL thread uploads and renders a view
// that turns 2° about X and Y per frame; prints fps and the time per stage, optionally as JSON.
#include <csignal>
#include <cstdio>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/progress_bar.h"
#include "gpu/context.h"
#include "player/player.h"
#include "reference/transfer_function.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_interrupt(int) { g_stop.store(true); }

struct Args {
  std::string input, size = "256x256", tf = "vorticity", pipeline = "threaded", cache = "warm", json;
  uint64_t frames = 0;
  bool loop = false, no_render = false;
  uint32_t slices = 0, loaders = 2, ring = 4;
  int device = -1;
};

std::pair<uint32_t, uint32_t> parse_size(const std::string& s) {
  unsigned w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(s.c_str(), "%ux%u%c", &w, &h, &extra) != 2 || w == 0 || h == 0)
    throw UsageError("--size must be WIDTHxHEIGHT, e.g. 256x256 (got '" + s + "')");
  return {w, h};
}

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  std::string presets;
  for (const auto& n : reference::transfer_preset_names()) presets += (presets.empty() ? "" : ", ") + n;
  app.add_option("FILE", a->input, "Container file (pvtc encode/import)")->required()->check(CLI::ExistingFile);
  auto* frames = app.add_option("--frames", a->frames, "Frames to play (0: every step once); frame f shows step f mod T")
                     ->capture_default_str();
  app.add_flag("--loop", a->loop, "Play until interrupted (Ctrl-C), then print the statistics")->excludes(frames);
  app.add_option("--size", a->size, "Viewport WIDTHxHEIGHT in pixels (SPEC §10: 256x256 for 128³ data)")
      ->capture_default_str();
  app.add_option("--slices", a->slices, "View-aligned slices (0: the volume's diagonal in voxels)")->capture_default_str();
  app.add_option("--tf", a->tf, "Transfer function: a preset (" + presets + ") or a JSON file")->capture_default_str();
  app.add_option("--pipeline", a->pipeline,
                 "threaded: loader threads read and decompress ahead of the GL thread; serial: one stage after another")
      ->capture_default_str()
      ->check(CLI::IsMember({"serial", "threaded"}));
  app.add_option("--loaders", a->loaders, "Loader threads (threaded pipeline)")->capture_default_str()->check(CLI::Range(1, 64));
  app.add_option("--ring", a->ring, "Decoded groups staged at most (threaded pipeline)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  app.add_option("--cache", a->cache,
                 "cold: drop the file from the OS cache first (posix_fadvise DONTNEED; checked with mincore); warm: leave it")
      ->capture_default_str()
      ->check(CLI::IsMember({"cold", "warm"}));
  app.add_flag("--no-render", a->no_render, "Time the data path alone: load and upload every group, render nothing");
  app.add_option("--json", a->json, "Write the statistics, every frame's timings included, as JSON to this file");
  app.add_option("--device", a->device, "EGL device index (pvtc gpuinfo --list); -1: Mesa's surfaceless platform")
      ->capture_default_str();
  return [a] {
    const auto [width, height] = parse_size(a->size);
    player::PlayOptions opt;
    opt.frames = a->frames;
    opt.loop = a->loop;
    opt.stop = &g_stop;
    opt.width = width;
    opt.height = height;
    opt.slices = a->slices;
    opt.tf = reference::resolve_transfer_function(a->tf);
    opt.pipeline = a->pipeline == "serial" ? player::Pipeline::Serial : player::Pipeline::Threaded;
    opt.cache = a->cache == "cold" ? player::CacheMode::Cold : player::CacheMode::Warm;
    opt.loaders = a->loaders;
    opt.ring_slots = a->ring;
    opt.render = !a->no_render;
    if (!a->loop) opt.progress = terminal_progress();
    gpu::ContextOptions copt;
    copt.device = a->device;
    gpu::GlContext ctx(copt);
    if (a->loop) std::signal(SIGINT, on_interrupt);
    const player::PlayStats stats = player::play(ctx, a->input, opt);
    if (a->loop) std::signal(SIGINT, SIG_DFL);
    std::fputs(stats.to_text().c_str(), stdout);
    if (!a->json.empty()) {
      const std::string j = stats.to_json();
      write_file_atomic(a->json, {reinterpret_cast<const uint8_t*>(j.data()), j.size()});
    }
    return int(kOk);
  };
}

PVTC_COMMAND(play, "play", "Play a container file out of core through the OpenGL renderer, with timings", setup);

}  // namespace
}  // namespace pvtc::cli
