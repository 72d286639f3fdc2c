// pvtc verify: every checksum (header, index, each group) and every LZO stream of a container.
// Exit 0 when all is good, 2 when the container is damaged, 4 when the file is not a container at all.
#include <cstdio>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/progress_bar.h"
#include "container/json_report.h"
#include "container/verify.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::string file;
  bool json = false;
};

int run(const Args& a) {
  VerifyReport r = verify_container(a.file, a.json ? Progress{} : terminal_progress());
  const std::string verdict(verify_verdict(r));
  if (a.json) {
    std::printf("%s\n", verify_json(r, a.file).c_str());
  } else {
    for (const auto& p : r.problems) std::printf("%s: %s\n", a.file.c_str(), p.problem.c_str());
    if (r.header)
      std::printf("%s: %s, %u of %u groups good\n", a.file.c_str(), verdict.c_str(), r.groups_good, r.groups);
    else
      std::printf("%s: %s\n", a.file.c_str(), verdict.c_str());
  }
  switch (r.status) {
    case VerifyReport::Status::Ok:
      return kOk;
    case VerifyReport::Status::Damaged:
      return kFailure;
    case VerifyReport::Status::NotContainer:
      return kFileError;
  }
  return kInternal;
}

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("file", a->file, "Container file")->required();
  app.add_flag("--json", a->json, "Print the report as JSON");
  app.footer("Exit status: 0 all good, 2 damaged (every problem listed), 4 not a readable PVTC container.");
  return [a] { return run(*a); };
}

PVTC_COMMAND(verify, "verify", "Check a container's header, index, group checksums and LZO streams", setup);

}  // namespace
}  // namespace pvtc::cli
