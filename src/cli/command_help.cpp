#include "cli/command_help.h"

#include "cli/manual_page.h"

#include "cli/option_errors.h"
#include "engine/util/text_checks.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace forage::cli {
namespace {

// By option name; a name takes the same kind of value in every command.
const std::map<std::string, std::string>& ValueTypes() {
  static const std::map<std::string, std::string> types = {{"--threads", "INT"},
                                                           {"--seed", "INT"},
                                                           {"--repeats", "INT"},
                                                           {"--generations", "INT"},
                                                           {"--population", "INT"},
                                                           {"--replay", "INT"},
                                                           {"--resolution", "INT"},
                                                           {"--foods", "INT"},
                                                           {"--trials", "INT"},
                                                           {"--gen", "INT"},
                                                           {"--generation", "INT"},
                                                           {"--validation-seed", "INT"},
                                                           {"--directions", "INT"},
                                                           {"--timer", "SECONDS"},
                                                           {"--settle", "SECONDS"},
                                                           {"--time-limit", "SECONDS"},
                                                           {"--radius", "METRES"},
                                                           {"--food-distance", "METRES"},
                                                           {"--noise", "FRACTION"},
                                                           {"--scale", "M/S"},
                                                           {"--conditional", "X,Y"},
                                                           {"--run", "RUN_ID"},
                                                           {"--organism", "ORGANISM_ID"},
                                                           {"--stage", "ID|NAME"},
                                                           {"ID", "ORGANISM_ID"},
                                                           {"RUN", "RUN_ID"},
                                                           {"TARGET", "ORGANISM_ID|FILE"},
                                                           {"--fitness", "NAME"},
                                                           {"--format", "alife|newick"},
                                                           {"--db", "FILE"},
                                                           {"--out", "FILE"},
                                                           {"--config", "FILE"},
                                                           {"--plot", "FILE"},
                                                           {"--trace", "FILE"},
                                                           {"--description", "FILE"},
                                                           {"--sim", "INT"},
                                                           {"--data", "FILE"},
                                                           {"--ablation", "zero|frozen|decoy"},
                                                           {"--seeds", "A-B"},
                                                           {"--size", "WxH"},
                                                           {"--dpi", "INT"}};
  return types;
}

void NameIn(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_size() == 0) continue;  // a flag takes no value
    const std::vector<std::string>& long_names = option->get_lnames();
    const std::string key = !long_names.empty()        ? "--" + long_names[0]
                            : option->get_positional() ? option->get_name()
                                                       : std::string();
    if (auto it = ValueTypes().find(key); it != ValueTypes().end()) option->type_name(it->second);
  }
  for (CLI::App* sub : app.get_subcommands({})) NameIn(*sub);
}

void PrintCommands(CLI::App& app) {
  std::printf("forage: evolve block creatures that forage, and keep every step of it\n\n");
  std::printf("Usage: forage COMMAND [OPTIONS]    (forage help COMMAND, or COMMAND --help)\n\n");
  std::printf("Commands:\n");
  for (const CLI::App* sub : app.get_subcommands({})) {
    std::printf("  %-13s %s\n", sub->get_name().c_str(), sub->get_description().c_str());
  }
  std::printf(
      "\nA first session: forage evolve (a short built-in demo), then forage history --run 1\n");
}

}  // namespace

void NameValueTypes(CLI::App& app) {
  NameIn(app);
}

std::optional<int> HelpOrUnknownCommand(CLI::App& app, int argc, char** argv) {
  if (argc < 2) {
    PrintCommands(app);
    return 0;
  }
  const std::string first = argv[1];
  if (first == "help") {
    if (argc == 2) {
      PrintCommands(app);
      return 0;
    }
    if (argc == 3 && std::string(argv[2]) == "--roff") {  // how the man page is made
      std::printf("%s", RoffCommands(app).c_str());
      return 0;
    }
    CLI::App* command = &app;
    std::string path;
    for (int i = 2; i < argc; ++i) {
      CLI::App* sub = nullptr;
      try {
        sub = command->get_subcommand(argv[i]);
      } catch (const CLI::OptionNotFound&) {
        sub = nullptr;
      }
      if (sub == nullptr) {
        std::fprintf(stderr, "forage: error: '%s%s' is not a command; 'forage help' lists them\n",
                     EscapeControl(path).c_str(), EscapeControl(argv[i]).c_str());
        return 1;
      }
      path += std::string(argv[i]) + " ";
      command = sub;
    }
    // CLI11 names only the last word in the usage line; the user typed the whole path.
    std::string text = command->help();
    const std::string usage = "Usage: " + command->get_name() + " ";
    if (size_t at = text.find(usage); at != std::string::npos)
      text.replace(at, usage.size(), "Usage: forage " + path);
    std::printf("%s", text.c_str());
    return 0;
  }
  if (first.empty() || first[0] == '-') return std::nullopt;  // --help, --version, --plugin
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == first) return std::nullopt;
  }
  std::string nearest;
  size_t best = 3;  // suggest only near misses
  for (const CLI::App* sub : app.get_subcommands({})) {
    const size_t d = EditDistance(first, sub->get_name());
    if (d < best) {
      best = d;
      nearest = sub->get_name();
    }
  }
  std::fprintf(stderr, "forage: error: '%s' is not a command%s; 'forage help' lists them\n",
               EscapeControl(first).c_str(),
               nearest.empty() ? "" : (" (did you mean '" + nearest + "'?)").c_str());
  return 1;
}

}  // namespace forage::cli
