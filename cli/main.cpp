// pvtc: the command-line tool. Subcommands live in cli/cmd_*.cpp and register themselves.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <CLI/CLI.hpp>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "util/error.h"

namespace pvtc::cli {
std::vector<Command>& command_registry() {
  static std::vector<Command> registry;
  return registry;
}

namespace {
// "; did you mean 'render'?" for the command nearest to `word` (at most two edits away: a slip, not a guess),
// else nothing.
std::string did_you_mean(std::string_view word, const std::vector<Command>& commands) {
  const auto distance = [](std::string_view a, std::string_view b) {  // Levenshtein, one row at a time
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
      size_t diagonal = row[0];
      row[0] = i;
      for (size_t j = 1; j <= b.size(); ++j) {
        const size_t above = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
        diagonal = above;
      }
    }
    return row[b.size()];
  };
  const Command* best = nullptr;
  size_t best_distance = 3;
  for (const auto& c : commands)
    if (const size_t d = distance(word, c.name); d < best_distance) {
      best = &c;
      best_distance = d;
    }
  return best ? "; did you mean '" + best->name + "'?" : "";
}

// glibc maps every block of 128 KiB or more on its own and unmaps it when it is freed, and trims the heap's
// top past 128 KiB: each frame-sized buffer of a command (the empty-space planes, the image, the PNG
// encoder's state) would come in as fresh pages, each first touch a page fault. Kept in the heap, a buffer
// reuses the pages of one freed before it (measured: docs/bench-oneshot.md, "2026-12-22"). Blocks past
// 32 MiB (whole decoded volumes) are still mapped, and given back, one by one.
void keep_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

// A request field as the flag that sets it: "{raw_type}" is --raw-type, "{renderer=gl}" --renderer gl.
// The one field whose flag is not its name: encode's -f.
std::string as_flag(std::string_view field, std::string_view value) {
  std::string flag = field == "format" ? "-f" : "--" + std::string(field);
  for (char& c : flag)
    if (c == '_') c = '-';
  return value.empty() ? flag : flag + " " + std::string(value);
}

// The one place where an error a command threw becomes a message and an exit status.
int report_error(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const pvtc::FieldError& e) {  // a library's message, in the CLI's words (util/error.h)
    std::fprintf(stderr, "pvtc: error: %s\n", e.spelled(as_flag).c_str());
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
}  // namespace pvtc::cli

int main(int argc, char** argv) {
  using namespace pvtc::cli;
  keep_freed_memory();
  CLI::App app{
      "pvtc: animated volume compression (PVTC, E-PVTC), an OpenGL renderer and a bit-exact CPU "
      "reference to validate it.\nRun 'pvtc COMMAND --help' for a command's options.",
      "pvtc"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "pvtc " PVTC_VERSION);

  auto& registry = command_registry();
  std::sort(registry.begin(), registry.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  // Only the command named is given its options: building all of them was a large part of every start's
  // time between main() and the parsed command line. The words before the command can only be flags (--help,
  // --version), so the first other word names it; the other commands are there by name and summary, which
  // is what the top-level help lists.
  const auto named = std::find_if(argv + 1, argv + argc, [](const char* a) { return a[0] != '-'; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> actions;
  try {  // what a command's setup throws is reported like what its action throws
    for (const auto& cmd : registry) {
      CLI::App* sub = app.add_subcommand(cmd.name, cmd.summary);
      if (named != argv + argc && cmd.name == *named) actions.emplace_back(sub, cmd.setup(*sub));
    }
  } catch (...) {
    return report_error(std::current_exception());
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() != 0 && named != argv + argc &&
        actions.empty()) {  // CLI11 would say "a subcommand is required"
      std::fprintf(stderr, "pvtc: error: '%s' is not a command%s ('pvtc --help' lists them)\n", *named,
                   did_you_mean(*named, registry).c_str());
      return kUsage;
    }
    int rc = app.exit(e);
    return rc == 0 ? kOk : kUsage;
  }

  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
    return kUsage;
  } catch (...) {
    return report_error(std::current_exception());
  }
}
