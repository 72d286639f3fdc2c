#include "conform/report.h"

#include <unistd.h>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "compare/image_io.h"
#include "compare/report.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pvtc::conform {
namespace {

using json = nlohmann::ordered_json;

// JSON has no infinity: an identical frame's PSNR is written as null (as nlohmann-json writes non-finite).
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json metrics_json(const compare::Metrics& m) {
  return {{"max_error", m.max.error},
          {"max_at", {m.max.x, m.max.y, m.max.channel}},
          {"mean_error", m.mean_error},
          {"rmse", m.rmse},
          {"psnr", number(m.psnr)},
          {"ssim", number(m.ssim)},
          {"differing_pixels", m.fail.pixels},
          {"differing_percent", m.fail.percent}};
}

std::string kind_name(Case::Kind k) { return k == Case::Kind::Probe ? "probe" : "frame"; }

json block_json(const BlockRef& b) { return json::array({b.group, b.bx, b.by, b.z}); }

json diagnosis_json(const PixelDiagnosis& d, const std::string& block_map_file) {
  json j{{"pixel", {d.pixel.x, d.pixel.y}},    {"channel", d.pixel.channel}, {"difference", d.pixel.difference},
         {"reference", d.reference},           {"driver", d.driver},         {"final", d.final_colour},
         {"original_final", d.original_colour}};
  json samples = json::array();
  for (const DiagnosisSample& s : d.samples)
    samples.push_back({{"slice", s.slice},
                       {"v", s.v},
                       {"block", block_json(s.block)},
                       {"value", s.value},
                       {"original_value", s.original_value},
                       {"tf", s.tf},
                       {"dst", s.dst},
                       {"contribution", s.contribution}});
  j["samples"] = samples;
  json blocks = json::array();
  for (const DiagnosisBlock& b : d.blocks)
    blocks.push_back({{"block", block_json(b.block)}, {"samples", b.samples}, {"weight", b.weight}});
  j["blocks"] = blocks;
  if (!block_map_file.empty()) j["block_map"] = {{"image", block_map_file}, {"slice", d.block_map_slice}};
  j["container"] = d.container.empty() ? json(nullptr) : json(d.container);
  j["block_command"] = d.block_command.empty() ? json(nullptr) : json(d.block_command);
  return j;
}

json frame_json(const FrameCase& c) {
  return {
      {"dataset", c.dataset},
      {"data", c.data.empty() ? json(nullptr) : json(c.data)},
      {"size", {c.size.x, c.size.y, c.size.z}},
      {"steps", c.steps},
      {"seed", c.seed},
      {"render_steps", c.render_steps},
      {"format", std::string(to_string(c.format))},
      {"quality", std::string(to_string(c.quality))},
      {"encode_profile", std::string(to_string(c.encode_profile))},
      {"reference_profile", c.reference_profile ? json(std::string(to_string(*c.reference_profile))) : json(nullptr)},
      {"ccc", std::string(to_string(c.ccc))},
      {"rotate", c.rotate},
      {"scale", c.scale},
      {"slices", c.slices},
      {"image", {c.width, c.height}},
      {"region", c.region[2] ? json(c.region) : json(nullptr)},
      {"tf", c.tf},
      {"framebuffer", std::string(reference::to_string(c.framebuffer))},
      {"layers", std::string(reference::to_string(c.layers))},
      {"expect", std::string(to_string(c.expect))},
      {"tolerance_lsb", c.tolerance_lsb}};
}

void write_text(const std::filesystem::path& p, const std::string& s) {
  write_file_atomic(p, {reinterpret_cast<const uint8_t*>(s.data()), s.size()});
}

}  // namespace

std::string base64(std::span<const uint8_t> b) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((b.size() + 2) / 3 * 4);
  for (size_t i = 0; i < b.size(); i += 3) {
    const uint32_t n = uint32_t(b[i]) << 16 | (i + 1 < b.size() ? uint32_t(b[i + 1]) << 8 : 0) |
                       (i + 2 < b.size() ? uint32_t(b[i + 2]) : 0);
    out += k[(n >> 18) & 63];
    out += k[(n >> 12) & 63];
    out += i + 1 < b.size() ? k[(n >> 6) & 63] : '=';
    out += i + 2 < b.size() ? k[n & 63] : '=';
  }
  return out;
}

std::string xml_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // Control characters other than tab and newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n')
          out += ' ';
        else
          out += c;
    }
  }
  return out;
}

std::string png_data_uri(const compare::ConstImageView& image) {
  // compare/image_io writes files only: encode through a private temporary file.
  char tmpl[] = "/tmp/pvtc-conform-XXXXXX";
  const int fd = mkstemp(tmpl);
  if (fd < 0) throw std::runtime_error("cannot create a temporary file for a thumbnail");
  close(fd);
  const std::filesystem::path png = std::string(tmpl) + ".png";
  std::filesystem::remove(tmpl);
  std::vector<uint8_t> bytes;
  try {
    compare::write_image(png, image);
    std::ifstream in(png, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  } catch (...) {
    std::filesystem::remove(png);
    throw;
  }
  std::filesystem::remove(png);
  return "data:image/png;base64," + base64(bytes);
}

std::string image_file(const std::string& case_name, uint32_t step, std::string_view kind) {
  std::string safe;
  for (char c : case_name)
    safe += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ? c : '_';
  return "images/" + safe + "-step" + std::to_string(step) + "-" + std::string(kind) + ".png";
}

std::string to_json(const SuiteResult& r, bool with_images) {
  json j;
  j["suite"] = r.suite;
  j["description"] = r.description;
  j["driver"] = r.driver;
  j["reference_model"] = r.reference_model;
  j["identification"] = r.identification;
  j["reference_profile"] = r.reference_profile.empty() ? json(nullptr) : json(r.reference_profile);
  j["suite_option"] = r.suite_option;
  j["driver_option"] = r.driver_option;
  j["seconds"] = r.seconds;
  j["passed"] = r.passed();
  j["counts"] = {{"bit-exact", r.count(CaseVerdict::BitExact)},
                 {"within-bounds", r.count(CaseVerdict::WithinBounds)},
                 {"known-defect", r.count(CaseVerdict::KnownDefect)},
                 {"failed", r.count(CaseVerdict::Failed)},
                 {"skipped", r.skipped.size()}};
  // With a fails list (--expect): what it expected and what came of it.
  j["fails_list"] = r.fails_list.empty() ? json(nullptr) : json(r.fails_list);
  j["outcomes"] = {{"pass", r.count(Outcome::Pass)},
                   {"failure", r.count(Outcome::Failure)},
                   {"expected", r.count(Outcome::Expected)},
                   {"unexpected-pass", r.count(Outcome::UnexpectedPass)},
                   {"new-failure", r.count(Outcome::NewFailure)}};
  j["skipped"] = r.skipped;  // not run: not for the reference's driver model (the cases' "models")
  json cases = json::array();
  for (const CaseResult& c : r.cases) {
    json o{{"name", c.name},
           {"kind", kind_name(c.kind)},
           {"verdict", std::string(to_string(c.verdict))},
           {"first_stage", c.first_stage == reference::Stage::None
                               ? json(nullptr)
                               : json(std::string(reference::to_string(c.first_stage)))},
           {"message", c.message},
           {"seconds", c.seconds},
           {"description", c.description},
           {"outcome", std::string(to_string(c.outcome))},
           {"expected", c.expected.empty() ? json(nullptr) : json(c.expected)}};
    if (c.verdict == CaseVerdict::KnownDefect) {
      json d = json::array();
      c.defects.for_each([&](const reference::DriverDefect& x) { d.push_back(std::string(x.name)); });
      o["defects"] = d;
    }
    if (c.kind == Case::Kind::Frame && (c.verdict == CaseVerdict::KnownDefect || c.verdict == CaseVerdict::Failed))
      o["reduce_command"] = reduce_command(r, c);
    if (c.frame) o["frame"] = frame_json(*c.frame);
    if (!c.steps.empty()) {
      json steps = json::array();
      for (const StepResult& s : c.steps) {
        json m = metrics_json(s.metrics);
        m["step"] = s.step;
        if (with_images && s.differing_pixels && !s.reference.empty())
          m["images"] = {{"reference", image_file(c.name, s.step, "reference")},
                         {"driver", image_file(c.name, s.step, "driver")},
                         {"difference", image_file(c.name, s.step, "difference")}};
        if (s.diagnosis)
          m["diagnosis"] = diagnosis_json(*s.diagnosis, with_images && !s.diagnosis->block_map.empty()
                                                            ? image_file(c.name, s.step, "blockmap")
                                                            : std::string());
        steps.push_back(m);
      }
      o["steps"] = steps;
    }
    if (!c.stages.empty()) {
      json st = json::array();
      for (const StageCheck& s : c.stages) {
        json e{{"stage", std::string(reference::to_string(s.stage))},
               {"probe", s.probe},
               {"exact", s.exact},
               {"within_bounds", s.within_bounds},
               {"detail", s.detail}};
        if (s.block) e["block"] = block_json(*s.block);
        st.push_back(e);
      }
      o["stages"] = st;
    }
    if (c.probe) {
      json pc = json::array();
      for (const gpu::ProbeCase& p : c.probe->cases)
        pc.push_back({{"name", p.name},
                      {"model", p.model},
                      {"defects", p.defects.names()},
                      {"must_match", p.must_match()},
                      {"role", std::string(gpu::to_string(p.role))},
                      {"samples", p.samples},
                      {"mismatches", p.mismatches},
                      {"max_abs_diff", p.max_abs_diff},
                      {"worst", p.worst}});
      o["probe"] = {{"name", c.probe->name}, {"passed", c.probe->passed}, {"cases", pc}, {"notes", c.probe->notes}};
    }
    cases.push_back(o);
  }
  j["cases"] = cases;
  return j.dump(2) + "\n";
}

std::string to_junit(const SuiteResult& r) {
  std::ostringstream o;
  char t[32];
  std::snprintf(t, sizeof t, "%.3f", r.seconds);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  // Cases skipped for the driver model (their "models") count as JUnit skipped tests, so that a farm's
  // merged files still hold every case of the suite.
  // A failure in JUnit: a failed case, a known defect without a fails list, and under a list a new failure or
  // an unexpected pass; a failure the list expects is <skipped type="expected-failure">, visible as such.
  const size_t tests = r.cases.size() + r.skipped.size();
  const size_t failures = r.count(Outcome::Failure) + r.count(Outcome::NewFailure) + r.count(Outcome::UnexpectedPass);
  const size_t skipped = r.skipped.size() + r.count(Outcome::Expected);
  o << "<testsuites name=\"pvtc conformance\" tests=\"" << tests << "\" failures=\"" << failures << "\" time=\"" << t
    << "\">\n";
  o << "  <testsuite name=\"" << xml_escape(r.suite) << "\" tests=\"" << tests << "\" failures=\"" << failures
    << "\" errors=\"0\" skipped=\"" << skipped << "\" time=\"" << t << "\">\n";
  o << "    <properties><property name=\"driver\" value=\"" << xml_escape(r.driver)
    << "\"/><property name=\"reference_model\" value=\"" << xml_escape(r.reference_model) << "\"/>"
    << (r.fails_list.empty() ? "" : "<property name=\"fails_list\" value=\"" + xml_escape(r.fails_list) + "\"/>")
    << "</properties>\n";
  for (const CaseResult& c : r.cases) {
    std::snprintf(t, sizeof t, "%.3f", c.seconds);
    o << "    <testcase classname=\"" << xml_escape(r.suite + "." + kind_name(c.kind)) << "\" name=\""
      << xml_escape(c.name) << "\" time=\"" << t << "\">\n";
    const std::string stage(reference::to_string(c.first_stage));
    const std::string defect =
        c.verdict == CaseVerdict::KnownDefect ? "known defect " + c.defects.names() + " at " + stage + ": " : "";
    switch (c.outcome) {
      case Outcome::Pass:
        break;
      case Outcome::Failure:
      case Outcome::NewFailure:
        o << "      <failure type=\""
          << xml_escape(c.verdict == CaseVerdict::KnownDefect ? "known-defect:" + c.defects.names() : stage)
          << "\" message=\""
          << xml_escape((c.outcome == Outcome::NewFailure
                             ? "not in the fails list (expected: " + (c.expected.empty() ? "pass" : c.expected) + "): "
                             : "") +
                        defect + c.message)
          << "\"/>\n";
        break;
      case Outcome::Expected:
        o << "      <skipped type=\"expected-failure\" message=\""
          << xml_escape("expected (" + r.fails_list + ": " + c.expected + "): " + defect + c.message) << "\"/>\n";
        break;
      case Outcome::UnexpectedPass:
        o << "      <failure type=\"unexpected-pass\" message=\""
          << xml_escape("the fails list expects " + c.expected + ", the case is " + std::string(to_string(c.verdict)) +
                        ": fixed? update " + r.fails_list)
          << "\"/>\n";
        break;
    }
    o << "      <system-out>" << xml_escape(std::string(to_string(c.verdict)) + ": " + c.message) << "</system-out>\n";
    o << "    </testcase>\n";
  }
  for (const std::string& name : r.skipped)
    o << "    <testcase classname=\"" << xml_escape(r.suite) << ".skipped\" name=\"" << xml_escape(name)
      << "\" time=\"0.000\">\n      <skipped message=\"not for driver model " << xml_escape(r.reference_model)
      << " (the case's &quot;models&quot;)\"/>\n    </testcase>\n";
  o << "  </testsuite>\n</testsuites>\n";
  return o.str();
}

void write_reports(const std::filesystem::path& dir, const SuiteResult& r) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw FileError(dir, "cannot create the report directory: " + ec.message());
  // The differing steps' images beside the report, so that `pvtc report` can combine runs from result.json.
  for (const CaseResult& c : r.cases)
    for (const StepResult& s : c.steps)
      if (s.differing_pixels && !s.reference.empty()) {
        std::filesystem::create_directories(dir / "images", ec);
        if (ec) throw FileError(dir / "images", "cannot create the directory: " + ec.message());
        compare::write_image(dir / image_file(c.name, s.step, "reference"), s.reference);
        compare::write_image(dir / image_file(c.name, s.step, "driver"), s.driver);
        compare::write_image(dir / image_file(c.name, s.step, "difference"), s.difference);
        if (s.diagnosis && !s.diagnosis->block_map.empty())
          compare::write_image(dir / image_file(c.name, s.step, "blockmap"), s.diagnosis->block_map);
      }
  write_text(dir / "result.json", to_json(r, true));
  write_text(dir / "junit.xml", to_junit(r));
  write_text(dir / "report.html", to_html(r));
}

}  // namespace pvtc::conform
