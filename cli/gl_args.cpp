// The options of the gl module's commands (gl_args.h), parsed by pvtc itself: their help, defaults and
// checks need no GL, so only running a command loads the module.
#include "cli/gl_args.h"

#include <CLI/CLI.hpp>

#include "gpu/probe_rows.h"

namespace pvtc::cli {

void add_options(CLI::App& app, PlayArgs& a) {
  std::string presets;
  for (const auto& n : reference::transfer_preset_names()) presets += (presets.empty() ? "" : ", ") + n;
  app.add_option("FILE", a.input, "Container file (pvtc encode/import)")->required()->check(CLI::ExistingFile);
  auto* frames = app.add_option("--frames", a.frames,
                                "Frames to play (0: every step once; in a window: until quit); frame f shows step "
                                "f mod T")
                     ->capture_default_str();
  app.add_flag("--loop", a.loop, "Play until interrupted (Ctrl-C), then print the statistics")->excludes(frames);
  app.add_option("--size", a.size, "Viewport WIDTHxHEIGHT in pixels (SPEC §10: 256x256 for 128³ data)")
      ->capture_default_str();
  app.add_option("--slices", a.slices, "View-aligned slices (0: the volume's diagonal in voxels)")
      ->capture_default_str();
  app.add_option("--tf", a.tf, "Transfer function: a preset (" + presets + ") or a JSON file")->capture_default_str();
  app.add_option("--pipeline", a.pipeline,
                 "threaded: loader threads read and decompress ahead of the GL thread; serial: one stage after another")
      ->capture_default_str()
      ->check(CLI::IsMember({"serial", "threaded"}));
  app.add_option("--loaders", a.loaders, "Loader threads (threaded pipeline)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  app.add_option("--ring", a.ring, "Decoded groups staged at most (threaded pipeline)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  app.add_option(
         "--cache", a.cache,
         "cold: drop the file from the OS cache first (posix_fadvise DONTNEED; checked with mincore); warm: leave it")
      ->capture_default_str()
      ->check(CLI::IsMember({"cold", "warm"}));
  app.add_option("--io", a.io,
                 "How groups are read: cached, through the OS page cache; direct, with O_DIRECT (every read comes from "
                 "the disk and fills no cache, whatever --cache says; the file system must support it)")
      ->capture_default_str()
      ->check(CLI::IsMember({"cached", "direct"}));
  app.add_flag("--no-render", a.no_render, "Time the data path alone: load and upload every group, render nothing");
  app.add_option("--json", a.json, "Write the statistics, every frame's timings included, as JSON to this file");
  add_gl_options(app, a.gl);
  app.add_option("--window", a.window,
                 "on: show the frames in a window (GLFW; exit 5 without a display); auto: a window if DISPLAY or "
                 "WAYLAND_DISPLAY is set and one opens, else headless; off: headless. Controls: drag turns the view, "
                 "space play/pause, left/right step, T transfer function, R reset view, Esc/Q quit")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "on", "off"}));
  app.add_option("--screenshot", a.screenshot,
                 "Write frame --screenshot-frame as PNG: read from the window's framebuffer in a window, from the "
                 "renderer's framebuffer headless (the two are equal byte for byte)");
  app.add_option("--screenshot-frame", a.screenshot_frame, "The frame --screenshot saves")->capture_default_str();
  app.add_option("--on-error", a.on_error,
                 "A group that cannot be played (checksum mismatch, short read, bad LZO stream): stop (exit 4), or "
                 "skip its frames, report each skipped group and exit 1 at the end")
      ->capture_default_str()
      ->check(CLI::IsMember({"stop", "skip"}));
}

void add_options(CLI::App& app, ProbeArgs& a) {
  app.add_flag("--json", a.json, "Print the results as JSON on stdout");
  add_gl_options(app, a.gl);
  app.add_option("--probe", a.names, "Run only these probes (repeatable): " + gpu::probe_names());
  app.add_option("--samples", a.samples, "Random samples per case")
      ->capture_default_str()
      ->check(CLI::Range(1u, 1u << 22));
  app.add_option("--seed", a.seed, "Seed of the random inputs")->capture_default_str();
}

void add_options(CLI::App& app, GpuinfoArgs& a) {
  add_gl_options(app, a.gl);
  app.add_flag("--list", a.list, "List the EGL devices and the renderer each one gives");
  app.add_flag("--all-extensions", a.all_extensions, "Print every GL extension of the context");
}

}  // namespace pvtc::cli
