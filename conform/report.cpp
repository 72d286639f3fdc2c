#include "conform/report.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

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
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters other than tab and newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') out += ' ';
        else out += c;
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

std::string to_json(const SuiteResult& r) {
  json j;
  j["suite"] = r.suite;
  j["description"] = r.description;
  j["driver"] = r.driver;
  j["reference_model"] = r.reference_model;
  j["identification"] = r.identification;
  j["seconds"] = r.seconds;
  j["passed"] = r.passed();
  j["counts"] = {{"bit-exact", r.count(CaseVerdict::BitExact)},
                 {"within-bounds", r.count(CaseVerdict::WithinBounds)},
                 {"failed", r.count(CaseVerdict::Failed)},
                 {"skipped", r.skipped.size()}};
  j["skipped"] = r.skipped;  // not run: not for the reference's driver model (the cases' "models")
  json cases = json::array();
  for (const CaseResult& c : r.cases) {
    json o{{"name", c.name}, {"kind", kind_name(c.kind)}, {"verdict", std::string(to_string(c.verdict))},
           {"first_stage", c.first_stage == reference::Stage::None ? json(nullptr) : json(std::string(reference::to_string(c.first_stage)))}, {"message", c.message},
           {"seconds", c.seconds}};
    if (!c.steps.empty()) {
      json steps = json::array();
      for (const StepResult& s : c.steps) {
        json m = metrics_json(s.metrics);
        m["step"] = s.step;
        steps.push_back(m);
      }
      o["steps"] = steps;
    }
    if (!c.stages.empty()) {
      json st = json::array();
      for (const StageCheck& s : c.stages)
        st.push_back({{"stage", std::string(reference::to_string(s.stage))}, {"probe", s.probe}, {"exact", s.exact}, {"within_bounds", s.within_bounds},
                      {"detail", s.detail}});
      o["stages"] = st;
    }
    if (c.probe) {
      json pc = json::array();
      for (const gpu::ProbeCase& p : c.probe->cases)
        pc.push_back({{"name", p.name}, {"must_match", p.must_match()}, {"role", std::string(gpu::to_string(p.role))}, {"samples", p.samples},
                      {"mismatches", p.mismatches}, {"max_abs_diff", p.max_abs_diff}});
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
  const size_t tests = r.cases.size() + r.skipped.size();
  o << "<testsuites name=\"pvtc conformance\" tests=\"" << tests << "\" failures=\""
    << r.count(CaseVerdict::Failed) << "\" time=\"" << t << "\">\n";
  o << "  <testsuite name=\"" << xml_escape(r.suite) << "\" tests=\"" << tests << "\" failures=\""
    << r.count(CaseVerdict::Failed) << "\" errors=\"0\" skipped=\"" << r.skipped.size() << "\" time=\"" << t << "\">\n";
  o << "    <properties><property name=\"driver\" value=\"" << xml_escape(r.driver)
    << "\"/><property name=\"reference_model\" value=\"" << xml_escape(r.reference_model) << "\"/></properties>\n";
  for (const CaseResult& c : r.cases) {
    std::snprintf(t, sizeof t, "%.3f", c.seconds);
    o << "    <testcase classname=\"" << xml_escape(r.suite + "." + kind_name(c.kind)) << "\" name=\""
      << xml_escape(c.name) << "\" time=\"" << t << "\">\n";
    if (c.verdict == CaseVerdict::Failed)
      o << "      <failure type=\"" << xml_escape(std::string(reference::to_string(c.first_stage))) << "\" message=\"" << xml_escape(c.message)
        << "\"/>\n";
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

std::string to_html(const SuiteResult& r) {
  std::ostringstream o;
  const auto esc = [](std::string_view s) { return xml_escape(s); };
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>pvtc conformance: " << esc(r.suite)
    << "</title>\n<style>body{font-family:sans-serif;margin:1.5em}table{border-collapse:collapse}"
       "td,th{border:1px solid #ccc;padding:4px 8px;vertical-align:top;text-align:left}"
       ".bit-exact{background:#cfc}.within-bounds{background:#ffc}.failed{background:#fcc}"
       "img{image-rendering:pixelated;width:144px;border:1px solid #888}small{color:#555}</style></head><body>\n";
  o << "<h1>Conformance: " << esc(r.suite) << "</h1>\n<p>" << esc(r.description) << "</p>\n";
  o << "<p>Driver: <b>" << esc(r.driver) << "</b><br>Reference: driver model <b>" << esc(r.reference_model)
    << "</b> (" << esc(r.identification) << ")<br>" << r.cases.size() << " cases: "
    << r.count(CaseVerdict::BitExact) << " bit-exact, " << r.count(CaseVerdict::WithinBounds) << " within bounds, "
    << r.count(CaseVerdict::Failed) << " failed; " << compare::format_number(r.seconds, 3) << " s. Verdict: <b>"
    << (r.passed() ? "PASS" : "FAILURE") << "</b></p>\n";
  o << "<table><tr><th>case</th><th>verdict</th><th>first differing stage</th><th>details</th><th>reference</th>"
       "<th>driver</th><th>difference</th></tr>\n";
  for (const CaseResult& c : r.cases) {
    const std::string v(to_string(c.verdict));
    const size_t rows = std::max<size_t>(1, c.steps.size());
    for (size_t i = 0; i < rows; ++i) {
      o << "<tr class=\"" << v << "\">";
      if (i == 0) {
        o << "<td rowspan=\"" << rows << "\"><b>" << esc(c.name) << "</b><br><small>" << esc(c.description)
          << "</small></td><td rowspan=\"" << rows << "\">" << v << "</td><td rowspan=\"" << rows << "\">"
          << esc(c.first_stage == reference::Stage::None ? "-" : std::string(reference::to_string(c.first_stage))) << "</td>";
      }
      o << "<td>";
      if (i == 0) o << esc(c.message);
      if (i < c.steps.size()) {
        const StepResult& s = c.steps[i];
        o << "<br>step " << s.step << ": max " << compare::format_number(s.metrics.max.error) << " LSB, RMSE "
          << compare::format_number(s.metrics.rmse) << ", PSNR " << compare::format_number(s.metrics.psnr)
          << " dB, " << s.differing_pixels << " differing pixels";
      }
      if (i == 0 && !c.stages.empty()) {
        o << "<ul>";
        for (const StageCheck& s : c.stages)
          o << "<li>" << esc(std::string(reference::to_string(s.stage))) << " (probe " << esc(s.probe) << "): "
            << (s.exact ? "matches" : s.within_bounds ? "differs, within bounds" : "differs") << " <small>"
            << esc(s.detail) << "</small></li>";
        o << "</ul>";
      }
      if (i == 0 && c.probe) {
        o << "<ul>";
        for (const gpu::ProbeCase& p : c.probe->cases)
          o << "<li>" << ("[" + std::string(gpu::to_string(p.role)) + "] ") << esc(p.name) << ": " << p.mismatches << " of "
            << p.samples << " differ, max " << p.max_abs_diff << " LSB</li>";
        o << "</ul>";
      }
      o << "</td>";
      if (i < c.steps.size()) {
        const StepResult& s = c.steps[i];
        for (const compare::Image* img : {&s.reference, &s.driver, &s.difference})
          o << "<td><img alt=\"\" src=\"" << png_data_uri(*img) << "\"></td>";
      } else {
        o << "<td></td><td></td><td></td>";
      }
      o << "</tr>\n";
    }
  }
  o << "</table>\n<p><small>Difference: compare/ heat map, black = identical, blue &le; 1 LSB, cyan &le; 2, green "
       "&le; 4, yellow &le; 8, orange &le; 16, red &le; 32, white above.</small></p>\n</body></html>\n";
  return o.str();
}

void write_reports(const std::filesystem::path& dir, const SuiteResult& r) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw FileError(dir, "cannot create the report directory: " + ec.message());
  write_text(dir / "result.json", to_json(r));
  write_text(dir / "junit.xml", to_junit(r));
  write_text(dir / "report.html", to_html(r));
}

}  // namespace pvtc::conform
