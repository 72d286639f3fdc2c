// pvtc merge: the part files of `pvtc encode --part K/N` joined into the container one encode would have
// written (container/part.h).
#include <cstdio>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/progress_bar.h"
#include "container/container.h"
#include "container/part.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::vector<std::string> parts;
  std::string output;
};

int run(const Args& a) {
  std::vector<std::filesystem::path> parts(a.parts.begin(), a.parts.end());
  for (const auto& p : parts) {
    std::error_code ec;
    if (std::filesystem::equivalent(p, a.output, ec))
      throw UsageError("the output " + a.output + " is one of the parts; choose another name");
  }
  merge_parts(parts, a.output, terminal_progress());
  ContainerReader written = ContainerReader::open(a.output);
  std::printf("%s: %zu parts, %s %s, %u steps in %u groups, %llu bytes\n", a.output.c_str(), parts.size(),
              std::string(to_string(written.header().format)).c_str(), written.header().extent.to_string().c_str(),
              written.header().steps, written.group_count(), (unsigned long long)written.file_size());
  return kOk;
}

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("parts", a->parts, "The part files of one encode (pvtc encode --part K/N), in any order")->required();
  app.add_option("-o,--output", a->output, "Output container (.pvtc), written atomically")->required();
  app.footer(
      "Refuses a missing, duplicate or damaged part, and parts of another input or of an encode with other "
      "options, naming the part. The result is byte-identical to encoding in one process (docs/importers.md, "
      "\"Encoding in parts\").");
  return [a] { return run(*a); };
}

PVTC_COMMAND(merge, "merge", "Join the part files of pvtc encode --part K/N into one container", setup);

}  // namespace
}  // namespace pvtc::cli
