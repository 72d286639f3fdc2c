#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "player/play_stats.h"

using namespace pvtc::player;

namespace {
// Three steps of a PVTC group: one frame uploads (2 ms), the other two reuse it and take microseconds.
PlayStats three_frames(bool rendered) {
  PlayStats s;
  s.file = "f.pvtc", s.format = "pvtc", s.rendered = rendered, s.loaders = 1;
  // Rendered: each frame also draws for 3 ms (wall 5, 3.1, 3.1 ms).
  const double render = rendered ? 3.0 : 0.0, other = rendered ? 3.1 : 0.002;
  s.frames = 3, s.uploads = 1, s.total_ms = 2.0 + render + 2 * other, s.read_ms = 1.0;
  s.per_frame = {{0, 0, 0, 0, true, 1.0, 0, 0.5, 1.5, render, 2.0 + render},
                 {1, 1, 0, 1, false, 0, 0, 0, 0, render, other},
                 {2, 2, 0, 2, false, 0, 0, 0, 0, render, other}};
  return s;
}
}  // namespace

TEST_CASE("play statistics of the data path alone leave out fps median, worst and render times", "[player][stats]") {
  const PlayStats s = three_frames(false);
  const std::string text = s.to_text();
  INFO(text);
  CHECK(text.find("median") == std::string::npos);
  CHECK(text.find("worst") == std::string::npos);
  CHECK(text.find("render ") == std::string::npos);
  CHECK(text.find("3 frames (1 uploads)") != std::string::npos);
  CHECK(text.find("none rendered") != std::string::npos);
  const auto j = nlohmann::json::parse(s.to_json());
  CHECK(!j.contains("fps"));
  CHECK(!j["per_frame_ms"].contains("render"));
  CHECK(j["data_path"]["uploads_per_s"].get<double>() == Approx(1000.0 / 2.004));
  CHECK(j["per_upload_ms"]["upload"].get<double>() == Approx(1.5));
}

TEST_CASE("play statistics of rendered frames keep the fps figures", "[player][stats]") {
  const PlayStats s = three_frames(true);
  const std::string text = s.to_text();
  INFO(text);
  CHECK(text.find("median") != std::string::npos);
  CHECK(text.find("render 3.00 ms") != std::string::npos);
  const auto j = nlohmann::json::parse(s.to_json());
  CHECK(j["fps"]["median"].get<double>() == Approx(1000.0 / 3.1));
  CHECK(j["per_frame_ms"]["render"].get<double>() == Approx(3.0));
}
