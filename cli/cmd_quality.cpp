// pvtc quality: voxel-level error of a container against the original animation (SPEC §9): per step and
// overall max abs error, RMSE and PSNR (peak 255), a summary per channel (steps held in R, G, B, which
// differ in endpoint precision, SPEC §4) and the flicker figure of the per-step PSNR.
#include <cmath>
#include <cstdio>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/progress_bar.h"
#include "codec/group_codec.h"
#include "codec/metrics.h"
#include "codec/profile.h"
#include "container/container.h"
#include "container/decode.h"
#include "container/quality.h"
#include "io/load.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::string input, original;
  std::string profile = "auto";
  bool no_ccc = false;
  bool json = false;
};

int run(const Args& a) {
  ContainerReader r = ContainerReader::open(a.input);
  const ContainerHeader& h = r.header();
  const DecodeOptions d = decode_options_for(h, a.profile, a.no_ccc);

  io::LoadOptions load;
  load.progress = terminal_progress();
  const Animation orig = io::load_animation(a.original, load);
  if (orig.extent != h.extent || orig.step_count() != h.steps) {
    std::fprintf(stderr, "pvtc: %s holds %s x %u steps, %s holds %s x %u steps\n", a.input.c_str(),
                 h.extent.to_string().c_str(), h.steps, a.original.c_str(), orig.extent.to_string().c_str(),
                 orig.step_count());
    return kSizeMismatch;
  }

  const ContainerQuality q = measure_quality(r, orig, d, terminal_progress());
  if (a.json) {
    std::printf("%s\n", quality_json(h, q, a.input, a.original).c_str());
    return kOk;
  }
  const uint32_t per_group = q.steps_per_group;
  const AnimationStats& st = q.stats;
  const ErrorStats* channel = q.channel;
  const char* names[3] = {"R", "G", "B"};
  std::printf("%s against %s: %s, profile %s%s\n", a.input.c_str(), a.original.c_str(),
              std::string(to_string(h.format)).c_str(), std::string(to_string(d.profile)).c_str(),
              h.format == Format::EPVTC
                  ? (d.apply_ccc ? (", CCC " + std::string(to_string(d.ccc))).c_str() : ", CCC not applied")
                  : "");
  std::printf("  %6s %4s %8s %9s %9s\n", "step", "ch", "max abs", "RMSE", "PSNR dB");
  for (uint32_t t = 0; t < st.steps.size(); ++t)
    std::printf("  %6u %4s %8d %9.4f %9.3f\n", t, per_group == 3 ? names[t % 3] : "-", st.steps[t].max_abs,
                st.steps[t].rmse(), st.steps[t].psnr());
  if (per_group == 3)
    for (int c = 0; c < 3; ++c)
      std::printf("  steps in %s: max abs %d, RMSE %.4f, PSNR %.3f dB\n", names[c], channel[c].max_abs,
                  channel[c].rmse(), channel[c].psnr());
  std::printf("  overall: max abs %d, RMSE %.4f, PSNR %.3f dB\n", st.overall.max_abs, st.overall.rmse(),
              st.overall.psnr());
  std::printf(
      "  flicker: per-step PSNR spread %.3f dB, standard deviation %.3f dB, jitter %.3f dB "
      "(RMS of PSNR_t - (PSNR_t-1 + PSNR_t+1)/2)\n",
      st.psnr_spread(), st.psnr_stddev(), st.psnr_jitter());
  return kOk;
}

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("input", a->input, "Container file (.pvtc)")->required();
  app.add_option("--original", a->original, "The original animation (any input 'pvtc encode' reads)")->required();
  app.add_option("--profile", a->profile,
                 "Decode profile: " + profile_names() + ", or auto (the one the file was encoded for)")
      ->capture_default_str();
  app.add_flag("--no-ccc", a->no_ccc, "E-PVTC: measure the plain colour channels, without the CCC correction");
  app.add_flag("--json", a->json, "Print the report as JSON");
  return [a] { return run(*a); };
}

PVTC_COMMAND(quality, "quality", "Voxel error of a container against the original: per step, per channel, flicker",
             setup);

}  // namespace
}  // namespace pvtc::cli
