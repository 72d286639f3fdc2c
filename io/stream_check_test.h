// A streaming reader checked against the whole read of the same input (io/step_reader.h): the same floats
// voxel for voxel, whatever the chunk size, the same count of the file's own fill values, and the same
// 8-bit codes from the stream as from the whole-file path.
#pragma once

#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <vector>

#include "io/animation_stream.h"
#include "io/load.h"
#include "io/step_reader.h"

namespace pvtc::io::test {

// Step t of `r` read in chunks of `chunk` voxels, front to back.
inline std::vector<float> read_in_chunks(StepReader& r, uint32_t t, uint64_t chunk, uint64_t& file_fill) {
  std::vector<float> v(r.layout().extent.voxels());
  for (uint64_t first = 0; first < v.size(); first += chunk)
    file_fill += r.read(t, first, std::span<float>(v.data() + first, std::min<uint64_t>(chunk, v.size() - first)));
  return v;
}

// Bit for bit, so that NaN equals NaN and -0 differs from 0.
inline bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<uint32_t>(a[i]) != std::bit_cast<uint32_t>(b[i])) return false;
  return true;
}

// `path` streams (open_step_reader) and gives, in every chunk size, what load_float gives with the fill
// voxels left as they are found (the stream's NaN become load_float's fill value), and the stream's codes
// are the whole path's.
inline void check_streams_as_whole(const std::filesystem::path& path, const LoadOptions& opt,
                                   std::vector<uint64_t> chunks) {
  LoadReport report;
  const FloatAnimation whole = load_float(path, opt, &report);
  std::unique_ptr<StepReader> r = open_step_reader(path, opt);
  REQUIRE(r->streams());
  const StepLayout& l = r->layout();
  REQUIRE(l.extent == whole.extent);
  CHECK(l.spacing == whole.spacing);
  CHECK(l.source_type == whole.source_type);
  REQUIRE(l.steps == whole.step_count());
  chunks.push_back(l.extent.voxels());
  for (uint64_t chunk : chunks) {
    INFO(path.filename() << " in chunks of " << chunk << " voxels");
    uint64_t file_fill = 0;
    for (uint32_t t = 0; t < l.steps; ++t) {
      std::vector<float> s = read_in_chunks(*r, t, chunk, file_fill);
      for (float& v : s)
        if (!std::isfinite(v)) v = float(report.fill.fill_value);
      CHECK(same_bits(s, whole.steps[t]));
    }
    CHECK(file_fill == report.fill.count.file_fill);
  }
  // The codes: the stream's against the whole floats quantised over the valid voxels' range (SPEC §1).
  AnimationStream stream = AnimationStream::open(path, opt);
  CHECK(stream.streams());
  const ValueRange range{report.fill.valid_min, report.fill.valid_max, whole.source_type};
  for (uint32_t t = 0; t < l.steps; ++t) {
    std::vector<uint8_t> expected;
    for (float v : whole.steps[t]) expected.push_back(quantize_value(v, range));
    if (stream.range_source() == RangeSource::Codes)
      for (size_t i = 0; i < expected.size(); ++i) expected[i] = uint8_t(whole.steps[t][i]);
    CHECK(stream.step(t) == expected);
  }
}

}  // namespace pvtc::io::test
