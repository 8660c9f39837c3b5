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
// A stored organism's protocol with the options the command line gave laid over it (the rest,
// first-food anchor, shuffle scope and sensors among them, stay as stored); the flags that
// changed something, space-separated, in `changed`. --description is refused: a stored
// organism grows under its experiment's description.
Result<EvaluationSpec> OverrideSpec(const CLI::App& command, const SpecOptions& o,
                                    EvaluationSpec stored, std::string* changed);
// The protocol in one line: "4 directions x 3 foods at 10 m (noise 0.001), timer 10 s, ...".
std::string DescribeProtocol(const EvaluationSpec& spec);
// The description given, or the built-in one.
Result<Description> LoadDescription(const SpecOptions& o);

}  // namespace forage::cli
