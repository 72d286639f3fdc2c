// Driver defects: where a driver departs from its row's stage models (driver_model.h) in a way that is its
// own bug, not another rounding rule. Each defect is one row of kDriverDefects (an id, its stage, the
// driver and version it was measured on, what goes wrong, the evidence, the cause in the driver's source)
// and a model of the wrong arithmetic beside the stage models (softpipe_tile_cache.h for the one known
// today). A driver-model row lists its defects; the reference draws the row with them by default, so it
// predicts what the driver draws, and without them for what the driver should have drawn
// (docs/driver-models.md, "Defects").
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include "codec/format.h"
#include "reference/stage.h"

namespace pvtc::reference {

enum class DefectId : uint8_t {
  SoftpipeStaleTile3d = 0,  // softpipe's 3D linear filter reads through a tile pointer its own fetch evicted
};
inline constexpr uint32_t kDefectCount = 1;

struct DriverDefect {
  DefectId id;
  std::string_view name;         // as in reports, expectation files and --without-defects
  Stage stage;                   // the stage it corrupts
  std::string_view probe;        // the probe (gpu/probe.h) that measures it
  std::string_view driver;       // the driver-model row it belongs to
  std::string_view measured_on;  // driver version, machine and date of the evidence
  std::string_view summary;      // one sentence: which samples go wrong
  std::string_view model;        // what the model computes instead, and where it lives
  std::string_view cause;        // file and function of the driver's source
  std::string_view evidence;     // the measurements that pin it (docs/driver-models.md has them in full)
  bool raw_frames;               // reaches frames of raw volumes (R8 GL_TEXTURE_3D)
  bool array_frames;             // reaches frames of PVTC / E-PVTC volumes (2D arrays)
};

inline constexpr DriverDefect kDriverDefects[kDefectCount] = {
    {DefectId::SoftpipeStaleTile3d, "softpipe-3d-stale-tile", Stage::Filter, "trilinear", "softpipe",
     "Mesa 22.3.6 (Debian 12), x86-64, 2026-12-23",
     "GL_LINEAR on a GL_TEXTURE_3D reads two of its eight taps from the wrong texel where the x taps straddle a "
     "32-texel tile edge (x0 = 32t + 31) and the z taps are consecutive slices (z1 = z0 + 1): the taps "
     "(x1, y0, z0) and (x1, y1, z0) read texel (x1 - 32, y, z1)",
     "the eight taps run through softpipe's 16-entry direct-mapped texture tile cache in its fetch order; each tap "
     "reads the tile its entry holds after the last fetch (reference/softpipe_tile_cache.h)",
     "src/gallium/drivers/softpipe/sp_tex_sample.c img_filter_3d_linear keeps the pointers get_texel_3d returns "
     "into cached tiles; sp_tex_tile_cache.c tex_cache_pos maps tile (x, y, z) to entry (x + 9y + z) mod 16, so "
     "tile (t + 1, y, z0) and tile (t, y, z1 = z0 + 1) share an entry and fetching the z1 taps evicts the tile "
     "the z0 x1 pointers still point into",
     "pvtc probe --driver softpipe: the float32 model alone mismatches only such samples, on every R8 3D shape "
     "wider than 32 texels; the model with the defect matches every sample of every shape; the same coordinates "
     "in another fragment order give the same values",
     true, false},
};

constexpr bool defects_in_enum_order() {
  for (uint32_t i = 0; i < kDefectCount; ++i)
    if (uint32_t(kDriverDefects[i].id) != i) return false;
  return true;
}
static_assert(defects_in_enum_order(), "kDriverDefects rows must be in DefectId order");

constexpr const DriverDefect& driver_defect(DefectId id) { return kDriverDefects[uint32_t(id)]; }
// nullptr for an unknown name.
const DriverDefect* find_defect(std::string_view name);

class DefectSet;
// Every defect of the table.
DefectSet all_defects();

// A set of defects, as a driver-model row or an identification holds them.
class DefectSet {
 public:
  constexpr DefectSet() = default;
  constexpr DefectSet(std::initializer_list<DefectId> ids) {
    for (DefectId d : ids) bits_ |= 1u << uint32_t(d);
  }
  constexpr bool has(DefectId d) const { return bits_ & (1u << uint32_t(d)); }
  constexpr bool empty() const { return bits_ == 0; }
  constexpr void add(DefectId d) { bits_ |= 1u << uint32_t(d); }
  constexpr void remove(DefectId d) { bits_ &= ~(1u << uint32_t(d)); }
  constexpr bool contains(DefectSet o) const { return (bits_ & o.bits_) == o.bits_; }
  constexpr DefectSet minus(DefectSet o) const { return DefectSet(bits_ & ~o.bits_); }
  constexpr bool operator==(const DefectSet&) const = default;
  // The defects of the set that reach frames of `f`, and those that probe `probe` (gpu/probe.h) measures.
  DefectSet reaching(Format f) const;
  DefectSet measured_by(std::string_view probe) const;
  bool reaches(Format f) const { return !reaching(f).empty(); }
  // The defects' names, comma separated ("" when empty).
  std::string names() const;

  template <typename F>
  void for_each(F&& f) const {
    for (uint32_t i = 0; i < kDefectCount; ++i)
      if (bits_ & (1u << i)) f(kDriverDefects[i]);
  }

 private:
  constexpr explicit DefectSet(uint32_t bits) : bits_(bits) {}
  uint32_t bits_ = 0;
};

}  // namespace pvtc::reference
