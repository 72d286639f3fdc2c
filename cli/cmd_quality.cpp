// pvtc quality: voxel-level error of a container against the original animation (SPEC §9): per step and
// overall max abs error, RMSE and PSNR (peak 255), a summary per channel (steps held in R, G, B, which
// differ in endpoint precision, SPEC §4) and the flicker figure of the per-step PSNR.
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/progress_bar.h"
#include "codec/group_codec.h"
#include "codec/metrics.h"
#include "container/container.h"
#include "container/decode.h"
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

// JSON has no infinity: identical data report a PSNR of null.
nlohmann::json psnr_json(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json stats_json(const ErrorStats& s) {
  return {{"max_abs", s.max_abs}, {"rmse", s.rmse()}, {"psnr", psnr_json(s.psnr())}, {"voxels", s.count}};
}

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

  const uint32_t per_group = format_info(h.format).steps_per_group;
  AnimationStats st;
  ErrorStats channel[3];
  const Progress progress = terminal_progress();
  for (uint32_t g = 0; g < r.group_count(); ++g) {
    const std::vector<uint8_t> payload = r.read_group(g);
    std::vector<std::vector<uint8_t>> steps;
    try {
      steps = decode_group(h.format, h.extent, payload, d);
    } catch (const std::invalid_argument& e) {
      throw FileError(a.input, "group " + std::to_string(g) + ": " + e.what());
    }
    for (uint32_t c = 0; c < per_group; ++c) {
      const uint32_t t = g * per_group + c;
      if (t >= h.steps) break;  // padding channels repeat the last step
      st.steps.push_back(compare_voxels(orig.step(t), steps[c]));
      st.overall += st.steps.back();
      channel[c] += st.steps.back();
    }
    report(progress, "comparing", g + 1, r.group_count());
  }

  const char* names[3] = {"R", "G", "B"};
  if (a.json) {
    nlohmann::json j;
    j["file"] = a.input;
    j["original"] = a.original;
    j["format"] = to_string(h.format);
    j["profile"] = to_string(d.profile);
    if (h.format == Format::EPVTC) j["ccc"] = d.apply_ccc ? std::string(to_string(d.ccc)) : std::string("none");
    j["overall"] = stats_json(st.overall);
    j["steps"] = nlohmann::json::array();
    for (uint32_t t = 0; t < st.steps.size(); ++t) {
      auto s = stats_json(st.steps[t]);
      s["step"] = t;
      if (per_group == 3) s["channel"] = names[t % 3];
      j["steps"].push_back(s);
    }
    if (per_group == 3)
      for (int c = 0; c < 3; ++c) j["channels"][names[c]] = stats_json(channel[c]);
    j["flicker"] = {{"psnr_spread_db", st.psnr_spread()},
                    {"psnr_stddev_db", st.psnr_stddev()},
                    {"psnr_jitter_db", st.psnr_jitter()}};
    std::printf("%s\n", j.dump(2).c_str());
    return kOk;
  }
  std::printf("%s against %s: %s, profile %s%s\n", a.input.c_str(), a.original.c_str(),
              std::string(to_string(h.format)).c_str(), std::string(to_string(d.profile)).c_str(),
              h.format == Format::EPVTC ? (d.apply_ccc ? (", CCC " + std::string(to_string(d.ccc))).c_str()
                                                       : ", CCC not applied")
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
  std::printf("  flicker: per-step PSNR spread %.3f dB, standard deviation %.3f dB, jitter %.3f dB "
              "(RMS of PSNR_t - (PSNR_t-1 + PSNR_t+1)/2)\n",
              st.psnr_spread(), st.psnr_stddev(), st.psnr_jitter());
  return kOk;
}

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("input", a->input, "Container file (.pvtc)")->required();
  app.add_option("--original", a->original, "The original animation (any input 'pvtc encode' reads)")->required();
  app.add_option("--profile", a->profile,
                 "Decode profile: ideal, llvmpipe, nvidia, amd, intel, or auto (the one the file was encoded for)")
      ->capture_default_str();
  app.add_flag("--no-ccc", a->no_ccc, "E-PVTC: measure the plain colour channels, without the CCC correction");
  app.add_flag("--json", a->json, "Print the report as JSON");
  return [a] { return run(*a); };
}

PVTC_COMMAND(quality, "quality", "Voxel error of a container against the original: per step, per channel, flicker",
             setup);

}  // namespace
}  // namespace pvtc::cli
