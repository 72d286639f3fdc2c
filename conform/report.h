// The outputs of a conformance run (docs/conformance.md, "Reports"): a JSON result, JUnit XML for CI, and one
// HTML page a person reads: a summary matrix (format × parameter rows, one column per run, cells coloured by
// verdict), the failing cases first, and for each differing frame the worst pixel, its trace, the blocks its
// samples read and the `pvtc block` command (diagnosis.h). Thumbnails are embedded as data: URIs of PNGs;
// write_reports also stores the differing frames' images beside the report so that read_result() can bring
// a run back and `pvtc report` can combine the runs of several drivers into one page.
#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "conform/runner.h"

namespace pvtc::conform {

// `with_images`: the differing steps name their images (images/CASE-stepT-{reference,driver,difference}.png,
// as write_reports writes them).
std::string to_json(const SuiteResult& r, bool with_images = false);
std::string to_junit(const SuiteResult& r);
// One run, or several (one column of the summary matrix each, e.g. one per driver).
std::string to_html(const SuiteResult& r);
std::string to_html(std::span<const SuiteResult> runs);

// Writes result.json, junit.xml, report.html and images/ (the differing steps) into `dir` (created if
// missing), each file atomically.
void write_reports(const std::filesystem::path& dir, const SuiteResult& r);

// A result.json written by write_reports, back as a SuiteResult: verdicts, stages, metrics, diagnoses, the
// frame cases' fields and, where listed, the images (read from beside the file). What the JSON does not carry
// (probe cases' worst samples, per-channel metrics) stays empty. Throws FileError for a missing or malformed
// file.
SuiteResult read_result(const std::filesystem::path& result_json);

// The rows of the summary matrix: "raw", "pvtc", "epvtc", "epvtc-thesis" (E-PVTC with the thesis CCC) or
// "probe"; and the parameter, "DATASET XxYxZ" for frame cases, "stage probes" for every probe case (one row).
std::string matrix_format(const CaseResult& c);
std::string matrix_parameter(const CaseResult& c);
// The column of a run: the driver's short name ("llvmpipe"), with the reference profile when forced.
std::string matrix_column(const SuiteResult& r);

// A case's kind in the reports: "probe" or "frame".
std::string kind_name(Case::Kind k);
// Where write_reports stores an image of step `step` of a case (kind: reference, driver, difference or
// blockmap), relative to the report's directory: images/CASE-stepT-KIND.png, the case's name made file-safe.
std::string image_file(const std::string& case_name, uint32_t step, std::string_view kind);

// Helpers, exposed for tests.
std::string base64(std::span<const uint8_t> bytes);
std::string xml_escape(std::string_view s);
std::string png_data_uri(const compare::ConstImageView& image);

}  // namespace pvtc::conform
