#include "conform/attribution.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "reference/sample_fetch.h"
#include "reference/slice_geometry.h"
#include "reference/trace.h"

namespace pvtc::conform {
namespace {

using reference::Stage;

uint32_t bits_of(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

std::string hex_float(uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, 4);
  char buf[48];
  if (bits == reference::kNoFragment) return "no fragment";
  std::snprintf(buf, sizeof buf, "%.9g (0x%08x)", double(f), bits);
  return buf;
}

// A raw sample's taps for a finding: "taps x 31-32, y 4-5, z 6-7 under driver model M".
std::string taps_text(const reference::TraceSample& s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "taps x %d-%d, y %d-%d, z %d-%d", s.taps[0][0], s.taps[1][0], s.taps[0][1],
                s.taps[2][1], s.taps[0][2], s.taps[4][2]);
  std::string t = buf;
  if (s.defect) t += "; the model's defect moves taps";
  return t;
}

std::string layer_text(uint32_t bits) {
  if (bits == reference::kNoFragment) return "no fragment";
  return "i0 " + std::to_string(bits & 2047) + ", i1 " + std::to_string((bits >> 11) & 2047) + ", w " +
         std::to_string(bits >> 22);
}

}  // namespace

std::optional<Finding> check_upload(Format format, Extent3 extent, uint32_t group, std::span<const uint8_t> payload,
                                    std::span<const uint8_t> held) {
  if (held.empty()) return std::nullopt;
  Finding f;
  f.stage = Stage::Decode;
  if (held.size() != payload.size()) {
    f.detail = "the driver holds " + std::to_string(held.size()) + " bytes of a " + std::to_string(payload.size()) +
               "-byte group";
    return f;
  }
  if (format == Format::Raw) {
    for (size_t i = 0; i < payload.size(); ++i)
      if (payload[i] != held[i]) {
        f.detail = "group " + std::to_string(group) + ": voxel " + std::to_string(i) + " is " +
                   std::to_string(held[i]) + " on the driver, " + std::to_string(payload[i]) + " in the file";
        return f;
      }
    return std::nullopt;
  }
  const Extent3 blocks{blocks_x(format, extent), blocks_y(format, extent), blocks_z(format, extent)};
  const size_t bb = format_info(format).block_bytes;
  uint64_t differing = 0;
  for (uint32_t z = 0; z < blocks.z; ++z)
    for (uint32_t by = 0; by < blocks.y; ++by)
      for (uint32_t bx = 0; bx < blocks.x; ++bx) {
        const uint64_t at = block_offset(format, extent, bx, by, z);
        if (std::memcmp(payload.data() + at, held.data() + at, bb) == 0) continue;
        if (differing++ == 0) f.block = BlockRef{group, bx, by, z};
      }
  if (differing == 0) return std::nullopt;
  const BlockRef& b = *f.block;
  f.detail = "the driver holds " + std::to_string(differing) + " block(s) of group " + std::to_string(group) +
             " otherwise than the file; the first: block " + std::to_string(b.bx) + "," + std::to_string(b.by) + "," +
             std::to_string(b.z) + " (pvtc block FILE --group " + std::to_string(group) + " --block " +
             std::to_string(b.bx) + "," + std::to_string(b.by) + "," + std::to_string(b.z) + ")";
  return f;
}

namespace {

// What differs in one slice's readout, and in which stage; nullopt: nothing (so far).
struct SliceDifference {
  Stage stage;
  std::string what;
};
using MaybeDifference = std::optional<SliceDifference>;

// The shader's own arithmetic before the texture unit, the same under every model: the volume coordinate,
// the inside test, the texture coordinate and (arrays) the layers. `inside`: the reference's inside test.
MaybeDifference coordinates_differ(const reference::SliceReadout& r, const reference::Vec3f& v,
                                   const reference::SampleFetch& fetch, Format format, bool& inside) {
  static const char* axis[] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a)
    if (r.bits[reference::kReadVx + a] != bits_of(v[a]))
      return SliceDifference{Stage::Coordinates, std::string("volume coordinate v.") + axis[a] + " is " +
                                                     hex_float(r.bits[reference::kReadVx + a]) + ", the reference's " +
                                                     hex_float(bits_of(v[a]))};
  inside = reference::inside_volume(v);
  if (inside != r.inside())
    return SliceDifference{Stage::Coordinates, std::string("the sample is ") + (r.inside() ? "inside" : "outside") +
                                                   " the volume on the driver, " + (inside ? "inside" : "outside") +
                                                   " in the reference"};
  if (!inside) return std::nullopt;
  const bool array = format != Format::Raw;
  const std::array<float, 3> tc = fetch.texture_coordinate(format, v);
  static const char* tc_name[] = {array ? "st.x" : "v.x", array ? "st.y" : "v.y", array ? "zs" : "v.z"};
  for (int a = 0; a < 3; ++a)
    if (r.bits[reference::kReadTx + a] != bits_of(tc[a]))
      return SliceDifference{Stage::Coordinates, std::string("texture coordinate ") + tc_name[a] + " is " +
                                                     hex_float(r.bits[reference::kReadTx + a]) + ", the reference's " +
                                                     hex_float(bits_of(tc[a]))};
  if (array) {
    const reference::SampleTaps taps = fetch.taps(format, v);
    const uint32_t want = uint32_t(taps.z.i0) | uint32_t(taps.z.i1) << 11 | uint32_t(taps.z.w) << 22;
    if (r.bits[reference::kReadLayer] != want)
      return SliceDifference{Stage::Layer, "layers " + layer_text(r.bits[reference::kReadLayer]) +
                                               ", the reference's " + layer_text(want)};
  }
  return std::nullopt;
}

// The values after the texture unit against the model's trace of the same sample: the filtered layers and
// their interpolation (arrays), the transfer-function coordinate and colour.
MaybeDifference values_differ(const reference::SliceReadout& r, const reference::TraceSample& s,
                              const reference::Scene& scene, Format format) {
  const bool array = format != Format::Raw;
  const Stage value_stage = format == Format::EPVTC ? Stage::Ccc : array ? Stage::Layer : Stage::Filter;
  if (array) {
    const std::array<uint8_t, 4>& l = s.filtered;
    const uint32_t want = uint32_t(l[0]) | uint32_t(l[1]) << 8 | uint32_t(l[2]) << 16 | uint32_t(l[3]) << 24;
    const uint32_t got = r.bits[reference::kReadFiltered];
    if (got != want) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "filtered layers (channel %u, %u; alpha %u, %u), the reference's (%u, %u; %u, %u)",
                    got & 255, (got >> 8) & 255, (got >> 16) & 255, got >> 24, l[0], l[1], l[2], l[3]);
      return SliceDifference{Stage::Filter, buf};
    }
    if (scene.layers == reference::LayerInterpolation::Fixed8 && r.bits[reference::kReadInterpolated] != s.interpolated)
      return SliceDifference{Stage::Layer, "layer interpolation " +
                                               std::to_string(r.bits[reference::kReadInterpolated]) +
                                               ", the reference's " + std::to_string(s.interpolated)};
  }
  if (r.bits[reference::kReadValue] != bits_of(s.value)) {
    std::string what = "transfer-function coordinate " + hex_float(r.bits[reference::kReadValue]) +
                       ", the reference's " + hex_float(bits_of(s.value));
    if (!array) what += " (" + taps_text(s) + ")";
    return SliceDifference{value_stage, what};
  }
  if (r.tf != s.tf) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "transfer-function colour (%d, %d, %d, %d), the reference's (%d, %d, %d, %d)",
                  r.tf[0], r.tf[1], r.tf[2], r.tf[3], s.tf[0], s.tf[1], s.tf[2], s.tf[3]);
    return SliceDifference{Stage::Transfer, buf};
  }
  return std::nullopt;
}

}  // namespace

std::optional<Finding> check_readout(const reference::Scene& scene, const reference::FrameVolume& volume,
                                     const reference::DriverModel& model, Format format,
                                     const std::vector<reference::SliceReadout>& readout, uint32_t px, uint32_t py) {
  if (readout.empty()) return std::nullopt;
  const reference::SliceGeometry geo = reference::slice_geometry(scene);
  const reference::SampleFetch fetch(scene, volume);  // the coordinates and layers: the shader's, any model
  // The values after the texture unit under the model's own filter and blend (defects included).
  const reference::PixelTrace trace = reference::trace_pixel(scene, volume, px, py, {}, model);
  auto finding = [&](Stage s, uint32_t slice, const std::string& what) {
    Finding f;
    f.stage = s;
    f.detail = "pixel (" + std::to_string(px) + ", " + std::to_string(py) + "), slice " + std::to_string(slice) +
               " of " + std::to_string(readout.size()) + ": " + what;
    return f;
  };
  if (readout.size() != geo.slices.size())
    return finding(
        Stage::Composite, 0,
        std::to_string(readout.size()) + " slices read out, the scene has " + std::to_string(geo.slices.size()));
  size_t next_sample = 0;
  for (uint32_t k = 0; k < readout.size(); ++k) {
    const reference::SliceReadout& r = readout[k];
    if (!r.drawn()) return finding(Stage::Composite, k, "the slice ran no fragment");
    bool inside = false;
    const reference::Vec3f v = reference::volume_coordinate(geo.slices[k], geo.du, geo.dv, px, py);
    if (const MaybeDifference d = coordinates_differ(r, v, fetch, format, inside)) return finding(d->stage, k, d->what);
    if (!inside) continue;
    // The trace lists the inside samples back to front: this slice's is the next one.
    while (next_sample < trace.samples.size() && trace.samples[next_sample].slice < k) ++next_sample;
    if (next_sample >= trace.samples.size() || trace.samples[next_sample].slice != k) continue;
    if (const MaybeDifference d = values_differ(r, trace.samples[next_sample], scene, format))
      return finding(d->stage, k, d->what);
  }
  return std::nullopt;
}

}  // namespace pvtc::conform
