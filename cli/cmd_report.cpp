// pvtc report: one HTML page from the result.json files of several `pvtc conform --report` runs (one per
// driver, say): the summary matrix gets one column per run (docs/conformance.md, "Reports").
#include <cstdio>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "conform/report.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::vector<std::string> results;
  std::string output;
};

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("RESULT", a->results, "result.json files written by pvtc conform --report (their images/ beside them)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("-o,--output", a->output, "Directory for report.html")->required();
  return [a] {
    std::vector<conform::SuiteResult> runs;
    for (const auto& f : a->results) runs.push_back(conform::read_result(f));
    const std::string html = conform::to_html(runs);
    std::error_code ec;
    std::filesystem::create_directories(a->output, ec);
    if (ec) throw FileError(a->output, "cannot create the directory: " + ec.message());
    const std::filesystem::path out = std::filesystem::path(a->output) / "report.html";
    write_file_atomic(out, {reinterpret_cast<const uint8_t*>(html.data()), html.size()});
    bool passed = true;
    for (const auto& r : runs) passed = passed && r.passed();
    std::printf("%s: %zu run(s)\n%s\n", out.c_str(), runs.size(), passed ? "PASS" : "FAILURE");
    return int(kOk);  // the report was written; the verdict is on the page and the last line
  };
}

PVTC_COMMAND(report, "report", "Combine the results of several pvtc conform runs into one HTML report", setup);

}  // namespace
}  // namespace pvtc::cli
