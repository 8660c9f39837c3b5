// The options that say how one genome is evaluated (forage eval, forage watch): the food
// protocol, timers, fitness and description, parsed with messages that name the flag.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "engine/genome/description.h"
#include "engine/sim/evaluation_spec.h"
#include "engine/util/status.h"

namespace forage::cli {

struct SpecOptions {
  std::string seed = "0";
  std::string directions = "4";
  std::string foods = "3";
  std::string noise;
  bool random_placement = false;
  std::string food_distance = "10";
  std::string timer = "10";
  std::string radius = "2";
  std::string settle = "2";
  std::string fitness = "a";
  std::string description_file;
};

// Adds the options, in the help group "Evaluation".
void AddSpecOptions(CLI::App* command, SpecOptions& o);
// The first of those options the command line gave, if any ("--timer").
std::optional<std::string> SpecOptionGiven(const CLI::App& command);
Result<EvaluationSpec> BuildSpec(const SpecOptions& o);
// The description given, or the built-in one.
Result<Description> LoadDescription(const SpecOptions& o);

}  // namespace forage::cli
