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
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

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
  Loaders(const ContainerReader& reader, const PlaySchedule& schedule, uint64_t first, uint64_t loads, uint32_t threads,
          bool go_on_after_error, StagingRing& ring, BufferPool& pool, ByteGauge& gauge)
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

// The description of the file and of the play in the statistics (everything but the timings).
void describe(PlayStats& st, const ContainerReader& reader, const gpu::GlContext& ctx, const PlayOptions& opt,
              bool threaded) {
  const ContainerHeader& h = reader.header();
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
}

// Whether the play uses loader threads; checks their settings (before any GL object is made).
bool threaded_pipeline(const PlayOptions& opt) {
  const bool threaded = opt.pipeline == Pipeline::Threaded;
  if (threaded && (opt.loaders == 0 || opt.ring_slots == 0))
    throw UsageError("the threaded pipeline needs at least one loader thread and one ring slot");
  return threaded;
}

reference::SceneParams scene_params(const PlayOptions& opt, const ContainerHeader& h) {
  reference::SceneParams params;
  params.width = opt.width;
  params.height = opt.height;
  params.slices = opt.slices;
  params.ccc = h.encoding.ccc;
  params.rotation_deg = view_rotation(0, opt.deg_per_frame);
  return params;
}

// One play in progress: the file, the GL objects, the staging buffers and loaders, the counters that
// carry from frame to frame. Members are declared in the order they must be built (and torn down in
// reverse: the loaders before the pool they take buffers from).
class Playback {
 public:
  Playback(gpu::GlContext& ctx, const ContainerReader& reader, const PlayOptions& opt, PlayStats& st)
      : ctx_(ctx),
        reader_(reader),
        h_(reader.header()),
        opt_(opt),
        st_(st),
        schedule_(h_.format, h_.steps),
        frames_(opt.loop ? UINT64_MAX : (opt.frames ? opt.frames : h_.steps)),
        loads_(opt.loop || opt.next_frame ? UINT64_MAX : schedule_.loads_for(frames_)),
        threaded_(threaded_pipeline(opt)),
        params_(scene_params(opt, h_)),
        texture_(ctx, h_.format, h_.extent),
        pool_(gauge_) {}

  // The scene and renderer, then the staging buffers, then the loaders: everything before the clock starts.
  void prepare() {
    describe(st_, reader_, ctx_, opt_, threaded_);
    const reference::TransferFunction tf =
        opt_.tf.points.empty() ? reference::transfer_preset(reference::kDefaultTransferFunction) : opt_.tf;
    const reference::Scene scene = reference::make_scene(h_.extent, h_.spacing, tf, params_);
    st_.slices = scene.slices;
    if (opt_.render) renderer_.emplace(ctx_, scene);
    reserve_staging();
    if (threaded_) start_loaders(0);
  }

  // Plays every frame asked for, then stops the loaders and records the staging figures.
  void run() {
    const auto start = Clock::now();
    for (uint64_t f = 0;; ++f) {
      uint64_t position = f;
      std::array<double, 3> rotation{};
      if (!next_request(f, position, rotation)) break;
      const auto t0 = Clock::now();
      const FramePlan plan = schedule_.frame(position);
      FrameTiming ft;
      ft.frame = f;
      ft.step = plan.step;
      ft.group = plan.group;
      ft.channel = plan.channel;
      if (!show_group(plan, int64_t(schedule_.loads_for(position + 1) - 1), ft)) {
        ++st_.skipped_frames;  // skip mode: this step's group could not be loaded
        continue;
      }
      draw(plan, rotation, ft);
      ft.wall_ms = ms_since(t0);
      ++st_.frames;
      if (opt_.keep_per_frame) st_.per_frame.push_back(ft);
      if (opt_.on_frame) opt_.on_frame(ft, renderer_ ? &*renderer_ : nullptr);
      if (!opt_.loop && !opt_.next_frame) report(opt_.progress, "playing", f + 1, frames_);
    }
    st_.total_ms = ms_since(start);
    pipe_.stop();  // joins the loader threads, frees what they staged ahead
    pool_.free_all();
    st_.peak_staging_bytes = gauge_.peak();
    st_.ring_high_water = pipe_.high_water;
    st_.staging_bytes_left = gauge_.now();
  }

 private:
  // Every staging buffer the play can hold at once, faulted in before the clock starts: a ring slot's
  // payload each, and a loader's stored bytes while it decompresses (serial: one of each).
  void reserve_staging() {
    const auto prepare = Clock::now();
    const bool lzo = h_.stage1 != Stage1::None;
    const uint32_t buffers = threaded_ ? opt_.ring_slots + (lzo ? opt_.loaders : 0) : (lzo ? 2 : 1);
    pool_.reserve(std::min(buffers, 2 * reader_.group_count()),
                  std::max(reader_.read_buffer_bytes(), lzo ? *group_bytes(h_.format, h_.extent) : 0));
    st_.prepare_ms = ms_since(prepare);
  }

  void start_loaders(uint64_t first) {
    pipe_.stop();
    pipe_.ring = std::make_unique<StagingRing>(opt_.ring_slots, first);
    pipe_.loaders = std::make_unique<Loaders>(reader_, schedule_, first, loads_, opt_.loaders,
                                              opt_.on_error == OnError::Skip, *pipe_.ring, pool_, gauge_);
    pipe_.next_load = first;
  }

  // The step and view of frame f: from the window's request (which may also change the transfer
  // function), else frame f of the schedule. False when the play is over.
  bool next_request(uint64_t f, uint64_t& position, std::array<double, 3>& rotation) {
    if (opt_.next_frame) {
      FrameRequest req;
      if (!opt_.next_frame(req)) return false;
      position = req.position;
      rotation = req.rotation_deg;
      if (req.tf && opt_.render)
        renderer_.emplace(ctx_, reference::make_scene(h_.extent, h_.spacing, *req.tf, params_));
      return true;
    }
    if (f >= frames_ || (opt_.loop && opt_.stop && opt_.stop->load())) return false;
    rotation = view_rotation(f, opt_.deg_per_frame);
    return true;
  }

  // Brings the group of `plan` (load `load`) into the texture unless it is there or that load failed
  // last; false if the texture does not hold it (skip mode).
  bool show_group(const FramePlan& plan, int64_t load, FrameTiming& ft) {
    if (int64_t(plan.group) != shown_group_ && load != failed_load_) {
      StagedGroup g;
      const auto tw = Clock::now();
      if (threaded_) {
        if (uint64_t(load) != pipe_.next_load) start_loaders(uint64_t(load));  // a jump: load from there on
        if (!pipe_.ring->take(pipe_.next_load, g)) throw std::logic_error("player: the staging ring closed early");
      } else {
        g = load_group(reader_, schedule_.load_group(uint64_t(load)), pool_);
      }
      ft.wait_ms = ms_since(tw);
      if (g.group != plan.group) throw std::logic_error("player: a load arrived out of order");
      if (g.error)
        skip_failed(plan, load, g);
      else
        upload(plan, g, ft);
    }
    return int64_t(plan.group) == shown_group_;
  }

  // A load that failed: an error (stop mode), or reported and skipped until a later pass retries it.
  void skip_failed(const FramePlan& plan, int64_t load, const StagedGroup& g) {
    const std::string what = load_error_text(g.error, reader_);
    if (opt_.on_error == OnError::Stop)
      throw FileError(reader_.path(), "cannot play step " + std::to_string(plan.step) + ": " + what);
    if (threaded_) pipe_.ring->release(pipe_.next_load++);
    failed_load_ = load;
    shown_group_ = -1;  // the texture keeps the previous group, which this step is not in
    ++st_.skipped_groups;
    if (opt_.on_skip) opt_.on_skip(reader_.path().string() + ": skipping a damaged group: " + what);
    if (++failures_in_a_row_ >= schedule_.groups())
      throw FileError(reader_.path(), "no group can be played: the last " + std::to_string(failures_in_a_row_) +
                                          " loads failed, the latest with " + what);
  }

  void upload(const FramePlan& plan, StagedGroup& g, FrameTiming& ft) {
    const auto tu = Clock::now();
    texture_.upload(g.bytes());  // copies into a PBO: the staging buffer is free after this call
    PVTC_GL(glFinish());
    ft.upload_ms = ms_since(tu);
    ft.uploaded = true;
    ft.read_ms = g.read_ms;
    ft.decompress_ms = g.decompress_ms;
    st_.read_ms += g.read_ms;
    st_.decompress_ms += g.decompress_ms;
    st_.group_bytes += g.payload_size;
    st_.stored_bytes += reader_.entry(g.group).stored_size;
    ++st_.uploads;
    pool_.give(std::move(g.payload));
    if (threaded_) pipe_.ring->release(pipe_.next_load++);
    shown_group_ = plan.group;
    failures_in_a_row_ = 0;
    if (opt_.on_upload) opt_.on_upload(plan.group, texture_);
  }

  void draw(const FramePlan& plan, const std::array<double, 3>& rotation, FrameTiming& ft) {
    if (!renderer_) return;
    const auto tr = Clock::now();
    renderer_->set_rotation(rotation);
    renderer_->draw(texture_, plan.channel);
    PVTC_GL(glFinish());
    ft.render_ms = ms_since(tr);
  }

  gpu::GlContext& ctx_;
  const ContainerReader& reader_;
  const ContainerHeader& h_;
  const PlayOptions& opt_;
  PlayStats& st_;
  const PlaySchedule schedule_;
  const uint64_t frames_;
  const uint64_t loads_;
  const bool threaded_;
  const reference::SceneParams params_;
  gpu::GroupTexture texture_;
  std::optional<gpu::SliceRenderer> renderer_;
  ByteGauge gauge_;
  BufferPool pool_;  // outlives the loaders (declared before `pipe_`)
  LoadPipeline pipe_;
  // The group in the texture, and the last load that failed (skip mode; a later pass retries): -1 for none.
  int64_t shown_group_ = -1, failed_load_ = -1;
  uint32_t failures_in_a_row_ = 0;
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
  Playback playback(ctx, reader, opt, st);
  playback.prepare();
  playback.run();
  return st;
}

}  // namespace pvtc::player
