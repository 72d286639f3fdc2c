#include "player/play_stats.h"

#include <algorithm>
#include <cstdio>

#include <nlohmann/json.hpp>

namespace pvtc::player {

StageSummary PlayStats::summary() const {
  StageSummary s;
  if (per_frame.empty()) return s;
  const double n = double(per_frame.size());
  std::vector<double> walls;
  for (const auto& f : per_frame) {
    s.upload_ms += f.upload_ms / n;
    s.render_ms += f.render_ms / n;
    s.wait_ms += f.wait_ms / n;
    s.frame_ms += f.wall_ms / n;
    walls.push_back(f.wall_ms);
  }
  s.load_ms = (read_ms + decompress_ms) / n / std::max<uint32_t>(1, loaders);
  std::sort(walls.begin(), walls.end());
  const double median =
      walls.size() % 2 ? walls[walls.size() / 2] : (walls[walls.size() / 2 - 1] + walls[walls.size() / 2]) / 2;
  s.mean_fps = total_ms > 0 ? 1000.0 * n / total_ms : 0;
  s.median_fps = median > 0 ? 1000.0 / median : 0;
  s.worst_fps = walls.back() > 0 ? 1000.0 / walls.back() : 0;
  s.slowest = "load";
  double slowest = s.load_ms;
  if (s.upload_ms > slowest) slowest = s.upload_ms, s.slowest = "upload";
  if (s.render_ms > slowest) slowest = s.render_ms, s.slowest = "render";
  const double frame = total_ms / n;
  s.efficiency = frame > 0 ? slowest / frame : 0;
  return s;
}

std::string PlayStats::to_json() const {
  const StageSummary s = summary();
  nlohmann::ordered_json j;
  j["file"] = file;
  j["format"] = format;
  j["stage1"] = stage1;
  j["extent"] = extent;
  j["steps"] = steps;
  j["groups"] = groups;
  j["pipeline"] = pipeline;
  j["loaders"] = loaders;
  j["ring_slots"] = ring_slots;
  j["renderer"] = renderer;
  j["rendered"] = rendered;
  j["viewport"] = {width, height};
  j["slices"] = slices;
  j["cache"] = {{"mode", cache}, {"resident_before", cache_resident_before}, {"resident_after", cache_resident_after}};
  j["io"] = io;
  j["frames"] = frames;
  j["uploads"] = uploads;
  j["group_bytes"] = group_bytes;
  j["stored_bytes"] = stored_bytes;
  j["peak_staging_bytes"] = peak_staging_bytes;
  j["ring_high_water"] = ring_high_water;
  j["skipped_groups"] = skipped_groups;
  j["skipped_frames"] = skipped_frames;
  j["staging_bytes_left"] = staging_bytes_left;
  j["prepare_ms"] = prepare_ms;
  j["total_ms"] = total_ms;
  const double u = uploads ? double(uploads) : 1.0;
  if (rendered) {
    j["fps"] = {{"mean", s.mean_fps}, {"median", s.median_fps}, {"worst", s.worst_fps}};
  } else {
    // The data path alone: a frame without an upload takes microseconds, so a median or worst "fps" says
    // nothing; steps and uploads per second do.
    j["data_path"] = {{"steps_per_s", s.mean_fps},
                      {"uploads_per_s", total_ms > 0 ? 1000.0 * double(uploads) / total_ms : 0.0}};
  }
  j["per_upload_ms"] = {
      {"read", read_ms / u}, {"decompress", decompress_ms / u}, {"upload", s.upload_ms * double(per_frame.size()) / u}};
  j["per_frame_ms"] = {{"load", s.load_ms}, {"wait", s.wait_ms}, {"upload", s.upload_ms}, {"frame", s.frame_ms}};
  if (rendered) j["per_frame_ms"]["render"] = s.render_ms;
  j["slowest_stage"] = s.slowest;
  j["pipeline_efficiency"] = s.efficiency;
  auto& frames_j = j["per_frame"] = nlohmann::ordered_json::array();
  for (const auto& f : per_frame)
    frames_j.push_back({{"frame", f.frame},
                        {"step", f.step},
                        {"group", f.group},
                        {"channel", f.channel},
                        {"uploaded", f.uploaded},
                        {"read_ms", f.read_ms},
                        {"decompress_ms", f.decompress_ms},
                        {"wait_ms", f.wait_ms},
                        {"upload_ms", f.upload_ms},
                        {"render_ms", f.render_ms},
                        {"wall_ms", f.wall_ms}});
  return j.dump(2) + "\n";
}

std::string PlayStats::to_text() const {
  const StageSummary s = summary();
  char buf[1024];
  std::snprintf(buf, sizeof buf, "%s: %s %s, %s x %u steps, %s pipeline, cache %s, %s reads, %s\n", file.c_str(),
                format.c_str(), stage1.c_str(), extent.c_str(), steps, pipeline.c_str(), cache.c_str(), io.c_str(),
                rendered ? renderer.c_str() : "not rendered");
  std::string out = buf;
  const double u = uploads ? double(uploads) : 1.0;
  if (rendered) {
    std::snprintf(buf, sizeof buf,
                  "  %llu frames (%llu uploads) in %.1f ms: fps mean %.2f, median %.2f, worst %.2f\n"
                  "  per frame: load %.2f ms, wait %.2f ms, upload %.2f ms, render %.2f ms, frame %.2f ms\n"
                  "  per upload: read %.2f ms, decompress %.2f ms; slowest stage %s, pipeline efficiency %.2f\n",
                  (unsigned long long)frames, (unsigned long long)uploads, total_ms, s.mean_fps, s.median_fps,
                  s.worst_fps, s.load_ms, s.wait_ms, s.upload_ms, s.render_ms, s.frame_ms, read_ms / u,
                  decompress_ms / u, s.slowest.c_str(), s.efficiency);
  } else {
    // No frame is drawn: most frames reuse the group in place and take microseconds, so no fps median or
    // worst and no render time; what the run measures is the data path per step and per upload.
    const double upload_each = s.upload_ms * double(per_frame.size()) / u;
    std::snprintf(buf, sizeof buf,
                  "  %llu frames (%llu uploads) in %.1f ms, none rendered: %.1f steps/s, %.1f uploads/s\n"
                  "  per upload: read %.2f ms, decompress %.2f ms, upload %.2f ms; per step: wait %.2f ms, %.2f ms\n"
                  "  slowest stage %s, pipeline efficiency %.2f\n",
                  (unsigned long long)frames, (unsigned long long)uploads, total_ms, s.mean_fps,
                  total_ms > 0 ? 1000.0 * double(uploads) / total_ms : 0.0, read_ms / u, decompress_ms / u, upload_each,
                  s.wait_ms, s.frame_ms, s.slowest.c_str(), s.efficiency);
  }
  out += buf;
  std::snprintf(buf, sizeof buf, "  peak staging %.1f MiB (ring high water %u of %u slots), prepared in %.1f ms\n",
                double(peak_staging_bytes) / (1024.0 * 1024.0), ring_high_water, ring_slots, prepare_ms);
  out += buf;
  if (skipped_groups) {
    std::snprintf(buf, sizeof buf, "  skipped %llu damaged group loads (%llu frames not rendered)\n",
                  (unsigned long long)skipped_groups, (unsigned long long)skipped_frames);
    out += buf;
  }
  if (cache == "cold") {
    std::snprintf(buf, sizeof buf, "  cache drop: %.1f %% of the file resident before, %.1f %% after (%s)\n",
                  100 * cache_resident_before, 100 * cache_resident_after,
                  cache_resident_after <= 0.01 ? "honoured" : "NOT fully honoured");
    out += buf;
  }
  return out;
}

}  // namespace pvtc::player
