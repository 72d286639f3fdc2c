// The Embree module's ray queries (reference/embree_module.h): EmbreeSliceRanges' box scene and rays.
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include <embree3/rtcore.h>

#include "reference/embree_module.h"

namespace pvtc::reference {

namespace {

struct EmbreeRanges {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::array<double, 3> base, dk, du, dv;
  uint32_t slices = 0;

  ~EmbreeRanges() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  // The first hit of the ray org + t·dir, t in [0, tfar]; +inf if none.
  float first_hit(const std::array<double, 3>& org, const std::array<double, 3>& dir, float tfar) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    rh.ray.org_x = float(org[0]);
    rh.ray.org_y = float(org[1]);
    rh.ray.org_z = float(org[2]);
    rh.ray.dir_x = float(dir[0]);
    rh.ray.dir_y = float(dir[1]);
    rh.ray.dir_z = float(dir[2]);
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = tfar;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &ctx, &rh);
    return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? std::numeric_limits<float>::infinity() : rh.ray.tfar;
  }
};

}  // namespace

void* create_embree_ranges(const SliceGeometry& g) {
  auto ranges = std::make_unique<EmbreeRanges>();
  EmbreeRanges& m = *ranges;
  m.slices = uint32_t(g.slices.size());
  m.dk = slice_step(g);
  for (int a = 0; a < 3; ++a) {
    m.base[a] = g.slices.front().base[a];
    m.du[a] = g.du[a];
    m.dv[a] = g.dv[a];
  }
  m.device = rtcNewDevice("threads=1");
  if (!m.device)
    throw std::runtime_error("Embree: rtcNewDevice failed (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  m.scene = rtcNewScene(m.device);
  RTCGeometry box = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  // The box [−e, 1 + e]³: e is far above Embree's fp32 error at these magnitudes.
  constexpr float e = 1e-4f;
  auto* vtx = static_cast<float*>(
      rtcSetNewGeometryBuffer(box, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 8));
  for (int i = 0; i < 8; ++i) {
    vtx[3 * i + 0] = (i & 1) ? 1 + e : -e;
    vtx[3 * i + 1] = (i & 2) ? 1 + e : -e;
    vtx[3 * i + 2] = (i & 4) ? 1 + e : -e;
  }
  static const unsigned kFaces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                         {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  auto* idx = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(box, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 12));
  for (int f = 0; f < 12; ++f)
    for (int c = 0; c < 3; ++c) idx[3 * f + c] = kFaces[f][c];
  rtcCommitGeometry(box);
  rtcAttachGeometry(m.scene, box);
  rtcReleaseGeometry(box);
  rtcSetSceneFlags(m.scene, RTC_SCENE_FLAG_ROBUST);
  rtcCommitScene(m.scene);
  return ranges.release();
}

void destroy_embree_ranges(void* ranges) { delete static_cast<EmbreeRanges*>(ranges); }

SliceRange embree_range(const void* ranges, uint32_t px, uint32_t py) {
  const EmbreeRanges& m = *static_cast<const EmbreeRanges*>(ranges);
  const double fx = px + 0.5, fy = py + 0.5;
  const double n = m.slices;
  // Slices 0 and n − 1 lie half a slice inside the bounding sphere; `lead` slices further out the ray is
  // outside it, and so outside the widened box, for any slice count.
  const double lead = 1 + 0.1 * n;
  std::array<double, 3> c, start, end, back;
  for (int a = 0; a < 3; ++a) {
    c[a] = m.base[a] + fx * m.du[a] + fy * m.dv[a];
    start[a] = c[a] - lead * m.dk[a];          // in front of the first slice, outside the bounding sphere
    end[a] = c[a] + (n - 1 + lead) * m.dk[a];  // behind the last
    back[a] = -m.dk[a];
  }
  if (m.slices == 1) {  // no direction: the one sample is inside the widened box or not
    for (int a = 0; a < 3; ++a)
      if (c[a] < -1e-4 || c[a] > 1 + 1e-4) return {0, 0};
    return {0, 1};
  }
  const float tf = float(n + 2 * lead);
  const float t_in = m.first_hit(start, m.dk, tf);
  if (!std::isfinite(t_in)) return {0, 0};
  const float t_out = m.first_hit(end, back, tf);
  if (!std::isfinite(t_out)) return {0, 0};
  const double k_in = double(t_in) - lead, k_out = n - 1 + lead - double(t_out);
  const double first = std::max(0.0, std::floor(k_in) - 2), last = std::min(n, std::ceil(k_out) + 3);
  if (first >= last) return {0, 0};
  return {uint32_t(first), uint32_t(last)};
}

}  // namespace pvtc::reference
