// pvtc reduce: a conformance frame case that fails, or shows a known defect, shrunk to a minimal
// reproducer for a bug report (conform/reduce.h, conform/repro.h, docs/reduce.md).
#include <unistd.h>
#include <algorithm>
#include <cctype>
#include <cstdio>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/gl/module.h"
#include "cli/gl_options.h"
#include "cli/progress_bar.h"
#include "conform/reduce.h"
#include "conform/report.h"
#include "conform/repro.h"
#include "conform/suite.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::string suite, result, case_name, output, reference_model, reference_profile;
  GlOptions gl;
  uint32_t max_runs = 600;
};

// The case to reduce, from a suite or from a run's result.json, and the run's --driver when it says.
struct Source {
  conform::FrameCase frame;
  std::string suite, driver_option;
};

Source find_case(const Args& a) {
  Source s;
  if (!a.result.empty()) {
    const conform::SuiteResult r = conform::read_result(a.result);
    for (const conform::CaseResult& c : r.cases)
      if (c.name == a.case_name) {
        if (!c.frame)
          throw UsageError(
              "case '" + a.case_name + "' of " + a.result +
              " is a probe case: pvtc reduce shrinks frame cases (a probe's report names its worst sample)");
        s.frame = *c.frame;
        s.suite = "suite " + r.suite + " (" + a.result + ")";
        s.driver_option = r.driver_option;
        return s;
      }
    throw UsageError(a.result + " has no case named '" + a.case_name + "'");
  }
  const conform::Suite suite = conform::resolve_suite(a.suite, conform::default_suite_dir());
  for (const conform::Case& c : suite.cases)
    if (c.name == a.case_name) {
      if (c.kind != conform::Case::Kind::Frame)
        throw UsageError("case '" + a.case_name + "' of suite " + suite.name +
                         " is a probe case: pvtc reduce shrinks frame cases (a probe's report names its worst sample)");
      s.frame = c.frame;
      s.suite = "suite " + suite.name;
      return s;
    }
  std::string near;
  for (const conform::Case& c : suite.cases)
    if (c.name.find(a.case_name) != std::string::npos && near.size() < 200) near += (near.empty() ? "" : ", ") + c.name;
  throw UsageError(
      "suite " + suite.name + " has no case named '" + a.case_name + "'" +
      (near.empty() ? " (pvtc conform --list shows them)" : " (cases with that in their name: " + near + ")"));
}

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("--suite", a->suite,
                 "Suite of the case: a name in " + conform::default_suite_dir().string() + " or a JSON file");
  app.add_option("--result", a->result, "Or a conformance run's result.json (pvtc conform --report DIR)")
      ->check(CLI::ExistingFile);
  app.add_option("--case", a->case_name, "The frame case to reduce (its name, as pvtc conform --list prints it)")
      ->required();
  app.add_option("-o,--output", a->output, "Folder to write the reproducer into (default: reduce-CASE)");
  add_gl_options(app, a->gl);
  app.add_option("--reference-model", a->reference_model,
                 "Driver model the reference follows (" + reference::driver_model_names() +
                     "; default: the one the probes identify, with the defects they find)");
  app.add_option("--reference-profile", a->reference_profile,
                 "Decode profile of the reference for the case (as pvtc conform --reference-profile; default: the "
                 "case's, else the model's)");
  app.add_option("--max-runs", a->max_runs, "Most runs of the case on the driver the reduction may take")
      ->capture_default_str()
      ->check(CLI::Range(3u, 100000u));
  return [a] {
    if (a->suite.empty() == a->result.empty())
      throw UsageError("give the case's --suite or a --result file, one of them");
    Source src = find_case(*a);
    if (!a->reference_profile.empty()) src.frame.reference_profile = profile(a->reference_profile, "reference_profile");
    if (!a->result.empty() && a->gl.driver == "auto" && !src.driver_option.empty()) a->gl.driver = src.driver_option;
    std::string output = a->output;
    if (output.empty()) {
      output = "reduce-";
      for (char ch : a->case_name) output += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' ? ch : '_';
    }
    const auto driver = gl_module("pvtc reduce").make_backend(context_options(a->gl));
    std::fprintf(stderr, "reduce %s case %s on %s\n", src.suite.c_str(), a->case_name.c_str(),
                 driver->description().c_str());
    reference::DriverModel model = reference::kDriverModels[0];
    if (!a->reference_model.empty()) {
      model = reference::driver_model(a->reference_model);
    } else {
      const gpu::DriverIdentification id = conform::identify(*driver);
      if (const auto row = id.reference_row(); row && row->renders()) model = *row;
      std::fprintf(stderr, "reference: driver model %s (%s)\n", model.describe().c_str(), id.summary().c_str());
    }
    conform::ReduceOptions opt;
    opt.max_runs = a->max_runs;
    opt.progress = terminal_progress();
    const bool tty = isatty(STDERR_FILENO);
    opt.log = [tty](const std::string& line) {
      std::fprintf(stderr, "%s  kept: %s\n", tty ? "\r\033[K" : "", line.c_str());
    };
    const conform::ReduceResult r = conform::reduce_case(src.frame, *driver, model, opt);
    switch (r.status) {
      case conform::ReduceStatus::Passes:
        std::printf("%s: nothing written\n", r.message.c_str());
        return int(kWarning);
      case conform::ReduceStatus::NotDeterministic:
        std::printf("%s\n", r.message.c_str());
        return int(kFailure);
      case conform::ReduceStatus::Reduced:
        break;
    }
    conform::ReproContext ctx;
    ctx.suite = src.suite;
    ctx.case_name = a->case_name;
    ctx.driver_option = a->gl.driver;
    ctx.driver = driver->description();
    const std::vector<std::string> files = conform::write_reproducer(output, r, ctx);
    std::printf("reduced %s to %s in %.1f s\n", a->case_name.c_str(), r.message.c_str(), r.seconds);
    std::string list;
    for (const auto& f : files) list += (list.empty() ? "" : ", ") + f;
    std::printf("wrote %s/: %s\n", output.c_str(), list.c_str());
    if (std::find(files.begin(), files.end(), "repro.c") != files.end())
      std::printf("standalone reproducer: cd %s && make && GALLIUM_DRIVER=%s ./repro\n", output.c_str(),
                  a->gl.driver.c_str());
    return int(kOk);
  };
}

PVTC_COMMAND(reduce, "reduce",
             "Shrink a failing or known-defect conformance case to a minimal reproducer (data, commands, repro.c)",
             setup);

}  // namespace
}  // namespace pvtc::cli
