// pvtc golden: store the reference's frames of a suite (generate) and check a later build against them (check).
#include <cstdio>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/progress_bar.h"
#include "conform/golden.h"
#include "conform/suite.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::string suite = "default", output, filter, dir;
};

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.require_subcommand(1);
  CLI::App* gen = app.add_subcommand("generate", "Render the suite's frame cases with the reference into DIR");
  gen->add_option("--suite", a->suite, "Suite name (in " + conform::default_suite_dir().string() + ") or JSON file")
      ->capture_default_str();
  gen->add_option("-o,--output", a->output, "Directory for suite.json, manifest.json and the PNGs")->required();
  gen->add_option("--filter", a->filter, "Only frame cases whose name matches this glob");
  CLI::App* check = app.add_subcommand("check", "Re-render DIR's images with this build's reference and compare");
  check->add_option("DIR", a->dir, "A directory written by 'pvtc golden generate'")
      ->required()
      ->check(CLI::ExistingDirectory);
  return [a, gen] {
    if (gen->parsed()) {
      std::filesystem::path file = a->suite;
      if (a->suite.find('/') == std::string::npos && a->suite.find('.') == std::string::npos)
        file = conform::default_suite_dir() / (a->suite + ".json");
      if (!std::filesystem::exists(file)) throw UsageError("--suite: no suite " + file.string());
      const size_t n = conform::generate_golden(file, a->output, a->filter, terminal_progress());
      if (n == 0) throw UsageError("no frame case of " + file.string() + " matches '" + a->filter + "'");
      std::printf("%s: %zu golden image(s)\n", a->output.c_str(), n);
      return int(kOk);
    }
    size_t checked = 0;
    const auto bad = conform::check_golden(a->dir, &checked, terminal_progress());
    for (const auto& m : bad) std::printf("DIFFERS %s: %s\n", m.file.c_str(), m.problem.c_str());
    std::printf("%zu of %zu golden image(s) identical\n%s\n", checked - bad.size(), checked,
                bad.empty() ? "PASS" : "FAILURE");
    return int(bad.empty() ? kOk : kFailure);
  };
}

PVTC_COMMAND(golden, "golden", "Golden reference images of a suite: generate, or check this build against them", setup);

}  // namespace
}  // namespace pvtc::cli
