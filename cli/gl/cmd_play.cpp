// pvtc play: the out-of-core player (SPEC §5, §6, §10, docs/player.md). Plays a container file headless or
// in a window: loader threads read and decompress groups into a bounded ring, the GL thread uploads and
// renders a view that turns 2° about X and Y per frame; prints fps and the time per stage, optionally as
// JSON. A damaged group stops the play (exit 4) or, with --on-error skip, is skipped (exit 1).
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/exit_status.h"
#include "cli/gl/module.h"
#include "cli/gl/play_window.h"
#include "cli/gl_options.h"
#include "cli/progress_bar.h"
#include "compare/image.h"
#include "compare/image_io.h"
#include "gpu/context.h"
#include "player/play_controls.h"
#include "player/player.h"
#include "reference/transfer_function.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_interrupt(int) { g_stop.store(true); }

constexpr const char* kControls =
    "controls: drag (left button) turns the view, space play/pause, left/right step back/forward, "
    "T next transfer function, R reset the view, Esc/Q quit\n";

std::pair<uint32_t, uint32_t> parse_size(const std::string& s) {
  unsigned w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(s.c_str(), "%ux%u%c", &w, &h, &extra) != 2 || w == 0 || h == 0)
    throw UsageError("--size must be WIDTHxHEIGHT, e.g. 256x256 (got '" + s + "')");
  return {w, h};
}

// GL's RGBA8 rows (row 0 at the bottom) as a PNG with row 0 at the top, like pvtc render writes.
void write_screenshot(const std::string& path, const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height) {
  compare::write_gl_rgba8(path, rgba, int(width), int(height));
}

// The transfer functions T cycles through: the one asked for first, then every other preset.
std::vector<std::pair<std::string, reference::TransferFunction>> tf_cycle(const std::string& first,
                                                                          const reference::TransferFunction& tf) {
  std::vector<std::pair<std::string, reference::TransferFunction>> out{{first, tf}};
  for (const auto& n : reference::transfer_preset_names())
    if (n != first) out.emplace_back(n, reference::transfer_preset(n));
  return out;
}

// The player's options from the command line (the callbacks are set by run()).
player::PlayOptions play_options(const PlayArgs& a, uint32_t width, uint32_t height) {
  player::PlayOptions opt;
  opt.frames = a.frames;
  opt.loop = a.loop;
  opt.stop = &g_stop;
  opt.width = width;
  opt.height = height;
  opt.slices = a.slices;
  opt.tf = reference::resolve_transfer_function(a.tf);
  opt.pipeline = a.pipeline == "serial" ? player::Pipeline::Serial : player::Pipeline::Threaded;
  opt.cache = a.cache == "cold" ? player::CacheMode::Cold : player::CacheMode::Warm;
  opt.io = a.io == "direct" ? IoMode::Direct : IoMode::Cached;
  opt.loaders = a.loaders;
  opt.ring_slots = a.ring;
  opt.render = !a.no_render;
  opt.on_error = a.on_error == "skip" ? player::OnError::Skip : player::OnError::Stop;
  opt.on_skip = [](const std::string& message) { std::fprintf(stderr, "pvtc: warning: %s\n", message.c_str()); };
  return opt;
}

// A window's context comes from the display's GL (GLFW), not from the surfaceless platform --driver picks.
bool software_driver(const PlayArgs& a) { return a.gl.driver != "auto"; }

void check_window_args(const PlayArgs& a) {
  if (!a.screenshot.empty() && a.no_render) throw UsageError("--screenshot needs rendered frames (drop --no-render)");
  if (a.window == "on" && a.no_render) throw UsageError("--window on shows nothing with --no-render");
  if (a.window == "on" && software_driver(a))
    throw UsageError("--driver " + a.gl.driver + " renders headless (surfaceless platform); drop --window on");
}

// The window, when asked for and possible (null: play headless); its context replaces the headless one.
std::unique_ptr<PlayWindow> open_window(const PlayArgs& a, uint32_t width, uint32_t height,
                                        player::PlayControls& controls) {
  const auto set = [](const char* v) {
    const char* s = std::getenv(v);
    return s && *s;
  };
  const bool display = set("DISPLAY") || set("WAYLAND_DISPLAY");
  // auto without any display is plain headless use (scripts, CI, ssh): nothing to try and nothing to say.
  if (!(a.window == "on" || (a.window == "auto" && display && !a.no_render && !software_driver(a)))) return nullptr;
  std::string why;
  std::unique_ptr<PlayWindow> window = PlayWindow::open(width, height, "pvtc play " + a.input, controls, &why);
  if (!window && a.window == "on")
    throw UnsupportedError("--window on: " + why +
                           " (run on a desktop, or under a virtual X server: apt-get install xvfb xauth, then "
                           "xvfb-run -a pvtc play ...)");
  if (!window) std::fprintf(stderr, "pvtc play: %s; playing headless\n", why.c_str());
  return window;
}

using TfCycle = std::vector<std::pair<std::string, reference::TransferFunction>>;

// The window's frames: what the controls ask for, until quit, Ctrl-C or the last frame. Paused, it waits
// for events (0.1 s at a time, so Ctrl-C is seen) instead of rendering.
std::function<bool(player::FrameRequest&)> window_frames(const PlayArgs& a, PlayWindow& window,
                                                         player::PlayControls& controls, const TfCycle& cycle,
                                                         uint64_t last_frame) {
  return [&a, &window, &controls, &cycle, last_frame, preset = uint32_t(0), requests = uint64_t(0),
          title = std::string()](player::FrameRequest& req) mutable {
    if (requests >= last_frame) return false;
    for (bool first = true;; first = false) {
      if (g_stop.load() || !window.poll(first ? 0 : 0.1) || controls.quit()) return false;
      if (controls.next_frame()) break;
    }
    ++requests;
    req.position = controls.position();
    req.rotation_deg = controls.rotation_deg();
    if (controls.preset() != preset) {
      preset = controls.preset();
      req.tf = &cycle[preset].second;
    }
    const std::string t = "pvtc play " + a.input + " - frame " + std::to_string(req.position) + ", " +
                          cycle[preset].first + (controls.playing() ? "" : " (paused)");
    if (t != title) window.set_title(title = t);
    return true;
  };
}

void write_outputs(const PlayArgs& a, const player::PlayStats& stats, bool shot_written) {
  std::fputs(stats.to_text().c_str(), stdout);
  if (!a.json.empty()) {
    const std::string j = stats.to_json();
    write_file_atomic(a.json, {reinterpret_cast<const uint8_t*>(j.data()), j.size()});
  }
  if (!a.screenshot.empty() && !shot_written)
    throw FileError(a.screenshot, "not written: frame " + std::to_string(a.screenshot_frame) + " was never rendered (" +
                                      std::to_string(stats.frames) + " frames shown)");
}

int run(const PlayArgs& a) {
  const auto [width, height] = parse_size(a.size);
  player::PlayOptions opt = play_options(a, width, height);
  const bool shot = !a.screenshot.empty();
  check_window_args(a);

  const TfCycle cycle = tf_cycle(a.tf, opt.tf);
  player::PlayControls controls(uint32_t(cycle.size()));
  std::unique_ptr<PlayWindow> window = open_window(a, width, height, controls);
  const uint64_t last_frame = window ? (a.frames ? a.frames : UINT64_MAX) : (a.loop ? UINT64_MAX : 0);
  if (shot && !a.loop && a.frames && a.screenshot_frame >= a.frames)
    throw UsageError("--screenshot-frame " + std::to_string(a.screenshot_frame) + " is never shown (--frames " +
                     std::to_string(a.frames) + ")");

  std::optional<gpu::GlContext> headless;
  if (!window) headless.emplace(context_options(a.gl));
  gpu::GlContext& ctx = window ? window->context() : *headless;

  bool shot_written = false;
  uint64_t shown = 0;
  opt.on_frame = [&](const player::FrameTiming& ft, const gpu::SliceRenderer* r) {
    ++shown;
    if (a.loop && shown == 1) std::fprintf(stderr, "pvtc play: first frame shown, playing until Ctrl-C\n");
    const bool want = shot && ft.frame == a.screenshot_frame && r;
    if (window && r) {
      uint32_t fw = 0, fh = 0;
      std::vector<uint8_t> pixels = window->present(*r, want, &fw, &fh);
      if (want) write_screenshot(a.screenshot, pixels, fw, fh);
      shot_written |= want;
    } else if (want) {
      write_screenshot(a.screenshot, r->read_rgba8(), width, height);
      shot_written = true;
    }
  };
  if (window) {
    std::fprintf(stderr, "pvtc play: a window on %s (%d alpha bits)\n%s", ctx.info().renderer.c_str(),
                 window->alpha_bits(), kControls);
    opt.next_frame = window_frames(a, *window, controls, cycle, last_frame);
  } else if (!a.loop) {
    opt.progress = terminal_progress();
  }
  if (a.loop || window) std::signal(SIGINT, on_interrupt);  // in a window, Ctrl-C quits like Q
  player::PlayStats stats;
  try {
    stats = player::play(ctx, a.input, opt);
  } catch (const FileError&) {
    std::fprintf(stderr, "pvtc play: stopped after %llu frames\n", (unsigned long long)shown);
    throw;
  }
  std::signal(SIGINT, SIG_DFL);
  write_outputs(a, stats, shot_written);
  return int(stats.skipped_groups ? kWarning : kOk);
}

}  // namespace

int gl::play(const PlayArgs& args) { return run(args); }

}  // namespace pvtc::cli
