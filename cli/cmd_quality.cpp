// pvtc quality: voxel-level error of one or more containers against the original animation (SPEC §9): per
// step and overall max abs error, RMSE and PSNR (peak 255), a summary per channel (steps held in R, G, B,
// which differ in endpoint precision, SPEC §4) and the flicker figure of the per-step PSNR; --plot draws the
// per-step PSNR and the flicker of every container on one figure (data/plots/quality_plot.py).
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/progress_bar.h"
#include "codec/group_codec.h"
#include "codec/metrics.h"
#include "codec/profile.h"
#include "compare/image_io.h"
#include "container/container.h"
#include "container/decode.h"
#include "container/quality.h"
#include "io/animation_stream.h"
#include "io/load.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::vector<std::string> inputs;
  std::string original, plot;
  std::string profile = "auto";
  bool no_ccc = false;
  bool json = false;
};

// The plotting script (data/plots/quality_plot.py): $PVTC_PLOT_DIR, else the source tree's, else the copy
// installed beside the tool (PREFIX/bin/pvtc -> PREFIX/share/pvtc/plots), as the suites are found.
std::filesystem::path plot_script() {
  namespace fs = std::filesystem;
  if (const char* d = std::getenv("PVTC_PLOT_DIR"); d && *d) return fs::path(d) / "quality_plot.py";
  if (fs::exists(fs::path(PVTC_PLOT_DIR) / "quality_plot.py")) return fs::path(PVTC_PLOT_DIR) / "quality_plot.py";
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return (ec ? fs::path(PVTC_PLOT_DIR) : exe.parent_path().parent_path() / "share" / "pvtc" / "plots") /
         "quality_plot.py";
}

// Several reports as one JSON list (what --json prints for several containers, and what --plot draws).
std::string report_list(const std::vector<std::string>& reports) {
  std::string list = "[";
  for (size_t i = 0; i < reports.size(); ++i) list += (i ? ",\n" : "\n") + reports[i];
  return list + "\n]\n";
}

// Draws the reports with matplotlib (Debian's python3-matplotlib, through /usr/bin/python3 or $PVTC_PYTHON),
// handing it the list on its standard input: the figure goes to a temporary name beside `out` and is renamed
// once complete. UnsupportedError (exit 5) without python3 or matplotlib, naming them.
void plot(const std::vector<std::string>& reports, const std::string& out) {
  namespace fs = std::filesystem;
  const fs::path script = plot_script();
  if (!fs::exists(script)) throw UnsupportedError("--plot: the plotting script " + script.string() + " is missing");
  const char* env = std::getenv("PVTC_PYTHON");
  const std::string python = env && *env ? env : "/usr/bin/python3";
  const fs::path target = fs::absolute(out);
  const fs::path partial =
      target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(getpid()) + ".png");
  const std::string list = report_list(reports);
  int in[2];
  if (pipe(in) != 0) throw UnsupportedError("--plot: cannot make a pipe to " + python);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, in[1]);
  const std::string s = script.string(), p = partial.string();
  char dash[] = "-";
  char* argv[] = {const_cast<char*>(python.c_str()), const_cast<char*>(s.c_str()), dash, const_cast<char*>(p.c_str()),
                  nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, python.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  close(in[0]);
  if (spawned != 0) {
    close(in[1]);
    throw UnsupportedError("--plot needs " + python + " with matplotlib (Debian: python3-matplotlib)");
  }
  // A script that dies early closes the pipe: the write fails (EPIPE, SIGPIPE ignored) and the exit says why.
  const auto old = signal(SIGPIPE, SIG_IGN);
  for (size_t done = 0; done < list.size();) {
    const ssize_t n = write(in[1], list.data() + done, list.size() - done);
    if (n <= 0) break;
    done += size_t(n);
  }
  close(in[1]);
  signal(SIGPIPE, old);
  int status = 0;
  waitpid(pid, &status, 0);
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(partial)) {
    fs::remove(partial, ec);
    throw UnsupportedError("--plot: " + python + " " + s + " failed (exit " +
                           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)) +
                           "): it needs matplotlib (Debian: python3-matplotlib)");
  }
  fs::rename(partial, target, ec);
  if (ec) {
    fs::remove(partial, ec);
    throw FileError(out, "cannot be written: " + ec.message());
  }
}

void print_text(const ContainerHeader& h, const ContainerQuality& q, const DecodeOptions& d, const std::string& input,
                const std::string& original) {
  const uint32_t per_group = q.steps_per_group;
  const AnimationStats& st = q.stats;
  const ErrorStats* channel = q.channel;
  const char* names[4] = {"R", "G", "B", "A"};
  std::printf("%s against %s: %s, profile %s%s\n", input.c_str(), original.c_str(),
              std::string(to_string(h.format)).c_str(), std::string(to_string(d.profile)).c_str(),
              h.format == Format::EPVTC
                  ? (d.apply_ccc ? (", CCC " + std::string(to_string(d.ccc))).c_str() : ", CCC not applied")
                  : "");
  std::printf("  %6s %4s %8s %9s %9s\n", "step", "ch", "max abs", "RMSE", "PSNR dB");
  for (uint32_t t = 0; t < st.steps.size(); ++t)
    std::printf("  %6u %4s %8d %9.4f %9.3f\n", t, per_group >= 3 ? names[t % per_group] : "-", st.steps[t].max_abs,
                st.steps[t].rmse(), st.steps[t].psnr());
  if (per_group >= 3)
    for (uint32_t c = 0; c < per_group; ++c)
      std::printf("  steps in %s: max abs %d, RMSE %.4f, PSNR %.3f dB\n", names[c], channel[c].max_abs,
                  channel[c].rmse(), channel[c].psnr());
  std::printf("  overall: max abs %d, RMSE %.4f, PSNR %.3f dB\n", st.overall.max_abs, st.overall.rmse(),
              st.overall.psnr());
  std::printf(
      "  flicker: per-step PSNR spread %.3f dB, standard deviation %.3f dB, jitter %.3f dB "
      "(RMS of PSNR_t - (PSNR_t-1 + PSNR_t+1)/2)\n",
      st.psnr_spread(), st.psnr_stddev(), st.psnr_jitter());
}

int run(const Args& a) {
  if (!a.plot.empty()) compare::check_image_output(a.plot);  // before the work, not after it
  io::LoadOptions load;
  load.progress = terminal_progress();
  // Streamed: each container is compared a step at a time (after the range pass), re-reading the original.
  io::AnimationStream stream = io::AnimationStream::open(a.original, load);
  const StepSource orig{stream.extent(), stream.spacing(), stream.range(), stream.step_count(),
                        [&](uint32_t t) { return stream.step(t); }};
  std::vector<std::string> reports;
  for (size_t i = 0; i < a.inputs.size(); ++i) {
    const std::string& input = a.inputs[i];
    ContainerReader r = ContainerReader::open(input);
    const ContainerHeader& h = r.header();
    const DecodeOptions d = decode_options_for(h, a.profile, a.no_ccc);
    if (orig.extent != h.extent || orig.steps != h.steps) {
      std::fprintf(stderr, "pvtc: %s holds %s x %u steps, %s holds %s x %u steps\n", input.c_str(),
                   h.extent.to_string().c_str(), h.steps, a.original.c_str(), orig.extent.to_string().c_str(),
                   orig.steps);
      return kSizeMismatch;
    }
    const ContainerQuality q = measure_quality(r, orig, d, terminal_progress());
    reports.push_back(quality_json(h, q, input, a.original));
    if (!a.json) {
      if (i) std::printf("\n");
      print_text(h, q, d, input, a.original);
    }
  }
  if (a.json)  // one report as before; several as a list
    std::printf("%s", reports.size() == 1 ? (reports[0] + "\n").c_str() : report_list(reports).c_str());
  if (!a.plot.empty()) {
    plot(reports, a.plot);
    std::fprintf(stderr, "%s: per-step PSNR and flicker of %zu container(s)\n", a.plot.c_str(), reports.size());
  }
  return kOk;
}

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("input", a->inputs, "Container files (.pvtc) of the same animation, compared one after another")
      ->required();
  app.add_option("--original", a->original, "The original animation (any input 'pvtc encode' reads)")->required();
  app.add_option("--profile", a->profile,
                 "Decode profile: " + profile_names() + ", or auto (the one the file was encoded for)")
      ->capture_default_str();
  app.add_flag("--no-ccc", a->no_ccc, "E-PVTC: measure the plain colour channels, without the CCC correction");
  app.add_flag("--json", a->json, "Print the report as JSON (several containers: a list of reports)");
  app.add_option("--plot", a->plot,
                 "Also draw the per-step PSNR of every container, each step in its channel's colour with the groups "
                 "marked, and the flicker, into this PNG (matplotlib through /usr/bin/python3, or $PVTC_PYTHON)");
  return [a] { return run(*a); };
}

PVTC_COMMAND(quality, "quality",
             "Voxel error of containers against the original: per step, per channel, flicker; --plot draws them",
             setup);

}  // namespace
}  // namespace pvtc::cli
