// Subcommands register themselves: each cli/cmd_*.cpp defines one with PVTC_COMMAND, so adding a
// command touches no shared file. main.cpp builds the CLI11 app from the registry, sorted by name.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace pvtc::cli {

// Adds the command's options to `app` and returns the action to run once parsing succeeded. The action
// returns an ExitStatus; errors are thrown (pvtc::FileError, UsageError, UnsupportedError) and mapped
// to statuses in one place.
using CommandSetup = std::function<std::function<int()>(CLI::App& app)>;

struct Command {
  std::string name;
  std::string summary;
  CommandSetup setup;
};

std::vector<Command>& command_registry();

struct CommandRegistration {
  CommandRegistration(std::string name, std::string summary, CommandSetup setup) {
    command_registry().push_back({std::move(name), std::move(summary), std::move(setup)});
  }
};

#define PVTC_COMMAND(ident, name, summary, setup) \
  static const ::pvtc::cli::CommandRegistration pvtc_command_##ident { name, summary, setup }

}  // namespace pvtc::cli
