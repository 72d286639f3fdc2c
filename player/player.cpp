#include "player/player.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "container/container.h"
#include "container/stage1.h"
#include "gpu/gl.h"
#include "gpu/gl_error.h"
#include "gpu/slice_renderer.h"
#include "player/buffer_pool.h"
#include "player/byte_gauge.h"
#include "player/page_cache.h"
#include "player/play_schedule.h"
#include "player/staging_ring.h"
#include "util/error.h"

namespace pvtc::player {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Runs fill(buffer) on a buffer from `pool` and counts any growth of its capacity, even when fill throws.
template <typename F>
void fill_counted(BufferPool& pool, std::vector<uint8_t>& buffer, F&& fill) {
  const uint64_t before = buffer.capacity();
  try {
    fill(buffer);
  } catch (...) {
    pool.grew(before, buffer);
    throw;
  }
  pool.grew(before, buffer);
}

// Read (checksum verified by the reader) and decompress one group into buffers from `pool`; the stored
// bytes' buffer goes back to the pool once decompressed, the payload's when the caller is done with it.
StagedGroup load_group(const ContainerReader& reader, uint32_t group, BufferPool& pool) {
  StagedGroup g;
  g.group = group;
  std::vector<uint8_t> stored = pool.take();
  try {
    const auto t0 = Clock::now();
    std::span<const uint8_t> bytes;
    fill_counted(pool, stored, [&](std::vector<uint8_t>& b) { bytes = reader.read_stored_into(group, b); });
    g.read_ms = ms_since(t0);
    const ContainerHeader& h = reader.header();
    const uint64_t decoded = reader.entry(group).decoded_size;
    if (h.stage1 == Stage1::None) {
      g.payload_at = uint64_t(bytes.data() - stored.data());
      g.payload_size = bytes.size();
      g.payload = std::move(stored);  // moving keeps the buffer, so payload_at still holds
    } else {
      const auto t1 = Clock::now();
      g.payload = pool.take();
      try {
        fill_counted(pool, g.payload,
                     [&](std::vector<uint8_t>& b) { stage1_decompress_into(h.stage1, bytes, decoded, b); });
        g.payload_size = g.payload.size();
      } catch (const Stage1Error& e) {
        throw FileError(reader.path(), describe_group(h, group) + ": " + e.what());
      }
      g.decompress_ms = ms_since(t1);
    }
  } catch (...) {
    g.error = std::current_exception();
    pool.give(std::move(g.payload));
    g.payload = {};
  }
  pool.give(std::move(stored));  // a no-op when it became the payload
  return g;
}

// A load's error as text without the file's name: "group 2 (steps 6-8): checksum mismatch (...)".
std::string load_error_text(const std::exception_ptr& e, const ContainerReader& reader) {
  const std::string prefix = reader.path().string() + ": ";
  try {
    std::rethrow_exception(e);
  } catch (const FileError& err) {
    std::string what = err.what();
    if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
    return what;
  }
}

// The loader threads of the threaded pipeline: each takes the next load number (from `first` up to
// `loads`) and fills its slot. With `go_on_after_error` (skip mode) a failed load does not stop them.
class Loaders {
public:
  Loaders(const ContainerReader& reader, const PlaySchedule& schedule, uint64_t first, uint64_t loads,
          uint32_t threads, bool go_on_after_error, StagingRing& ring, BufferPool& pool, ByteGauge& gauge)
      : ring_(ring), gauge_(gauge), next_(first) {
    const ContainerReader* r = &reader;
    const PlaySchedule* s = &schedule;
    StagingRing* q = &ring;
    BufferPool* b = &pool;
    for (uint32_t i = 0; i < threads; ++i)
      threads_.emplace_back([this, r, s, q, b, loads, go_on_after_error] {
        for (;;) {
          const uint64_t n = next_.fetch_add(1);
          if (n >= loads || !q->acquire(n)) return;
          StagedGroup g = load_group(*r, s->load_group(n), *b);
          const bool failed = bool(g.error);
          q->publish(n, std::move(g));
          if (failed && !go_on_after_error) return;  // the GL thread stops there; loading on would waste time
        }
      });
  }
  // Closes the ring, joins the threads and frees what they staged that the GL thread never took.
  ~Loaders() {
    ring_.close();
    for (auto& t : threads_) t.join();
    gauge_.sub(ring_.drop_all());
  }

private:
  StagingRing& ring_;
  ByteGauge& gauge_;
  std::atomic<uint64_t> next_;
  std::vector<std::thread> threads_;
};

// The threaded pipeline's ring and loaders, restartable at any load (the window stepping backwards).
struct LoadPipeline {
  std::unique_ptr<StagingRing> ring;
  std::unique_ptr<Loaders> loaders;
  uint64_t next_load = 0;   // the load the ring hands out next
  uint32_t high_water = 0;  // over every ring so far

  void stop() {
    loaders.reset();  // before the ring it uses
    if (ring) high_water = std::max(high_water, ring->high_water());
    ring.reset();
  }
  ~LoadPipeline() { stop(); }
};

}  // namespace

PlayStats play(gpu::GlContext& ctx, const std::filesystem::path& file, const PlayOptions& opt) {
  PlayStats st;
  st.file = file.string();
  st.cache = opt.cache == CacheMode::Cold ? "cold" : "warm";
  st.io = std::string(to_string(opt.io));
  if (opt.cache == CacheMode::Cold) {
    const CacheDrop d = drop_file_cache(file);
    st.cache_resident_before = d.resident_before;
    st.cache_resident_after = d.resident_after;
  }
  const ContainerReader reader = ContainerReader::open(file, opt.io);
  const ContainerHeader& h = reader.header();
  const PlaySchedule schedule(h.format, h.steps);
  const uint64_t frames = opt.loop ? UINT64_MAX : (opt.frames ? opt.frames : h.steps);
  const uint64_t loads = opt.loop || opt.next_frame ? UINT64_MAX : schedule.loads_for(frames);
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

  // Every staging buffer the play can hold at once, faulted in before the clock starts: a ring slot's
  // payload each, and a loader's stored bytes while it decompresses (serial: one of each).
  const auto prepare = Clock::now();
  ByteGauge gauge;
  BufferPool pool(gauge);  // outlives the loaders (declared before `pipe`)
  const bool lzo = h.stage1 != Stage1::None;
  const uint32_t buffers = threaded ? opt.ring_slots + (lzo ? opt.loaders : 0) : (lzo ? 2 : 1);
  pool.reserve(std::min(buffers, 2 * reader.group_count()),
               std::max(reader.read_buffer_bytes(), lzo ? *group_bytes(h.format, h.extent) : 0));
  st.prepare_ms = ms_since(prepare);
  LoadPipeline pipe;
  auto start_loaders = [&](uint64_t first) {
    pipe.stop();
    pipe.ring = std::make_unique<StagingRing>(opt.ring_slots, first);
    pipe.loaders = std::make_unique<Loaders>(reader, schedule, first, loads, opt.loaders,
                                             opt.on_error == OnError::Skip, *pipe.ring, pool, gauge);
    pipe.next_load = first;
  };
  if (threaded) start_loaders(0);

  // The group in the texture, and the last load that failed (skip mode; a later pass retries): -1 for none.
  int64_t shown_group = -1, failed_load = -1;
  uint32_t failures_in_a_row = 0;
  const auto start = Clock::now();
  for (uint64_t f = 0;; ++f) {
    uint64_t position = f;
    std::array<double, 3> rotation{};
    if (opt.next_frame) {
      FrameRequest req;
      if (!opt.next_frame(req)) break;
      position = req.position;
      rotation = req.rotation_deg;
      if (req.tf && opt.render) renderer.emplace(ctx, reference::make_scene(h.extent, h.spacing, *req.tf, params));
    } else {
      if (f >= frames || (opt.loop && opt.stop && opt.stop->load())) break;
      rotation = view_rotation(f, opt.deg_per_frame);
    }
    const auto t0 = Clock::now();
    const FramePlan plan = schedule.frame(position);
    const int64_t load = int64_t(schedule.loads_for(position + 1) - 1);  // the load holding this step
    FrameTiming ft;
    ft.frame = f;
    ft.step = plan.step;
    ft.group = plan.group;
    ft.channel = plan.channel;
    if (int64_t(plan.group) != shown_group && load != failed_load) {
      StagedGroup g;
      const auto tw = Clock::now();
      if (threaded) {
        if (uint64_t(load) != pipe.next_load) start_loaders(uint64_t(load));  // a jump: load from there on
        if (!pipe.ring->take(pipe.next_load, g)) throw std::logic_error("player: the staging ring closed early");
      } else {
        g = load_group(reader, schedule.load_group(uint64_t(load)), pool);
      }
      ft.wait_ms = ms_since(tw);
      if (g.group != plan.group) throw std::logic_error("player: a load arrived out of order");
      if (g.error) {
        const std::string what = load_error_text(g.error, reader);
        if (opt.on_error == OnError::Stop)
          throw FileError(reader.path(), "cannot play step " + std::to_string(plan.step) + ": " + what);
        if (threaded) pipe.ring->release(pipe.next_load++);
        failed_load = load;
        shown_group = -1;  // the texture keeps the previous group, which this step is not in
        ++st.skipped_groups;
        if (opt.on_skip) opt.on_skip(reader.path().string() + ": skipping a damaged group: " + what);
        if (++failures_in_a_row >= schedule.groups())
          throw FileError(reader.path(), "no group can be played: the last " + std::to_string(failures_in_a_row) +
                                             " loads failed, the latest with " + what);
      } else {
        const auto tu = Clock::now();
        texture.upload(g.bytes());  // copies into a PBO: the staging buffer is free after this call
        PVTC_GL(glFinish());
        ft.upload_ms = ms_since(tu);
        ft.uploaded = true;
        ft.read_ms = g.read_ms;
        ft.decompress_ms = g.decompress_ms;
        st.read_ms += g.read_ms;
        st.decompress_ms += g.decompress_ms;
        st.group_bytes += g.payload_size;
        st.stored_bytes += reader.entry(g.group).stored_size;
        ++st.uploads;
        pool.give(std::move(g.payload));
        if (threaded) pipe.ring->release(pipe.next_load++);
        shown_group = plan.group;
        failures_in_a_row = 0;
        if (opt.on_upload) opt.on_upload(plan.group, texture);
      }
    }
    if (int64_t(plan.group) != shown_group) {  // skip mode: this step's group could not be loaded
      ++st.skipped_frames;
      continue;
    }
    if (renderer) {
      const auto tr = Clock::now();
      renderer->set_rotation(rotation);
      renderer->draw(texture, plan.channel);
      PVTC_GL(glFinish());
      ft.render_ms = ms_since(tr);
    }
    ft.wall_ms = ms_since(t0);
    ++st.frames;
    if (opt.keep_per_frame) st.per_frame.push_back(ft);
    if (opt.on_frame) opt.on_frame(ft, renderer ? &*renderer : nullptr);
    if (!opt.loop && !opt.next_frame) report(opt.progress, "playing", f + 1, frames);
  }
  st.total_ms = ms_since(start);
  pipe.stop();  // joins the loader threads, frees what they staged ahead
  pool.free_all();
  st.peak_staging_bytes = gauge.peak();
  st.ring_high_water = pipe.high_water;
  st.staging_bytes_left = gauge.now();
  return st;
}

}  // namespace pvtc::player
