#include "cli/plugin_commands.h"

#include <cstdio>
#include <string>
#include <vector>

#include "engine/brain/controller.h"
#include "engine/fitness/fitness_function.h"
#include "engine/sim/evaluator.h"
#include "engine/sim/food_placement.h"
#include "engine/sim/sensor_set.h"
#include "engine/util/text_checks.h"
#include "run/plugin_loader.h"

namespace forage::cli {

bool LoadPluginsFromArguments(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    std::string path;
    if (arg == "--plugin") {
      if (i + 1 >= argc) return true;  // CLI11 reports the missing value
      path = argv[++i];
    } else if (arg.rfind("--plugin=", 0) == 0) {
      path = arg.substr(9);
    } else if (!arg.empty() && arg[0] != '-') {
      break;  // the command: what follows is its own
    } else {
      continue;
    }
    if (Result<run::LoadedPlugin> p = run::LoadPlugin(path); !p.ok()) {
      std::fprintf(stderr, "forage: error: %s\n", p.status().message().c_str());
      return false;
    }
  }
  return true;
}

void AddPluginCommands(CLI::App& app, int* exit_code) {
  static std::vector<std::string> files;  // loaded already, by LoadPluginsFromArguments
  app.add_option("--plugin", files,
                 "Load a plugin (a shared library, include/forage/plugin.h) before the command; "
                 "repeatable")
      ->type_name("FILE.so");
  CLI::App* cmd = app.add_subcommand(
      "plugins",
      "Every registered component (controllers, sensor sets, fitness functions, food "
      "placements, evaluators) and where it comes from");
  cmd->callback([exit_code] {
    const auto row = [](const char* kind, const std::string& name, const std::string& origin,
                        const std::string& description) {
      std::printf("%-10s  %-14s  %-44s  %s\n", kind, name.c_str(), origin.c_str(),
                  description.c_str());
    };
    const auto rows = [&](const char* kind, const auto& registry) {
      for (const auto* e : registry.All()) row(kind, e->name, e->origin, e->description);
    };
    row("kind", "name", "origin", "description");
    rows("controller", Controllers());
    rows("sensors", SensorSets());
    rows("fitness", FitnessFunctions());
    rows("placement", FoodPlacements());
    rows("evaluator", Evaluators());
    for (const run::LoadedPlugin& p : run::LoadedPlugins()) {
      std::printf("plugin %s %s: %s (file hash %s)\n", p.name.c_str(), p.version.c_str(),
                  EscapeControl(p.path).c_str(), p.file_hash.c_str());
    }
    *exit_code = 0;
  });
}

}  // namespace forage::cli
