// A stage of evolution, as configured in TOML (docs/config.md): every parameter of docs/protocol.md
// sections 1-7 has a key and a documented default. Parsing refuses unknown keys, wrong types
// and meaningless values, naming the key and its line.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/sim/evaluation_spec.h"
#include "engine/sim/physics_config.h"
#include "engine/util/config_schema.h"
#include "engine/util/named_enum.h"
#include "engine/util/status.h"

namespace forage {

#define FORAGE_SELECTION_METHODS(X) \
  X(kElite, "elite") X(kRoulette, "roulette") X(kTournament, "tournament")
FORAGE_NAMED_ENUM(SelectionMethod, uint8_t, FORAGE_SELECTION_METHODS)
inline std::string_view Name(SelectionMethod method) {
  return EnumName(method);
}

// A method's survivor slots: a share of the population (a TOML float, `elite = 0.04`), so that
// a population of any size keeps the same proportion, or an absolute count (an integer,
// `elite = 8`), kept whatever the size.
struct SelectionStep {
  SelectionMethod method = SelectionMethod::kElite;
  uint32_t slots = 0;                          // the count, when `share` is not set
  std::optional<double> share = std::nullopt;  // of the population, in [0, 1]
};

// What a generation does with a birth that fails the validity test (docs/protocol.md section 2).
// redraw: draw the birth again (a keyed redraw); the rejected draw is recorded.
// keep: keep it, scored 0 (engine 4 and before).
#define FORAGE_INVALID_POLICIES(X) X(kRedraw, "redraw") X(kKeep, "keep")
FORAGE_NAMED_ENUM(InvalidPolicy, uint8_t, FORAGE_INVALID_POLICIES)

struct ExperimentConfig {
  std::string name = "default";
  uint64_t seed = 1;  // root of every stream of the experiment; at most 2^63 - 1
  uint32_t repeats = 1;
  uint32_t generations = 40;
  std::string description = "built-in";  // the genome description: "built-in" or a file path

  uint32_t population = 200;
  uint64_t seed_organism = 0;  // 0: a random initial population; else clones of this organism
  // "key of STAGE" in the file: clones of that stage's key organism, resolved against the store
  // when the experiment starts (the resolved id is what the store keeps).
  std::string seed_key_of;

  // Used in this order; each fills its survivor slots (docs/protocol.md section 6): by default 20 %
  // of the population, 4 % elite and 16 % roulette (8 and 32 of the paper's 200).
  std::vector<SelectionStep> selection{{SelectionMethod::kElite, 0, 0.04},
                                       {SelectionMethod::kRoulette, 0, 0.16},
                                       {SelectionMethod::kTournament, 0, 0.0}};
  uint32_t tournament_size = 5;

  double clone_probability = 0.3;  // else a recombination of two survivors
  double graft_probability = 0.5;  // of recombinations, the share that are grafts
  InvalidPolicy invalid = InvalidPolicy::kRedraw;
  uint32_t max_redraws = 1000;  // draws for one slot before the run fails

  EvaluationSpec evaluation;  // its food_seed is drawn anew every generation
  PhysicsConfig physics;

  uint32_t survivors() const;
  // The selection steps with every share turned into slots for `population`.
  std::vector<SelectionStep> SurvivorSlots() const;
};

// Experiments stored by engine 4 and before ran another protocol: the first food placed at birth,
// a shuffle seed per simulation, invalid births kept. Reading such a stored config applies it.
void ApplyLegacyProtocol(ExperimentConfig& config, int stored_engine_version);

// Whether a config may name components (fitness, placement, sensors) that no loaded plugin
// registers: a store's reader shows a plugin's experiment without the plugin, and what
// simulates checks for the plugin first (RequirePlugins).
enum class ComponentNames { kMustBeRegistered, kMayBeAbsent };

// Parses TOML text; `source` names it in messages ("stage.toml:12: key 'selection.elite' ...").
Result<ExperimentConfig> ParseExperimentConfig(
    std::string_view text, std::string_view source,
    ComponentNames names = ComponentNames::kMustBeRegistered);

// Every key with its resolved value, in a fixed order: stored with every experiment and
// hashed, and itself a valid config that parses back to the same values.
std::string CanonicalConfigText(const ExperimentConfig& config);

// Semantic checks shared by the parser and command-line overrides.
Status ValidateConfig(const ExperimentConfig& config);

// A staged experiment (docs/config.md, "Staged experiments"): stages in order, each a stage
// config file; every stage after the first is seeded with the previous stage's key organism.
// The configuration keys, from the one table that parsing and the canonical text use too: in
// schema order, each with its type, default (as canonical TOML), range and meaning.
std::vector<ConfigKeyInfo> ConfigKeys();
// The same as a Markdown table (docs/config.md holds exactly this; a test compares them).
std::string ConfigKeysMarkdown();

// A config's `[plugins]` table: the files to load (relative to the config's folder) and
// whether plugins resolve before built-ins of the same name (run/plugin_loader.h).
struct PluginRequest {
  std::vector<std::string> load;
  bool first = false;
};
// Reads only `[plugins]` of a config, before the rest is parsed (the rest may name a plugin's
// components). A syntax error is left to ParseExperimentConfig, which reports its line.
Result<PluginRequest> ParsePluginRequest(std::string_view text, std::string_view source);

struct StagePlan {
  uint64_t validation_seed = 2012;
  struct Stage {
    std::string name;
    std::string config;  // path, relative to the plan file
  };
  std::vector<Stage> stages;
};
Result<StagePlan> ParseStagePlan(std::string_view text, std::string_view source);

// The built-in default (experiments/demo/default.toml, compiled in).
std::string_view default_config_text();

}  // namespace forage
