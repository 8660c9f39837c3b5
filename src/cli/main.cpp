// forage: a deterministic, event-sourced evolution database for Sims-style foragers.
#include <CLI/CLI.hpp>

#include "cli/eval_command.h"
#include "cli/forage_commands.h"
#include "cli/genome_commands.h"
#include "cli/store_commands.h"

int main(int argc, char** argv) {
  CLI::App app{"forage: evolve block creatures that forage, and keep every step of it"};
  app.set_version_flag("--version", "forage 0.1.0");
  app.require_subcommand(1);
  int exit_code = 0;
  forage::cli::AddGenomeCommands(app, &exit_code);
  forage::cli::AddEvalCommand(app, &exit_code);
  forage::cli::AddStoreCommands(app, &exit_code);
  forage::cli::AddForagingCommands(app, &exit_code);
  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
