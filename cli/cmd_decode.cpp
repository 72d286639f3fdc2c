// pvtc decode: a container's groups decoded under a decode profile (SPEC §3) and written as NRRD;
// E-PVTC values are CCC-corrected with the formula recorded in the file unless --no-ccc.
#include <cstdio>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/progress_bar.h"
#include "codec/group_codec.h"
#include "codec/profile.h"
#include "container/container.h"
#include "container/decode.h"
#include "io/load.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::string input, output;
  std::string profile = "auto";
  bool no_ccc = false;
};

int run(const Args& a) {
  ContainerReader r = ContainerReader::open(a.input);
  const ContainerHeader& h = r.header();
  const DecodeOptions d = decode_options_for(h, a.profile, a.no_ccc);
  // A group at a time, written as it is decoded.
  const StepSource decoded = decoded_steps(r, d);
  const Progress progress = terminal_progress();
  io::save_nrrd(a.output, StepSource{decoded.extent, decoded.spacing, decoded.range, decoded.steps, [&](uint32_t t) {
                                       report(progress, "decoding", t + 1, decoded.steps);
                                       return decoded.read(t);
                                     }});
  std::printf("%s: %u steps of %s decoded under the %s profile%s\n", a.output.c_str(), decoded.steps,
              h.extent.to_string().c_str(), std::string(to_string(d.profile)).c_str(),
              h.format == Format::EPVTC
                  ? (d.apply_ccc ? (", CCC " + std::string(to_string(d.ccc))).c_str() : ", CCC not applied")
                  : "");
  return kOk;
}

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("input", a->input, "Container file (.pvtc)")->required();
  app.add_option("-o,--output", a->output, "Output NRRD (3D for one step, 4D with time slowest)")->required();
  app.add_option("--profile", a->profile,
                 "Decode profile: " + profile_names() + ", or auto (the one the file was encoded for)")
      ->capture_default_str();
  app.add_flag("--no-ccc", a->no_ccc, "E-PVTC: write the plain colour channels, without the CCC correction");
  return [a] { return run(*a); };
}

PVTC_COMMAND(decode, "decode", "Decode a container to NRRD under a decode profile (E-PVTC corrected)", setup);

}  // namespace
}  // namespace pvtc::cli
