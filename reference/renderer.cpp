#include "reference/renderer.h"

#include <sys/mman.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include "codec/block_decode.h"
#include "codec/fast_decode.h"
#include "reference/blend.h"
#include "reference/embree_range.h"
#include "reference/empty_space.h"
#include "reference/fast_taps.h"
#include "reference/fixed8_color.h"
#include "reference/packet_loop.h"
#include "reference/pipeline.h"
#include "reference/sample_fetch.h"
#include "reference/sampled_format.h"
#include "util/cpu.h"
#include "util/error.h"
#include "util/name_table.h"

namespace pvtc::reference {

FrameVolume frame_volume_raw(Extent3 extent, std::span<const uint8_t> voxels) {
  if (voxels.size() != extent.voxels())
    throw std::invalid_argument("frame_volume_raw: " + std::to_string(voxels.size()) + " voxels for a " +
                                extent.to_string() + " volume");
  FrameVolume f;
  f.format = Format::Raw;
  f.extent = f.texture = extent;
  f.channels = 1;
  f.texels.assign(voxels.begin(), voxels.end());
  return f;
}

FrameVolume frame_volume_texels(Format format, Extent3 extent, std::span<const Rgba8> texels, uint32_t channel) {
  FrameVolume f;
  f.format = format;
  f.extent = extent;
  f.texture = sampled_texture(format, extent);
  const Extent3 padded = padded_extent(format, extent);
  if (texels.size() != padded.voxels())
    throw std::invalid_argument("frame_volume_texels: " + std::to_string(texels.size()) + " texels for a " +
                                padded.to_string() + " texture");
  if (channel >= format_info(format).steps_per_group)
    throw std::invalid_argument("frame_volume_texels: channel " + std::to_string(channel) + " of a " +
                                std::string(to_string(format)) + " group");
  f.channels = format == Format::EPVTC ? 2 : 1;
  f.texels.resize(f.texture.voxels() * f.channels);  // the first layers: a 3D footprint's padding is not sampled
  for (size_t i = 0; i < f.texture.voxels(); ++i) {
    const Rgba8& t = texels[i];
    f.texels[i * f.channels] = channel == 0 ? t.r : channel == 1 ? t.g : channel == 2 ? t.b : t.a;
    if (f.channels == 2) f.texels[i * 2 + 1] = t.a;
  }
  return f;
}

FrameVolume frame_volume_group(Format format, Extent3 extent, std::span<const uint8_t> payload, uint32_t channel,
                               DecodeProfile profile) {
  if (format == Format::Raw) {
    if (channel != 0) throw std::invalid_argument("frame_volume_group: raw groups hold one step");
    return frame_volume_raw(extent, payload);
  }
  // Straight into the frame's layout: the same bytes as frame_volume_texels(decode_group_texels()).
  FrameVolume f;
  f.format = format;
  f.extent = extent;
  f.texture = sampled_texture(format, extent);
  f.channels = format == Format::EPVTC ? 2 : 1;
  f.texels.resize(padded_extent(format, extent).voxels() * f.channels);
  decode_group_channel(format, extent, payload, profile, channel, f.texels);
  f.texels.resize(f.texture.voxels() * f.channels);  // a 3D footprint's padding layers are last
  return f;
}

// The fp32 samples of v = (base_k + x) + y differ from the affine function of k computed here in double by
// at most g.coord_error (slice_geometry.h), a few ulps: the margin is at least 10⁻⁵ and twice that bound.
AnalyticSliceRanges::AnalyticSliceRanges(const SliceGeometry& g)
    : dk_(slice_step(g)), slices_(uint32_t(g.slices.size())) {
  for (size_t a = 0; a < 3; ++a) {
    base_[a] = g.slices.front().base[a];
    inv_dk_[a] = dk_[a] != 0 ? 1.0 / dk_[a] : 0.0;
    du_[a] = g.du[a];
    dv_[a] = g.dv[a];
    margin_[a] = std::max(1e-5, 2 * g.coord_error[a]);
  }
}

SliceRange AnalyticSliceRanges::operator()(uint32_t px, uint32_t py) const {
  const double fx = px + 0.5, fy = py + 0.5;
  double lo = 0, hi = double(slices_) - 1;
  for (int a = 0; a < 3; ++a) {
    const double c = base_[a] + fx * du_[a] + fy * dv_[a];
    if (dk_[a] == 0) {
      if (c < -margin_[a] || c > 1 + margin_[a]) return {0, 0};
      continue;
    }
    double k0 = (-margin_[a] - c) * inv_dk_[a], k1 = (1 + margin_[a] - c) * inv_dk_[a];
    if (k0 > k1) std::swap(k0, k1);
    lo = std::max(lo, k0);
    hi = std::min(hi, k1);
  }
  if (!(lo <= hi)) return {0, 0};
  // Widen by a slice either way against the rounding of the products by 1/dk (a few ulps).
  const double first = std::max(0.0, std::floor(lo) - 1), last = std::min(double(slices_), std::ceil(hi) + 2);
  if (first >= last) return {0, 0};
  return {uint32_t(first), uint32_t(last)};
}

namespace {

// For a sample at slice k whose first taps (i, j, l) are in an empty brick of `level` (coarsest_empty() >= 0):
// the last slice the pixel's loop may jump to, every sample after k up to it having its first taps in the cube
// of empty bricks around that brick (level 0, or 1 where its brick of level 1 is empty); a level-2 brick may
// reach further.
uint32_t empty_jump(const EmptySpace& empty, const BrickRay& ray, int level, uint32_t k, int32_t i, int32_t j,
                    int32_t l) {
  uint32_t jump_to = ray.last_slice_in_box(k, empty.empty_cube(level == 0 ? 0 : 1, i, j, l));
  if (level == 2) jump_to = std::max(jump_to, ray.last_slice_in_brick(k, i, j, l, kBrickShift[2]));
  return jump_to;
}

// The slices of pixel (px, py) whose samples are inside the volume: within the pixel's range (and the slices
// that can reach a brick that is not empty), found from both ends. They are consecutive (slice_geometry.h: v
// is monotone in k), so the loop over them needs no test per slice.
template <typename Ranges>
SliceRange inside_slices(const SliceGeometry& g, const Ranges& ranges, const OccupiedSlices* occupied, uint32_t px,
                         uint32_t py) {
  SliceRange range = ranges(px, py);
  if (occupied) {
    const SliceRange o = occupied->at(px, py);
    range = {std::max(range.first, o.first), std::min(range.last, o.last)};
  }
  const auto inside = [&](uint32_t k) { return inside_volume(volume_coordinate(g.slices[k], g.du, g.dv, px, py)); };
  while (range.first < range.last && !inside(range.first)) ++range.first;
  while (range.last > range.first && !inside(range.last - 1)) --range.last;
  return range;
}

void add_stats(RenderStats& to, const RenderStats& from) {
  to.samples_tested += from.samples_tested;
  to.samples_filtered += from.samples_filtered;
  for (size_t l = 0; l < to.jumps.size(); ++l) to.jumps[l] += from.jumps[l];
}

// The model: a pixel at a time, each sample through the pipeline's scalar steps.
template <Format F, typename Pipeline, typename Ranges>
void render_tiles(const Scene& scene, const SliceGeometry& g, const typename Pipeline::Fetch& fetch,
                  const EmptySpace* empty, const Ranges& ranges, std::vector<uint8_t>& img, RenderStats* stats) {
  const Texel* table = scene.transfer.data();
  std::array<double, 3> texel_scale{};
  if constexpr (Pipeline::kSkipsEmpty) texel_scale = fetch.texel_scale(F);
  const BrickRay::Frame rays(g, texel_scale);
  std::optional<OccupiedSlices> occupied;
  if (Pipeline::kSkipsEmpty && empty) occupied.emplace(*empty, g, rays, scene.width, scene.height);
  std::mutex stats_mutex;
  tbb::parallel_for(
      tbb::blocked_range2d<uint32_t>(0, scene.height, 16, 0, scene.width, 16),
      [&](const tbb::blocked_range2d<uint32_t>& r) {
        RenderStats local;
        for (uint32_t py = r.rows().begin(); py < r.rows().end(); ++py)
          for (uint32_t px = r.cols().begin(); px < r.cols().end(); ++px) {
            const SliceRange range = inside_slices(g, ranges, occupied ? &*occupied : nullptr, px, py);
            // The shader's x = fx·du and y = fy·dv do not depend on the slice.
            const float fx = float(px) + 0.5f, fy = float(py) + 0.5f;
            const Vec3f xu{fx * g.du[0], fx * g.du[1], fx * g.du[2]};
            const Vec3f yv{fy * g.dv[0], fy * g.dv[1], fy * g.dv[2]};
            const BrickRay ray = empty ? BrickRay(rays, fx, fy) : BrickRay();
            typename Pipeline::Color dst = Pipeline::clear();
            uint64_t tested = 0, filtered = 0;
            for (uint32_t k = range.first; k < range.last; ++k) {
              const Vec3f& b = g.slices[k].base;
              Vec3f v;
              for (int a = 0; a < 3; ++a) {
                const float s = b[a] + xu[a];
                v[a] = s + yv[a];
              }
              ++tested;
              const auto t = fetch.template taps<F>(v);
              if constexpr (Pipeline::kSkipsEmpty)
                if (empty) {
                  const int level = empty->coarsest_empty(t.x.i0, t.y.i0, t.z.i0);
                  if (level >= 0) {  // src (0, 0, 0, 0): dst unchanged; so are the next slices up to the jump
                    ++local.jumps[size_t(level)];
                    k = empty_jump(*empty, ray, level, k, t.x.i0, t.y.i0, t.z.i0);
                    continue;
                  }
                }
              ++filtered;
              dst = Pipeline::over(table, fetch.template value<F>(t), dst);
            }
            local.samples_tested += tested;
            local.samples_filtered += filtered;
            const Texel out = Pipeline::store(dst);
            std::copy(out.begin(), out.end(), img.begin() + (size_t(py) * scene.width + px) * 4);
          }
        if (stats) {
          const std::lock_guard<std::mutex> lock(stats_mutex);
          add_stats(*stats, local);
        }
      });
}

// The packet loop's view of one packet's empty-space jumps (packet_loop.h PacketFrame::jump); a lane's ray is
// made at its first jump.
struct PacketJumps {
  const EmptySpace* empty = nullptr;
  const BrickRay::Frame* frame = nullptr;
  uint32_t px = 0, py = 0;
  std::array<BrickRay, kPacketLanes> rays;
  std::array<bool, kPacketLanes> made{};
  RenderStats* stats = nullptr;
};

uint32_t packet_jump(void* context, uint32_t lane, uint32_t k, int32_t i, int32_t j, int32_t l) {
  PacketJumps& c = *static_cast<PacketJumps*>(context);
  if (!c.made[lane]) {
    c.rays[lane] = BrickRay(*c.frame, float(c.px + lane) + 0.5f, float(c.py) + 0.5f);
    c.made[lane] = true;
  }
  const int level = c.empty->coarsest_empty(i, j, l);  // >= 0: the finest brick is empty
  ++c.stats->jumps[size_t(level)];
  return empty_jump(*c.empty, c.rays[lane], level, k, i, j, l);
}

// PacketFrame::source: the premultiplied source colour of each 8-bit result (and E-PVTC alpha mix), through
// the same value and lookup as the scalar loop.
template <Format F>
std::vector<uint32_t> packet_sources(const Texel* table, const Fixed8Pipeline::Fetch& fetch) {
  const uint32_t alphas = F == Format::EPVTC ? 256 : 1;
  std::vector<uint32_t> words(256 * alphas);
  for (uint32_t c = 0; c < 256; ++c)
    for (uint32_t a = 0; a < alphas; ++a) {
      const Texel t = Fixed8Pipeline::lookup(table, fetch.template fixed8_value<F>(int(c), int(a)));
      std::memcpy(&words[c * alphas + a], t.data(), 4);
    }
  return words;
}

// The same frame as render_tiles<Fixed8Pipeline> through the packet loop `loop`; false (nothing drawn) where
// the packet loop does not draw this fetch or texture.
template <typename Ranges>
bool render_packets(const Scene& scene, const SliceGeometry& g, const FrameTexels& volume,
                    const Fixed8Pipeline::Fetch& fetch, const EmptySpace* empty, const Ranges& ranges, PixelLoop loop,
                    std::vector<uint8_t>& img, RenderStats* stats) {
  PacketFrame frame;
  if (!fetch.describe(frame)) return false;
  const Format f = volume.format;
  const uint64_t bytes = volume.texture.voxels() * volume.channels;
  if (bytes < 4 || bytes > uint64_t(INT32_MAX)) return false;  // the lanes' offsets are int32
  frame.texels = volume.data;
  frame.bytes = int32_t(bytes);
  frame.row_stride = int32_t(volume.texture.x * volume.channels);
  frame.layer_stride = int32_t(uint64_t(volume.texture.x) * volume.texture.y * volume.channels);
  std::array<std::vector<float>, 3> base;
  for (size_t a = 0; a < 3; ++a) {
    base[a].resize(g.slices.size());
    for (size_t k = 0; k < g.slices.size(); ++k) base[a][k] = g.slices[k].base[a];
    frame.base[a] = base[a].data();
    frame.du[a] = g.du[a];
    frame.dv[a] = g.dv[a];
  }
  const Texel* table = scene.transfer.data();
  const std::vector<uint32_t> sources = f == Format::Raw    ? packet_sources<Format::Raw>(table, fetch)
                                        : f == Format::PVTC ? packet_sources<Format::PVTC>(table, fetch)
                                                            : packet_sources<Format::EPVTC>(table, fetch);
  frame.source = sources.data();
  const BrickRay::Frame rays(g, fetch.texel_scale(f));
  std::optional<OccupiedSlices> occupied;
  std::vector<uint8_t> empty_table;
  if (empty) {
    occupied.emplace(*empty, g, rays, scene.width, scene.height);
    empty_table = empty->empty_table(0);
    empty_table.resize(empty_table.size() + 3, 0);  // fetch_word reads a word at each brick's byte
    frame.empty = empty_table.data();
    const Extent3 bricks = empty->bricks(0);
    frame.empty_nx = bricks.x;
    frame.empty_ny = bricks.y;
    frame.empty_shift = kBrickShift[0];
    frame.jump = packet_jump;
  }
  const auto kernel = loop == PixelLoop::Avx2 ? render_packet_avx2 : render_packet_sse2;
  const uint32_t packets_x = (scene.width + kPacketLanes - 1) / kPacketLanes;
  std::mutex stats_mutex;
  tbb::parallel_for(tbb::blocked_range2d<uint32_t>(0, scene.height, 16, 0, packets_x, 2),
                    [&](const tbb::blocked_range2d<uint32_t>& r) {
                      RenderStats local;
                      PacketJumps jumps;
                      jumps.empty = empty;
                      jumps.frame = &rays;
                      jumps.stats = &local;
                      for (uint32_t py = r.rows().begin(); py < r.rows().end(); ++py)
                        for (uint32_t q = r.cols().begin(); q < r.cols().end(); ++q) {
                          Packet p;
                          p.px = q * kPacketLanes;
                          p.py = py;
                          p.lanes = std::min(kPacketLanes, scene.width - p.px);
                          p.out = img.data() + (size_t(py) * scene.width + p.px) * 4;
                          p.jump_context = &jumps;
                          jumps.px = p.px;
                          jumps.py = py;
                          jumps.made = {};
                          for (uint32_t l = 0; l < p.lanes; ++l) {
                            const SliceRange range =
                                inside_slices(g, ranges, occupied ? &*occupied : nullptr, p.px + l, py);
                            p.first[l] = range.first;
                            p.last[l] = range.last;
                          }
                          kernel(f, frame, p);
                          local.samples_tested += p.tested;
                          local.samples_filtered += p.filtered;
                        }
                      if (stats) {
                        const std::lock_guard<std::mutex> lock(stats_mutex);
                        add_stats(*stats, local);
                      }
                    });
  return true;
}

struct AllSlices {
  uint32_t n;
  SliceRange operator()(uint32_t, uint32_t) const { return {0, n}; }
};

template <typename Pipeline, typename Ranges>
void render_format(const Scene& scene, Format f, const SliceGeometry& g, const typename Pipeline::Fetch& fetch,
                   const EmptySpace* empty, const Ranges& ranges, std::vector<uint8_t>& img, RenderStats* stats) {
  switch (f) {
    case Format::Raw:
      return render_tiles<Format::Raw, Pipeline>(scene, g, fetch, empty, ranges, img, stats);
    case Format::PVTC:
      return render_tiles<Format::PVTC, Pipeline>(scene, g, fetch, empty, ranges, img, stats);
    case Format::EPVTC:
      return render_tiles<Format::EPVTC, Pipeline>(scene, g, fetch, empty, ranges, img, stats);
    default:  // ASTC: sampled as PVTC (sampled_format.h; render_texels passes PVTC already)
      return render_tiles<Format::PVTC, Pipeline>(scene, g, fetch, empty, ranges, img, stats);
  }
}

template <typename Pipeline, typename Ranges>
void render_ranges(const Scene& scene, const FrameTexels& volume, const SliceGeometry& g,
                   const typename Pipeline::Fetch& fetch, const EmptySpace* skip, const Ranges& ranges,
                   const RenderOptions& opt, std::vector<uint8_t>& img) {
  if constexpr (std::is_same_v<Pipeline, Fixed8Pipeline>) {
    const PixelLoop loop = resolve_pixel_loop(opt.loop);
    if (loop != PixelLoop::Scalar && render_packets(scene, g, volume, fetch, skip, ranges, loop, img, opt.stats))
      return;
  }
  render_format<Pipeline>(scene, volume.format, g, fetch, skip, ranges, img, opt.stats);
}

template <typename Pipeline>
void render_with(const Scene& scene, const FrameTexels& volume, const SliceGeometry& g, const EmptySpace* skip,
                 const RenderOptions& opt, std::vector<uint8_t>& img) {
  const typename Pipeline::Fetch fetch(scene, volume, opt.model.defects);
  switch (opt.range) {
    case SliceRangeMethod::All:
      render_ranges<Pipeline>(scene, volume, g, fetch, skip, AllSlices{uint32_t(g.slices.size())}, opt, img);
      break;
    case SliceRangeMethod::Analytic:
      render_ranges<Pipeline>(scene, volume, g, fetch, skip, AnalyticSliceRanges(g), opt, img);
      break;
    case SliceRangeMethod::Embree:
      render_ranges<Pipeline>(scene, volume, g, fetch, skip, EmbreeSliceRanges(g), opt, img);
      break;
  }
}

}  // namespace

std::string_view to_string(PixelLoop loop) { return name_in(kPixelLoopNames, loop, "unknown"); }

std::optional<PixelLoop> parse_pixel_loop(std::string_view name) { return value_in(kPixelLoopNames, name); }

std::vector<std::string> pixel_loop_names() { return name_list(kPixelLoopNames); }

bool pixel_loop_available(PixelLoop loop) {
  switch (loop) {
    case PixelLoop::Best:
    case PixelLoop::Scalar:
      return true;
    case PixelLoop::Sse2:
#if defined(__SSE2__)
      return true;
#else
      return false;
#endif
    case PixelLoop::Avx2:
      return cpu_has_avx2();
  }
  return false;
}

PixelLoop resolve_pixel_loop(PixelLoop loop) {
  if (loop != PixelLoop::Best) return loop;
  if (pixel_loop_available(PixelLoop::Avx2)) return PixelLoop::Avx2;
  if (pixel_loop_available(PixelLoop::Sse2)) return PixelLoop::Sse2;
  return PixelLoop::Scalar;
}

bool float_tiles_resident(uint32_t width, uint32_t height) {
  // softpipe's colour cache: 64×64-pixel float tiles in 50 slots, tile (tx, ty) in slot (tx + 5·ty) mod 50.
  const uint32_t tw = (width + 63) / 64, th = (height + 63) / 64;
  std::vector<bool> used(50, false);
  for (uint32_t ty = 0; ty < th; ++ty)
    for (uint32_t tx = 0; tx < tw; ++tx) {
      const uint32_t slot = (tx + 5 * ty) % 50;
      if (used[slot]) return false;
      used[slot] = true;
    }
  return true;
}

void check_renders(const DriverModel& model, uint32_t width, uint32_t height) {
  pipeline_kind(model);  // throws for a row no pipeline draws
  if (model.float_framebuffer() && !float_tiles_resident(width, height))
    throw UnsupportedError("driver model '" + std::string(model.name) +
                           "' is exact for framebuffers whose 64x64 "
                           "colour tiles all stay in its 50-slot tile cache (up to 320x640 pixels); " +
                           std::to_string(width) + "x" + std::to_string(height) +
                           " evicts tiles mid-frame, which "
                           "rounds the float framebuffer at points the model does not follow");
}

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

void check_loop(PixelLoop loop) {
  if (!pixel_loop_available(loop))
    throw UnsupportedError("the " + std::string(to_string(loop)) + " pixel loop does not run on this CPU or build");
}

void check_frame(const Scene& scene, Extent3 extent) {
  if (scene.framebuffer != FramebufferFormat::RGBA8)
    throw UnsupportedError("the reference renderer writes RGBA8 framebuffers only (asked for " +
                           std::string(to_string(scene.framebuffer)) + ")");
  if (extent != scene.volume)
    throw std::invalid_argument("render_frame: the volume is " + extent.to_string() + ", the scene's " +
                                scene.volume.to_string());
}

// The pixel loop over texels that hold every value a sample outside `empty`'s empty bricks reads.
std::vector<uint8_t> render_texels(const Scene& scene, const FrameTexels& texels, const EmptySpace* empty,
                                   const RenderOptions& opt) {
  const auto t0 = Clock::now();
  const SliceGeometry g = slice_geometry(scene);
  std::vector<uint8_t> img(size_t(scene.width) * scene.height * 4, 0);
  FrameTexels volume = texels;
  volume.format = sampled_format(texels.format);  // ASTC texels are sampled as PVTC's (sampled_format.h)
  switch (pipeline_kind(opt.model)) {
    case PipelineKind::Float32:
      render_with<Float32Pipeline>(scene, volume, g, nullptr, opt, img);
      break;
    case PipelineKind::Fixed8:
      render_with<Fixed8Pipeline>(scene, volume, g, empty && empty->any() ? empty : nullptr, opt, img);
      break;
  }
  if (opt.timings) opt.timings->render_ms = ms_since(t0);
  return img;
}

// An uninitialised buffer of n bytes for the texels of decode on demand. Only the blocks a frame reads are
// written, scattered over the whole texture, so with 4 KiB pages most of the decode's time went to first-touch
// faults (one per page); the buffer is 2 MiB-aligned and offered to transparent huge pages (Linux, THP
// in "madvise" or "always" mode), where a few faults map it all. Elsewhere it is plain memory.
class TexelBuffer {
 public:
  explicit TexelBuffer(size_t n) {
    constexpr size_t kHuge = size_t(2) << 20;
    const size_t bytes = std::max(kHuge, (n + kHuge - 1) / kHuge * kHuge);
    data_.reset(static_cast<uint8_t*>(std::aligned_alloc(kHuge, bytes)));
    if (!data_) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    ::madvise(data_.get(), bytes, MADV_HUGEPAGE);  // a hint: where refused, 4 KiB pages as before
#endif
  }
  uint8_t* data() const { return data_.get(); }

 private:
  struct Free {
    void operator()(uint8_t* p) const { std::free(p); }
  };
  std::unique_ptr<uint8_t, Free> data_;
};

bool skips_empty(const RenderOptions& opt) {
  // The jumps are proven for the fixed-point taps (pipeline.h kSkipsEmpty).
  return opt.skip_empty && pipeline_kind(opt.model) == PipelineKind::Fixed8;
}

}  // namespace

std::vector<uint8_t> render_frame(const Scene& scene, const FrameVolume& volume, const RenderOptions& opt) {
  check_frame(scene, volume.extent);
  if (volume.texels.size() != volume.texture.voxels() * volume.channels ||
      volume.channels != (volume.format == Format::EPVTC ? 2u : 1u))
    throw std::invalid_argument("render_frame: the frame volume's texel count does not match its size");
  check_renders(opt.model, scene.width, scene.height);
  check_loop(opt.loop);
  std::optional<EmptySpace> empty;
  if (skips_empty(opt)) {
    const auto t0 = Clock::now();
    empty.emplace(scene, volume);
    if (opt.timings) opt.timings->empty_space_ms = ms_since(t0);
  }
  return render_texels(scene, volume.view(), empty ? &*empty : nullptr, opt);
}

std::vector<uint8_t> render_frame(const Scene& scene, const FrameGroup& group, const RenderOptions& opt) {
  check_frame(scene, group.extent);
  const auto bytes = group_bytes(group.format, group.extent);
  if (!bytes || group.payload.size() != *bytes)
    throw std::invalid_argument("render_frame: a " + std::string(to_string(group.format)) + " group of extent " +
                                group.extent.to_string() + " needs " +
                                (bytes ? std::to_string(*bytes) : std::string("too many")) + " bytes, got " +
                                std::to_string(group.payload.size()));
  if (group.channel >= format_info(group.format).steps_per_group)
    throw std::invalid_argument("render_frame: channel " + std::to_string(group.channel) + " of a " +
                                std::string(to_string(group.format)) + " group");
  check_renders(opt.model, scene.width, scene.height);
  check_loop(opt.loop);
  if (is_astc(group.format)) {  // decoded whole: the empty-space bricks and block rows below are BC1/BC2's
    const auto t0 = Clock::now();
    const FrameVolume volume = frame_volume_group(group.format, group.extent, group.payload, group.channel,
                                                  opt.model.decode_for(group.format));
    if (opt.timings) opt.timings->decode_ms = ms_since(t0);
    if (opt.stats) {
      opt.stats->blocks = opt.stats->blocks_decoded = uint64_t(blocks_x(group.format, group.extent)) *
                                                      blocks_y(group.format, group.extent) *
                                                      blocks_z(group.format, group.extent);
    }
    return render_frame(scene, volume, opt);
  }
  std::optional<EmptySpace> empty;
  if (skips_empty(opt)) {
    const auto t0 = Clock::now();
    empty.emplace(scene, group, opt.model.decode);
    if (opt.timings) opt.timings->empty_space_ms = ms_since(t0);
  }
  if (group.format == Format::Raw)  // sampled in place
    return render_texels(scene, FrameTexels{Format::Raw, group.extent, group.extent, 1, group.payload.data()},
                         empty ? &*empty : nullptr, opt);

  const auto t0 = Clock::now();
  const Format f = group.format;
  FrameTexels view{f, group.extent, padded_extent(f, group.extent), f == Format::EPVTC ? 2u : 1u, nullptr};
  const TexelBuffer texels(view.texture.voxels() * view.channels);  // only the blocks read are written
  view.data = texels.data();
  const uint32_t bx = blocks_x(f, group.extent);
  const uint64_t rows = uint64_t(blocks_y(f, group.extent)) * group.extent.z;
  uint64_t decoded = rows * bx;
  if (!empty || !empty->any()) {
    decode_group_channel(f, group.extent, group.payload, opt.model.decode, group.channel,
                         std::span<uint8_t>(texels.data(), view.texture.voxels() * view.channels));
  } else {
    const std::vector<uint8_t> read = empty->blocks_read();
    const DecodeKernel k = resolve_kernel(DecodeKernel::Best);
    std::atomic<uint64_t> count{0};
    tbb::parallel_for(tbb::blocked_range<uint64_t>(0, rows, 16), [&](const tbb::blocked_range<uint64_t>& r) {
      uint64_t n = 0;
      for (uint64_t row = r.begin(); row < r.end(); ++row) {
        const uint8_t* need = &read[row * bx];
        for (uint32_t i = 0; i < bx;) {  // each run of blocks to read in one call
          if (!need[i]) {
            ++i;
            continue;
          }
          uint32_t end = i + 1;
          while (end < bx && need[end]) ++end;
          decode_channel_blocks(k, f, group.extent, group.payload.data(), opt.model.decode, group.channel,
                                texels.data(), row, i, end);
          n += end - i;
          i = end;
        }
      }
      count += n;
    });
    decoded = count;
  }
  if (opt.stats) {
    opt.stats->blocks_decoded = decoded;
    opt.stats->blocks = rows * bx;
  }
  if (opt.timings) opt.timings->decode_ms = ms_since(t0);
  return render_texels(scene, view, empty ? &*empty : nullptr, opt);
}

}  // namespace pvtc::reference
