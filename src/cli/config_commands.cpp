#include "cli/config_commands.h"

#include <cstdio>

#include "engine/evolve/experiment_config.h"

namespace forage::cli {

void AddConfigCommands(CLI::App& app, int* exit_code) {
  CLI::App* config = app.add_subcommand("config", "Stage configuration files");
  config->require_subcommand(1);
  CLI::App* keys = config->add_subcommand(
      "keys", "Every key a stage config may set: type, default, range, meaning (Markdown)");
  keys->callback([exit_code] {
    std::fputs(ConfigKeysMarkdown().c_str(), stdout);
    *exit_code = 0;
  });
}

}  // namespace forage::cli
