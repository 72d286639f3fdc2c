// What a play run measured (SPEC §10): per frame the stages' times, and the summary: mean, median and
// worst fps, the mean time per stage, and the pipeline efficiency.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pvtc::player {

struct FrameTiming {
  uint64_t frame = 0;
  uint32_t step = 0, group = 0, channel = 0;
  bool uploaded = false;     // the group changed: a load was consumed and uploaded
  double read_ms = 0;        // loading the group that was uploaded (0 when none): pread + checksum
  double decompress_ms = 0;  // LZO safe decoder (0 for uncompressed files)
  double wait_ms = 0;        // the GL thread waiting for a loaded group (threaded), or the load (serial)
  double upload_ms = 0;      // RAM → PBO → texture, to glFinish
  double render_ms = 0;      // the slices, to glFinish
  double wall_ms = 0;        // the whole frame on the GL thread
};

struct StageSummary {
  double load_ms = 0;  // (read + decompress) per frame, spread over the loader threads in parallel
  double upload_ms = 0, render_ms = 0, wait_ms = 0, frame_ms = 0;  // per frame, means
  double mean_fps = 0;                                             // frames / total wall time
  double median_fps = 0;                                           // 1000 / median frame time
  double worst_fps = 0;                                            // 1000 / longest frame time
  // The slowest stage's time per frame over the frame time: 1 when the pipeline hides every other stage
  // behind the slowest one, the slowest stage's share of the sum when the stages run one after another.
  double efficiency = 0;
  std::string slowest;  // "load", "upload" or "render"
};

struct PlayStats {
  std::string file, format, stage1, pipeline, renderer, cache, io;
  std::string extent;
  uint32_t steps = 0, groups = 0, loaders = 0, ring_slots = 0;
  uint32_t width = 0, height = 0, slices = 0;
  bool rendered = true;                                          // false: the data path alone (--no-render)
  double cache_resident_before = -1, cache_resident_after = -1;  // fractions; -1 when not measured
  uint64_t frames = 0, uploads = 0;
  uint64_t group_bytes = 0, stored_bytes = 0;  // decoded and stored bytes of all uploads
  uint64_t peak_staging_bytes = 0;             // decoded + stored group bytes held at once, all threads
  uint32_t ring_high_water = 0;                // most ring slots occupied at once
  double prepare_ms = 0;                       // before the first frame: staging buffers made and faulted in
  double total_ms = 0;                         // from the first frame's start to the last frame's end
  double read_ms = 0, decompress_ms = 0;       // sums over the uploads
  // --on-error skip: the groups that could not be played (each once per time it was needed) and the frames
  // not rendered for that; staging bytes still counted after the play (0 unless memory leaked in the ring).
  uint64_t skipped_groups = 0, skipped_frames = 0;
  uint64_t staging_bytes_left = 0;
  std::vector<FrameTiming> per_frame;

  StageSummary summary() const;
  std::string to_json() const;  // everything, per frame included
  std::string to_text() const;  // a few lines for the terminal
};

}  // namespace pvtc::player
