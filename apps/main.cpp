// gspm: photon mapping with a gradient-space-projection final gather.
// main only dispatches to the subcommands and turns errors into exit codes:
// 2 for bad input (one line naming the file and the field), 1 for failures.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "apps/command.hpp"
#include "engine/error.hpp"
#include "gather/cpu_isa.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "gspm — a photon-mapping global-illumination renderer whose final gather projects\n"
      "the scene onto the gradient space of the hemisphere (Yuksel) instead of casting rays.\n"
      "Run `gspm <command> --help` for the flags of a command."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "gspm 0.1.0");
  std::vector<gspm::app::Command> commands = {
      gspm::app::addRenderCommand(app),    gspm::app::addCompareCommand(app),
      gspm::app::addDiffCommand(app),      gspm::app::addStabilityCommand(app),
      gspm::app::addTablesCommand(app),    gspm::app::addBenchCommand(app),
      gspm::app::addReferenceCommand(app), gspm::app::addSweepCommand(app)};

  // The first argument that is not a flag names the command; CLI11 would
  // report an unknown one as "A subcommand is required".
  if (argc < 2 || argv[1][0] != '-') {
    const std::string first = argc < 2 ? "" : argv[1];
    std::string names;
    bool known = false;
    for (const auto& c : commands) {
      names += (names.empty() ? "" : ", ") + c.cli->get_name();
      known = known || c.cli->get_name() == first;
    }
    if (!known) {
      if (first.empty())
        std::fprintf(stderr, "gspm: a command is required (commands: %s; see gspm --help)\n",
                     names.c_str());
      else
        std::fprintf(stderr, "gspm: unknown command '%s' (commands: %s; see gspm --help)\n",
                     first.c_str(), names.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "gspm: %s (see gspm --help)\n", e.what());
    return 2;
  }
  // GSPM_ISA (gather/cpu_isa.hpp) checked before any work.
  try {
    gspm::checkIsaEnvironment();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gspm: %s\n", e.what());
    return 2;
  }
  try {
    for (const auto& c : commands)
      if (c.cli->parsed()) return c.run();
  } catch (const gspm::InputError& e) {
    std::fprintf(stderr, "gspm: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gspm: error: %s\n", e.what());
    return 1;
  }
  return 1;
}
