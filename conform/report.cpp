#include "conform/report.h"

#include <unistd.h>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "compare/image_io.h"
#include "compare/report.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pvtc::conform {
namespace {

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

std::string kind_name(Case::Kind k) { return k == Case::Kind::Probe ? "probe" : "frame"; }

std::string image_file(const std::string& case_name, uint32_t step, std::string_view kind) {
  std::string safe;
  for (char c : case_name)
    safe += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ? c : '_';
  return "images/" + safe + "-step" + std::to_string(step) + "-" + std::string(kind) + ".png";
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
