// pvtc generate: the built-in synthetic data sets (data/generators/datasets.h) as NRRD files.
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/progress_bar.h"
#include "data/generators/datasets.h"
#include "data/generators/resample.h"
#include "io/load.h"
#include "io/options.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

struct Options {
  std::string name;
  std::string size;
  uint32_t steps = 0;
  uint64_t seed = 1;
  double scale = 1;
  bool keep_float = false;
  bool list = false;
  std::string output;
};

void print_list() {
  std::printf("%-15s %-12s %5s  %s\n", "data set", "size", "steps", "description");
  for (const auto& d : data::datasets())
    std::printf("%-15.*s %-12s %5u  %.*s\n", int(d.name.size()), d.name.data(), d.default_size.to_string().c_str(),
                d.default_steps, int(d.description.size()), d.description.data());
}

int run(const Options& o) {
  if (o.list) {
    print_list();
    return kOk;
  }
  if (o.name.empty()) throw UsageError("name a data set (pvtc generate --list shows them)");
  if (o.output.empty()) throw UsageError("give the output file with -o OUT.nrrd");
  const data::DatasetInfo* info = data::find_dataset(o.name);
  if (!info) throw UsageError("unknown data set '" + o.name + "' (pvtc generate --list shows them)");

  data::GenerateOptions g;
  if (!o.size.empty()) {
    g.size = io::parse_extent(o.size);
    if (!g.size) throw UsageError("--size '" + o.size + "' is not of the form XxYxZ (positive integers)");
  }
  if (o.steps > 0) g.steps = o.steps;
  g.seed = o.seed;
  g.progress = terminal_progress();
  const Extent3 generated = g.size.value_or(info->default_size);
  const Extent3 target = data::scaled_extent(generated, o.scale);  // validates --scale first

  auto start = std::chrono::steady_clock::now();
  FloatAnimation f = data::generate(o.name, g);
  std::string type;
  if (o.keep_float) {
    if (target != f.extent) f = data::resample(f, target, g.progress);
    io::save_nrrd(o.output, f);
    type = "float32";
  } else {
    Animation a = data::quantize_resampled(f, target, g.progress);
    io::save_nrrd(o.output, a);
    char buf[96];
    std::snprintf(buf, sizeof buf, "uint8 (range %.6g .. %.6g)", a.range.min, a.range.max);
    type = buf;
  }
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %s %s x %u steps, %s, seed %llu, %.1f s\n", o.output.c_str(), o.name.c_str(),
              target.to_string().c_str(), f.step_count(), type.c_str(), (unsigned long long)o.seed, seconds);
  return kOk;
}

std::function<int()> setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.footer(
      "Data sets (pvtc generate --list): vortex, jet, head, marschner-lobb. The output is a uint8 NRRD normalised "
      "linearly over the whole animation (the original range is recorded in the file), or with --float the float "
      "data, for the ideal renderer. --size generates at that size; --scale resamples the generated animation "
      "trilinearly (e.g. --scale 2 makes the thesis's 256^3 vortex and 208x258x258 jet).");
  app.add_option("NAME", o->name, "data set to generate");
  app.add_flag("--list", o->list, "list the data sets with their default sizes and steps");
  app.add_option("--size", o->size, "volume size XxYxZ (default: the data set's)");
  app.add_option("--steps", o->steps, "time steps (default: the data set's; static data sets repeat)")
      ->check(CLI::PositiveNumber);
  app.add_option("--seed", o->seed, "random seed (the same seed gives the same bytes)")->capture_default_str();
  app.add_option("--scale", o->scale, "resample the result by this factor per axis (trilinear)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_flag("--float", o->keep_float, "write float32 voxels instead of normalised uint8");
  app.add_option("-o,--output", o->output, "output NRRD file (written atomically)");
  return [o] { return run(*o); };
}

PVTC_COMMAND(generate, "generate", "Generate a built-in synthetic data set as NRRD", setup);

}  // namespace
}  // namespace pvtc::cli
