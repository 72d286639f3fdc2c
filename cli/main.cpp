// pvtc: the command-line tool. Subcommands live in cli/cmd_*.cpp and register themselves.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <new>

#include <CLI/CLI.hpp>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "util/error.h"

namespace pvtc::cli {
std::vector<Command>& command_registry() {
  static std::vector<Command> registry;
  return registry;
}
}  // namespace pvtc::cli

int main(int argc, char** argv) {
  using namespace pvtc::cli;
  CLI::App app{
      "pvtc: animated volume compression (PVTC, E-PVTC), an OpenGL renderer and a bit-exact CPU "
      "reference to validate it.\nRun 'pvtc COMMAND --help' for a command's options.",
      "pvtc"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "pvtc " PVTC_VERSION);

  auto& registry = command_registry();
  std::sort(registry.begin(), registry.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  // Only the command named is given its options: building all of them took half of the 1 ms between main()
  // and the parsed command line, at every start. The words before the command can only be flags (--help,
  // --version), so the first other word names it; the other commands are there by name and summary, which
  // is what the top-level help lists, and a word that names none is CLI11's error as before.
  const auto named = std::find_if(argv + 1, argv + argc, [](const char* a) { return a[0] != '-'; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> actions;
  for (const auto& cmd : registry) {
    CLI::App* sub = app.add_subcommand(cmd.name, cmd.summary);
    if (named != argv + argc && cmd.name == *named) actions.emplace_back(sub, cmd.setup(*sub));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? kOk : kUsage;
  }

  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
    return kUsage;
  } catch (const pvtc::UsageError& e) {
    std::fprintf(stderr, "pvtc: error: %s\n", e.what());
    return kUsage;
  } catch (const pvtc::FileError& e) {
    std::fprintf(stderr, "pvtc: error: %s\n", e.what());
    return kFileError;
  } catch (const pvtc::UnsupportedError& e) {
    std::fprintf(stderr, "pvtc: error: %s\n", e.what());
    return kUnsupported;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "pvtc: error: out of memory\n");
    return kInternal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pvtc: error: %s\n", e.what());
    return kInternal;
  }
}
