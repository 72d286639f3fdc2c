// The outputs of a conformance run (docs/conformance.md): a JSON result, JUnit XML for CI, and one
// self-contained HTML page (reference, driver and difference thumbnails embedded as data: URIs of PNGs;
// verdict, metrics and first differing stage per case).
#pragma once

#include <filesystem>
#include <string>

#include "conform/runner.h"

namespace pvtc::conform {

std::string to_json(const SuiteResult& r);
std::string to_junit(const SuiteResult& r);
std::string to_html(const SuiteResult& r);

// Writes result.json, junit.xml and report.html into `dir` (created if missing), each atomically.
void write_reports(const std::filesystem::path& dir, const SuiteResult& r);

// Helpers, exposed for tests.
std::string base64(std::span<const uint8_t> bytes);
std::string xml_escape(std::string_view s);
std::string png_data_uri(const compare::ConstImageView& image);

}  // namespace pvtc::conform
