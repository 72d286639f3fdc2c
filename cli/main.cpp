// pvtc: the command-line tool. Subcommands live in cli/cmd_*.cpp and register themselves.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>
#include <thread>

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

namespace {

#ifdef __SANITIZE_ADDRESS__
// LeakSanitizer's check at exit ptrace-attaches every task listed in /proc/self/task. A thread that
// pthread_join has already returned for can stay listed for a moment while the kernel finishes it, and
// attaching to it crashes LeakSanitizer's tracer ("Tracer caught signal 11": 7 to 10 of 10 threaded
// `pvtc play` runs right after the loaders were joined, none with 50 ms between). So sanitizer builds wait
// until the number of tasks has held still for 20 ms, 0.5 s at most (docs/robustness.md).
size_t task_count() {
  std::error_code ec;
  size_t n = 0;
  std::filesystem::directory_iterator it("/proc/self/task", ec), end;
  for (; !ec && it != end; it.increment(ec)) ++n;
  return n;
}

void let_joined_threads_finish() {
  size_t last = task_count();
  for (int i = 0; i < 25; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const size_t now = task_count();
    if (now == last) return;
    last = now;
  }
}
#endif

int run(int argc, char** argv) {
  using namespace pvtc::cli;
  CLI::App app{"pvtc: animated volume compression (PVTC, E-PVTC), an OpenGL renderer and a bit-exact CPU "
               "reference to validate it.\nRun 'pvtc COMMAND --help' for a command's options.",
               "pvtc"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "pvtc " PVTC_VERSION);

  auto& registry = command_registry();
  std::sort(registry.begin(), registry.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> actions;
  for (const auto& cmd : registry) {
    CLI::App* sub = app.add_subcommand(cmd.name, cmd.summary);
    actions.emplace_back(sub, cmd.setup(*sub));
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

}  // namespace

int main(int argc, char** argv) {
  const int rc = run(argc, argv);
#ifdef __SANITIZE_ADDRESS__
  let_joined_threads_finish();
#endif
  return rc;
}
