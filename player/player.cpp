#include "player/player.h"

#include <chrono>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "container/container.h"
#include "container/stage1.h"
#include "gpu/gl.h"
#include "gpu/gl_error.h"
#include "player/byte_gauge.h"
#include "player/page_cache.h"
#include "player/play_schedule.h"
#include "player/staging_ring.h"
#include "gpu/slice_renderer.h"
#include "util/error.h"

namespace pvtc::player {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Read (checksum verified by the reader) and decompress one group, counting what it holds in `gauge`.
// The returned payload stays counted until the caller subtracts it.
StagedGroup load_group(const ContainerReader& reader, uint32_t group, ByteGauge& gauge) {
  StagedGroup g;
  g.group = group;
  try {
    const auto t0 = Clock::now();
    std::vector<uint8_t> stored = reader.read_stored(group);
    gauge.add(stored.size());
    g.read_ms = ms_since(t0);
    const ContainerHeader& h = reader.header();
    const uint64_t decoded = reader.entry(group).decoded_size;
    if (h.stage1 == Stage1::None) {
      g.payload = std::move(stored);
    } else {
      const auto t1 = Clock::now();
      try {
        g.payload = stage1_decompress(h.stage1, stored, decoded);
      } catch (const Stage1Error& e) {
        gauge.sub(stored.size());
        throw FileError(reader.path(), describe_group(h, group) + ": " + e.what());
      }
      gauge.add(g.payload.size());
      gauge.sub(stored.size());
      g.decompress_ms = ms_since(t1);
    }
  } catch (...) {
    g.payload.clear();
    g.error = std::current_exception();
  }
  return g;
}

// Rethrows a load's error as a FileError that also names the step being played.
[[noreturn]] void rethrow_for_step(const std::exception_ptr& e, const ContainerReader& reader, uint32_t step) {
  const std::string prefix = reader.path().string() + ": ";
  try {
    std::rethrow_exception(e);
  } catch (const FileError& err) {
    std::string what = err.what();
    if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
    throw FileError(reader.path(), "cannot play step " + std::to_string(step) + ": " + what);
  }
}

// The loader threads of the threaded pipeline: each takes the next load number and fills its slot.
class Loaders {
public:
  Loaders(const ContainerReader& reader, const PlaySchedule& schedule, uint64_t loads, uint32_t threads,
          StagingRing& ring, ByteGauge& gauge)
      : ring_(ring) {
    const ContainerReader* r = &reader;
    const PlaySchedule* s = &schedule;
    StagingRing* q = &ring;
    ByteGauge* b = &gauge;
    for (uint32_t i = 0; i < threads; ++i)
      threads_.emplace_back([this, r, s, q, b, loads] {
        for (;;) {
          const uint64_t n = next_.fetch_add(1);
          if (n >= loads || !q->acquire(n)) return;
          StagedGroup g = load_group(*r, s->load_group(n), *b);
          const bool failed = bool(g.error);
          q->publish(n, std::move(g));
          if (failed) return;  // the GL thread stops there; loading on would only waste time
        }
      });
  }
  ~Loaders() {
    ring_.close();
    for (auto& t : threads_) t.join();
  }

private:
  StagingRing& ring_;
  std::atomic<uint64_t> next_{0};
  std::vector<std::thread> threads_;
};

}  // namespace

PlayStats play(gpu::GlContext& ctx, const std::filesystem::path& file, const PlayOptions& opt) {
  PlayStats st;
  st.file = file.string();
  st.cache = opt.cache == CacheMode::Cold ? "cold" : "warm";
  if (opt.cache == CacheMode::Cold) {
    const CacheDrop d = drop_file_cache(file);
    st.cache_resident_before = d.resident_before;
    st.cache_resident_after = d.resident_after;
  }
  const ContainerReader reader = ContainerReader::open(file);
  const ContainerHeader& h = reader.header();
  const PlaySchedule schedule(h.format, h.steps);
  const uint64_t frames = opt.loop ? UINT64_MAX : (opt.frames ? opt.frames : h.steps);
  const uint64_t loads = opt.loop ? UINT64_MAX : schedule.loads_for(frames);
  const bool threaded = opt.pipeline == Pipeline::Threaded;
  if (threaded && (opt.loaders == 0 || opt.ring_slots == 0))
    throw UsageError("the threaded pipeline needs at least one loader thread and one ring slot");

  st.format = std::string(to_string(h.format));
  st.stage1 = std::string(to_string(h.stage1));
  st.extent = h.extent.to_string();
  st.steps = h.steps;
  st.groups = reader.group_count();
  st.pipeline = threaded ? "threaded" : "serial";
  st.loaders = threaded ? opt.loaders : 1;
  st.ring_slots = threaded ? opt.ring_slots : 0;
  st.renderer = ctx.info().renderer;
  st.rendered = opt.render;
  st.width = opt.width;
  st.height = opt.height;

  reference::SceneParams params;
  params.width = opt.width;
  params.height = opt.height;
  params.slices = opt.slices;
  params.ccc = h.encoding.ccc;
  params.rotation_deg = view_rotation(0, opt.deg_per_frame);
  const reference::TransferFunction tf = opt.tf.points.empty() ? reference::transfer_preset("vorticity") : opt.tf;
  const reference::Scene scene = reference::make_scene(h.extent, h.spacing, tf, params);
  st.slices = scene.slices;

  gpu::GroupTexture texture(ctx, h.format, h.extent);
  std::optional<gpu::SliceRenderer> renderer;
  if (opt.render) renderer.emplace(ctx, scene);

  ByteGauge gauge;
  std::unique_ptr<StagingRing> ring;
  std::unique_ptr<Loaders> loaders;
  if (threaded) {
    ring = std::make_unique<StagingRing>(opt.ring_slots);
    loaders = std::make_unique<Loaders>(reader, schedule, loads, opt.loaders, *ring, gauge);
  }

  uint64_t next_load = 0;
  const auto start = Clock::now();
  for (uint64_t f = 0; f < frames; ++f) {
    if (opt.loop && opt.stop && opt.stop->load()) break;
    const auto t0 = Clock::now();
    const FramePlan plan = schedule.frame(f);
    FrameTiming ft;
    ft.frame = f;
    ft.step = plan.step;
    ft.group = plan.group;
    ft.channel = plan.channel;
    if (plan.new_group) {
      StagedGroup g;
      const auto tw = Clock::now();
      if (threaded) {
        if (!ring->take(next_load, g)) throw std::logic_error("player: the staging ring closed early");
      } else {
        g = load_group(reader, schedule.load_group(next_load), gauge);
      }
      ft.wait_ms = ms_since(tw);
      if (g.error) rethrow_for_step(g.error, reader, plan.step);
      if (g.group != plan.group) throw std::logic_error("player: a load arrived out of order");
      const auto tu = Clock::now();
      texture.upload(g.payload);  // copies into a PBO: the staging buffer is free after this call
      PVTC_GL(glFinish());
      ft.upload_ms = ms_since(tu);
      ft.uploaded = true;
      ft.read_ms = g.read_ms;
      ft.decompress_ms = g.decompress_ms;
      st.read_ms += g.read_ms;
      st.decompress_ms += g.decompress_ms;
      st.group_bytes += g.payload.size();
      st.stored_bytes += reader.entry(g.group).stored_size;
      ++st.uploads;
      gauge.sub(g.payload.size());
      g.payload = {};
      if (threaded) ring->release(next_load);
      ++next_load;
      if (opt.on_upload) opt.on_upload(plan.group, texture);
    }
    if (renderer) {
      const auto tr = Clock::now();
      renderer->set_rotation(view_rotation(f, opt.deg_per_frame));
      renderer->draw(texture, plan.channel);
      PVTC_GL(glFinish());
      ft.render_ms = ms_since(tr);
    }
    ft.wall_ms = ms_since(t0);
    ++st.frames;
    if (opt.keep_per_frame) st.per_frame.push_back(ft);
    if (opt.on_frame) opt.on_frame(ft, renderer ? &*renderer : nullptr);
    if (!opt.loop) report(opt.progress, "playing", f + 1, frames);
  }
  st.total_ms = ms_since(start);
  loaders.reset();  // joins the loader threads
  st.peak_staging_bytes = gauge.peak();
  st.ring_high_water = ring ? ring->high_water() : 0;
  return st;
}

}  // namespace pvtc::player
