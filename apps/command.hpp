// How gspm's subcommands plug into main: each adds its flags to the CLI11 app
// and returns the function that runs it once the flags are parsed.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace gspm::app {

struct Command {
  CLI::App* cli = nullptr;
  std::function<int()> run;  // returns the process exit code
};

Command addRenderCommand(CLI::App& app);
Command addCompareCommand(CLI::App& app);
Command addDiffCommand(CLI::App& app);
Command addStabilityCommand(CLI::App& app);
Command addTablesCommand(CLI::App& app);
Command addBenchCommand(CLI::App& app);  // gspm bench gather
Command addSweepCommand(CLI::App& app);  // error against time over settings
Command addReferenceCommand(CLI::App& app);

}  // namespace gspm::app
