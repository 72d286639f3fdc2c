#include "conform/golden.h"

#include <utility>

#include <nlohmann/json.hpp>

#include "compare/image_io.h"
#include "compare/metrics.h"
#include "conform/runner.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/text_file.h"

namespace pvtc::conform {
namespace {

void write_text(const std::filesystem::path& p, const std::string& s) {
  write_file_atomic(p, {reinterpret_cast<const uint8_t*>(s.data()), s.size()});
}

}  // namespace

size_t generate_golden(const std::filesystem::path& suite_file, const std::filesystem::path& dir,
                       const std::string& filter, const Progress& progress) {
  const std::string text = read_text_file(suite_file);
  const Suite suite = parse_suite(text, suite_file);
  // The set is written whole into a temporary directory beside `dir` and renamed into its place at the end:
  // a run that fails or is killed half-way leaves the earlier set as it was. An existing directory that is
  // not a set is not replaced.
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec) && !std::filesystem::is_empty(dir, ec) &&
      !std::filesystem::exists(dir / "manifest.json", ec))
    throw FileError(dir, "is not a golden set (no manifest.json) and not empty; it is not replaced");
  if (!dir.parent_path().empty()) {
    std::filesystem::create_directories(dir.parent_path(), ec);
    if (ec) throw FileError(dir.parent_path(), "cannot create the directory: " + ec.message());
  }
  AtomicDirectory set(dir);
  const std::filesystem::path& out = set.path();
  nlohmann::ordered_json manifest;
  manifest["suite"] = suite.name;
  auto images = nlohmann::ordered_json::array();
  std::vector<const Case*> cases;
  for (const Case& c : suite.cases)
    if (c.kind == Case::Kind::Frame && matches(filter, c.name)) cases.push_back(&c);
  for (size_t i = 0; i < cases.size(); ++i) {
    report(progress, "golden", i, cases.size());
    const Case& c = *cases[i];
    const auto frames = reference_frames(c.frame);
    for (size_t k = 0; k < frames.size(); ++k) {
      const std::string file = c.name + "-step" + std::to_string(c.frame.render_steps[k]) + ".png";
      compare::write_image(out / file, frames[k]);
      images.push_back({{"case", c.name}, {"step", c.frame.render_steps[k]}, {"file", file}});
    }
  }
  report(progress, "golden", cases.size(), cases.size());
  manifest["images"] = images;
  write_text(out / "suite.json", text);
  write_text(out / "manifest.json", manifest.dump(2) + "\n");
  if (!images.empty()) set.commit();  // no image: nothing replaces an earlier set
  return images.size();
}

std::vector<GoldenMismatch> check_golden(const std::filesystem::path& dir, size_t* checked, const Progress& progress) {
  const std::filesystem::path mpath = dir / "manifest.json";
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(read_text_file(mpath));
  } catch (const nlohmann::json::exception& e) {
    throw FileError(mpath, std::string("not valid JSON: ") + e.what());
  }
  if (!m.contains("images") || !m["images"].is_array()) throw FileError(mpath, "no \"images\" array");
  const Suite suite = load_suite(dir / "suite.json");
  std::vector<GoldenMismatch> out;
  size_t n = 0;
  const size_t total = m["images"].size();
  // Entries grouped by case so each case's data is generated once.
  for (const Case& c : suite.cases) {
    if (c.kind != Case::Kind::Frame) continue;
    std::vector<std::pair<uint32_t, std::string>> wanted;
    for (const auto& e : m["images"]) {
      if (!e.is_object() || !e.contains("case") || !e.contains("step") || !e.contains("file") ||
          !e["case"].is_string() || !e["step"].is_number_unsigned() || !e["file"].is_string())
        throw FileError(mpath, "an image entry needs \"case\", \"step\" and \"file\"");
      if (e["case"] == c.name) wanted.emplace_back(e["step"].get<uint32_t>(), e["file"].get<std::string>());
    }
    if (wanted.empty()) continue;
    FrameCase fc = c.frame;
    fc.render_steps.clear();
    for (const auto& w : wanted) {
      if (w.first >= fc.steps) throw FileError(mpath, w.second + ": step " + std::to_string(w.first) + " out of range");
      fc.render_steps.push_back(w.first);
    }
    const auto frames = reference_frames(fc);
    for (size_t k = 0; k < wanted.size(); ++k, ++n) {
      report(progress, "golden check", n, total);
      const std::string& file = wanted[k].second;
      compare::Image stored;
      try {
        stored = compare::read_image(dir / file);
      } catch (const FileError& e) {
        out.push_back({file, e.what()});
        continue;
      }
      if (!std::as_const(stored).view().same_size(frames[k])) {
        out.push_back({file, "size " + std::to_string(stored.width()) + "x" + std::to_string(stored.height()) + "x" +
                                 std::to_string(stored.channels()) + ", the reference renders " +
                                 std::to_string(frames[k].width()) + "x" + std::to_string(frames[k].height()) + "x4"});
        continue;
      }
      const compare::Metrics mt = compare::compare_images(stored, frames[k], compare::Thresholds{});
      if (mt.fail.pixels)
        out.push_back({file, std::to_string(mt.fail.pixels) + " pixels differ, max " +
                                 std::to_string(int(mt.max.error)) + " LSB at (" + std::to_string(mt.max.x) + ", " +
                                 std::to_string(mt.max.y) + ")"});
    }
  }
  if (n != total) throw FileError(mpath, std::to_string(total - n) + " image(s) name a case the suite lacks");
  report(progress, "golden check", total, total);
  if (checked) *checked = n;
  return out;
}

}  // namespace pvtc::conform
