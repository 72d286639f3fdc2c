// pvtc conform: run a conformance suite (docs/conformance.md) on a driver against the CPU reference.
#include <unistd.h>
#include <algorithm>
#include <cstdio>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/gl/module.h"
#include "cli/gl_options.h"
#include "cli/progress_bar.h"
#include "compare/report.h"
#include "conform/expectations.h"
#include "conform/report.h"
#include "conform/runner.h"
#include "conform/suite.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::string suite = "default", filter, shard, report, renderer = "gl", reference_profile, reference_model, expect;
  GlOptions gl;
  bool list = false, json = false, fail_fast = false;
};

void add_options(CLI::App& app, Args& a) {
  app.add_option("--suite", a.suite,
                 "Suite: a name in " + conform::default_suite_dir().string() + " ($PVTC_SUITE_DIR) or a JSON file")
      ->capture_default_str();
  app.add_option("--filter", a.filter, "Run only cases whose name matches this glob (* and ?)");
  app.add_option("--shard", a.shard,
                 "Run only part K of N (K/N, 1 <= K <= N) of the cases --filter selects: every case is in exactly "
                 "one shard, by a hash of its name (for a farm; docs/conformance.md)");
  app.add_option("--report", a.report, "Directory for result.json, junit.xml and report.html");
  app.add_option("--renderer", a.renderer, "Implementation under test: gl (the OpenGL slice renderer and probes)")
      ->capture_default_str()
      ->check(CLI::IsMember({"gl"}));
  add_gl_options(app, a.gl);
  app.add_option("--reference-model", a.reference_model,
                 "Driver model the reference follows (" + reference::driver_model_names() +
                     "; default: the one the probes identify, else the closest that draws frames, else llvmpipe)");
  app.add_option("--reference-profile", a.reference_profile,
                 "Decode profile of the reference for every frame case (default: each case's, else the model's)");
  app.add_option("--expect", a.expect,
                 "A fails list (docs/conformance.md, \"Expectations\"; data/expectations/ has one per software "
                 "driver): exit 0 when every failure and known defect is one it expects, 2 for a new failure, 1 "
                 "when only an expected failure now passes (fixed: update the list)")
      ->check(CLI::ExistingFile);
  app.add_flag("--list", a.list, "List the suite's cases and exit");
  app.add_flag("--json", a.json, "Print the JSON result on stdout instead of the summary");
  app.add_flag("--fail-fast", a.fail_fast,
               "Stop at the first failed case (the rest are not run or reported): for a quick verdict, e.g. "
               "whether a seeded fault is caught");
}

// The shard of the cases --filter selects, and whether a case is in it.
struct Selection {
  const Args& a;
  std::optional<conform::Shard> shard;
  bool operator()(const std::string& name) const {
    return conform::matches(a.filter, name) && (!shard || conform::in_shard(*shard, name));
  }
};

// --list: the selected cases and the matrices' excluded combinations. The names' column is as wide as the
// suite's longest name, the same for every filter and shard (so the shards' lists add up to the suite's,
// line for line).
int list_cases(const conform::Suite& suite, const Selection& selected) {
  int width = 28;
  for (const auto& c : suite.cases) width = std::max(width, int(c.name.size()));
  for (const auto& x : suite.excluded) width = std::max(width, int(x.name.size()));
  for (const auto& c : suite.cases)
    if (selected(c.name)) {
      std::string models;
      for (const auto& m : c.models) models += (models.empty() ? " (driver models: " : ", ") + m;
      std::printf("%-*s %-8s %s%s\n", width, c.name.c_str(), c.kind == conform::Case::Kind::Probe ? "probe" : "frame",
                  c.description.c_str(), models.empty() ? "" : (models + ")").c_str());
    }
  for (const auto& x : suite.excluded)
    if (selected(x.name)) std::printf("%-*s %-8s %s\n", width, x.name.c_str(), "excluded", x.reason.c_str());
  return int(kOk);
}

conform::RunOptions run_options(const Args& a, const std::optional<conform::Shard>& shard) {
  conform::RunOptions opt;
  opt.suite_option = a.suite;
  opt.driver_option = a.gl.driver;
  opt.filter = a.filter;
  opt.shard = shard;
  opt.fail_fast = a.fail_fast;
  if (!a.reference_profile.empty()) {
    const auto p = parse_profile(a.reference_profile);
    if (!p) throw UsageError("--reference-profile: unknown decode profile '" + a.reference_profile + "'");
    opt.reference_profile = *p;
  }
  if (!a.reference_model.empty()) opt.reference_model = reference::driver_model(a.reference_model);
  opt.progress = terminal_progress();
  if (!a.report.empty()) opt.case_files = std::filesystem::path(a.report) / "cases";  // for `pvtc block`
  const bool tty = isatty(STDERR_FILENO);
  opt.on_case = [tty](const conform::CaseResult& c) {
    std::fprintf(stderr, "%s%-28s %-13s %5.2f s  %s\n", tty ? "\r\033[K" : "", c.name.c_str(),
                 std::string(conform::to_string(c.verdict)).c_str(), c.seconds, c.message.c_str());
  };
  return opt;
}

// The summary on stdout: the counts, then a line for each case that is not a plain pass.
void print_summary(const Args& a, const conform::Suite& suite, const Selection& selected, const conform::SuiteResult& r,
                   bool with_fails_list) {
  std::printf("%zu cases: %zu bit-exact, %zu within bounds, %zu known defect, %zu failed (%s s)\n", r.cases.size(),
              r.count(conform::CaseVerdict::BitExact), r.count(conform::CaseVerdict::WithinBounds),
              r.count(conform::CaseVerdict::KnownDefect), r.count(conform::CaseVerdict::Failed),
              compare::format_number(r.seconds, 3).c_str());
  if (with_fails_list)
    std::printf("fails list %s: %zu expected, %zu new failures, %zu unexpected passes\n", a.expect.c_str(),
                r.count(conform::Outcome::Expected), r.count(conform::Outcome::NewFailure),
                r.count(conform::Outcome::UnexpectedPass));
  if (!r.skipped.empty())
    std::printf("%zu cases skipped: not for driver model %s (their \"models\"; --list shows them)\n", r.skipped.size(),
                r.reference_model.c_str());
  if (const size_t n = size_t(
          std::count_if(suite.excluded.begin(), suite.excluded.end(), [&](const auto& x) { return selected(x.name); })))
    std::printf("%zu combinations of the suite's matrices excluded (--list shows why)\n", n);
  for (const auto& c : r.cases) {
    const std::string stage(reference::to_string(c.first_stage));
    const char* tag = c.outcome == conform::Outcome::Expected         ? "expected: "
                      : c.outcome == conform::Outcome::NewFailure     ? "NEW: "
                      : c.outcome == conform::Outcome::UnexpectedPass ? "UNEXPECTED PASS: "
                                                                      : "";
    if (c.outcome == conform::Outcome::UnexpectedPass)
      std::printf("  %s%s is %s; the fails list expects %s (fixed? update %s)\n", tag, c.name.c_str(),
                  std::string(conform::to_string(c.verdict)).c_str(), c.expected.c_str(), a.expect.c_str());
    else if (c.verdict == conform::CaseVerdict::Failed)
      std::printf("  %sFAILED %s at %s: %s\n", tag, c.name.c_str(), stage.c_str(), c.message.c_str());
    else if (c.verdict == conform::CaseVerdict::KnownDefect)
      std::printf("  %sKNOWN DEFECT %s at %s in %s: %s\n%s", tag, c.defects.names().c_str(), stage.c_str(),
                  c.name.c_str(), c.message.c_str(),
                  c.kind == conform::Case::Kind::Frame
                      ? ("    reproducer: " + conform::reduce_command(r, c) + "\n").c_str()
                      : "");
  }
  if (!a.report.empty()) std::printf("report: %s/report.html\n", a.report.c_str());
  std::printf("%s\n", !r.passed() ? "FAILURE" : r.clean() ? "PASS" : "PASS, with unexpected passes");
}

int run(const Args& a) {
  const conform::Suite suite = conform::resolve_suite(a.suite, conform::default_suite_dir());
  Selection selected{a, std::nullopt};
  if (!a.shard.empty()) selected.shard = conform::parse_shard(a.shard);
  const std::optional<conform::Shard>& shard = selected.shard;
  if (a.list) return list_cases(suite, selected);
  size_t matching = 0;
  for (const auto& c : suite.cases) matching += conform::matches(a.filter, c.name);
  if (matching == 0) throw UsageError("--filter '" + a.filter + "' matches no case of suite " + suite.name);
  std::optional<conform::FailsList> fails;
  if (!a.expect.empty()) fails = conform::load_fails_list(a.expect);  // its errors before any case runs
  const conform::RunOptions opt = run_options(a, shard);
  const auto driver = gl_module("pvtc conform").make_backend(context_options(a.gl));
  std::fprintf(stderr, "suite %s on %s\n", suite.name.c_str(), driver->description().c_str());
  conform::SuiteResult r = conform::run_suite(suite, *driver, opt);
  if (fails) conform::apply_fails_list(r, *fails);
  std::fprintf(stderr, "reference: driver model %s (%s)\n", r.reference_model.c_str(), r.identification.c_str());
  if (shard)
    std::fprintf(stderr, "shard %s: %zu of the %zu cases --filter selects\n", shard->to_string().c_str(),
                 r.cases.size() + r.skipped.size(), matching);
  if (!a.report.empty()) conform::write_reports(a.report, r);
  if (a.json) {
    const std::string j = conform::to_json(r);
    std::fwrite(j.data(), 1, j.size(), stdout);
  } else {
    print_summary(a, suite, selected, r, fails.has_value());
  }
  return int(!r.passed() ? kFailure : r.clean() ? kOk : kWarning);
}

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  add_options(app, *a);
  return [a] { return run(*a); };
}

PVTC_COMMAND(conform, "conform", "Run a conformance suite: driver probes and frames against the CPU reference", setup);

}  // namespace
}  // namespace pvtc::cli
