// forage: a deterministic, event-sourced evolution database for Sims-style foragers.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>

#include "cli/check_commands.h"
#include "cli/command_help.h"
#include "cli/config_commands.h"
#include "cli/eval_command.h"
#include "cli/export_command.h"
#include "cli/forage_commands.h"
#include "cli/genome_commands.h"
#include "cli/option_errors.h"
#include "cli/plugin_commands.h"
#include "cli/reading_commands.h"
#include "cli/serve_command.h"
#include "cli/store_commands.h"
#include "cli/tables_command.h"
#include "cli/watch_command.h"
#include "cli/world_commands.h"
#include "run/mpi_evaluator.h"

namespace {

// Rank 0 of an MPI job tells the other ranks to stop however the command ends.
struct MpiScope {
  ~MpiScope() { forage::run::StopMpi(); }
};

}  // namespace

int main(int argc, char** argv) {
  const forage::run::MpiWorld& mpi = forage::run::StartMpi(&argc, &argv);
  CLI::App app{"forage: evolve block creatures that forage, and keep every step of it"};
  app.set_version_flag("--version", "forage 0.1.0");
  app.require_subcommand(1);
  int exit_code = 0;
  if (!forage::cli::LoadPluginsFromArguments(argc, argv)) return 1;
  if (mpi.active && mpi.rank != 0) return forage::run::RunMpiWorker();
  MpiScope mpi_scope;
  forage::cli::AddPluginCommands(app, &exit_code);
  forage::cli::AddGenomeCommands(app, &exit_code);
  forage::cli::AddConfigCommands(app, &exit_code);
  forage::cli::AddEvalCommand(app, &exit_code);
  forage::cli::AddStoreCommands(app, &exit_code);
  forage::cli::AddReadingCommands(app, &exit_code);
  forage::cli::AddCheckCommands(app, &exit_code);
  forage::cli::AddWorldCommands(app, &exit_code);
  forage::cli::AddServeCommand(app, &exit_code);
  forage::cli::AddForagingCommands(app, &exit_code);
  forage::cli::AddWatchCommand(app, &exit_code);
  forage::cli::AddExportCommand(app, &exit_code);
  forage::cli::AddTablesCommand(app, &exit_code);
  forage::cli::NameValueTypes(app);
  exit_code = [&] {
    if (std::optional<int> done = forage::cli::HelpOrUnknownCommand(app, argc, argv)) return *done;
    if (std::optional<int> done = forage::cli::RefuseEmptyValues(app, argc, argv)) return *done;
    try {
      app.parse(argc, argv);
    } catch (const CLI::Success& e) {  // --help, --version
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      return forage::cli::ReportParseError(app, e, argc, argv);
    } catch (const std::exception& e) {
      // A last net, not a way to report errors: a value of an unexpected type in a tampered
      // store, or memory exhausted, ends with a message instead of an abort.
      std::fprintf(stderr, "forage: error: %s\n", e.what());
      return 1;
    }
    return exit_code;
  }();
  // What could not reach standard output (a full disk, /dev/full, a closed descriptor) is
  // an error, help and usage included: a result nobody received is not a success.
  std::cout.flush();
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
    std::fprintf(stderr, "forage: error: cannot write to standard output: %s\n",
                 errno != 0 ? std::strerror(errno) : "write failed");
    return 1;
  }
  return exit_code;
}
