#include "engine/evolve/experiment_config.h"
#include "engine/fitness/fitness_function.h"
#include "engine/sim/food_placement.h"
#include "engine/sim/physics_keys.h"
#include "engine/sim/sensor_set.h"

#include "engine/util/text_checks.h"

#include "engine/util/toml_text.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "engine/util/number_format.h"

namespace forage {

using toml_text::Quoted;
using toml_text::RealText;
using toml_text::TypeError;
using toml_text::Where;

std::vector<SelectionStep> ExperimentConfig::SurvivorSlots() const {
  // Shares become slots by largest remainder: the shares' total, rounded, is split so that
  // each gets its share's floor and the largest fractions (ties: the earlier method) one more.
  std::vector<SelectionStep> steps = selection;
  const auto n = static_cast<double>(population);
  double share_total = 0;
  for (const SelectionStep& s : steps) share_total += s.share.value_or(0.0);
  auto to_fill = static_cast<int64_t>(std::floor(share_total * n + 0.5));
  std::vector<std::pair<double, size_t>> remainders;
  for (size_t i = 0; i < steps.size(); ++i) {
    if (!steps[i].share) continue;
    const double exact = *steps[i].share * n;
    steps[i].slots = static_cast<uint32_t>(std::floor(exact));
    to_fill -= steps[i].slots;
    remainders.push_back({exact - std::floor(exact), i});
  }
  std::stable_sort(remainders.begin(), remainders.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (size_t k = 0; to_fill > 0 && k < remainders.size(); ++k, --to_fill) {
    ++steps[remainders[k].second].slots;
  }
  return steps;
}

uint32_t ExperimentConfig::survivors() const {
  uint32_t total = 0;
  for (const SelectionStep& s : SurvivorSlots()) total += s.slots;
  return total;
}

namespace {

// Set while a config is parsed with ComponentNames::kMayBeAbsent (this thread only).
thread_local bool absent_components_allowed = false;

using C = ExperimentConfig;
using Key = ConfigKey<ExperimentConfig>;
using config_keys::Enumerated;
using config_keys::Integer;
using config_keys::Number;
using config_keys::UnlessDefault;
using config_keys::With;

template <auto Field>
using Evaluation = Nested<&C::evaluation, Field>;

// A key whose reading is its own: with its type, range, meaning and writer.
Key Custom(std::string name, std::function<Status(const toml::node&, C&, const std::string&)> read,
           std::string type, std::string range, std::string doc,
           std::function<std::optional<std::string>(const C&)> write) {
  Key key{std::move(name), std::move(read)};
  key.type = std::move(type);
  key.range = std::move(range);
  key.doc = std::move(doc);
  key.write = std::move(write);
  return key;
}

// A string key naming a registered component (built-in or a loaded plugin's).
template <typename T, typename F>
Key Component(std::string name, std::string noun, const Registry<T>& registry, F field,
              bool plugins_add = true) {
  Key key{
      name, [=, &registry](const toml::node& n, C& c, const std::string& where) -> Status {
        const auto v = n.value_exact<std::string>();
        if (!v) return TypeError(where, "a string", n);
        if (registry.Find(*v) == nullptr && !(absent_components_allowed && IsComponentName(*v))) {
          return Status::InvalidInput(
              where + ": unknown " + noun + " '" + *v + "' (expected " + registry.Names() +
              (plugins_add ? ", or a plugin's: load it with --plugin or [plugins] load, and "
                             "forage plugins lists them)"
                           : ")"));
        }
        std::invoke(field, c) = *v;
        return Status::Ok();
      }};
  key.type = "string";
  key.range = "a registered " + noun + " (forage plugins lists them)";
  key.write = [field](const C& c) -> std::optional<std::string> {
    return Quoted(std::invoke(field, c));
  };
  return key;
}

Key SelectionSlots(std::string name, SelectionMethod method) {
  Key key{name, [=](const toml::node& n, C& c, const std::string& where) -> Status {
            if (const auto share = n.value_exact<double>()) {
              if (!(*share >= 0.0 && *share <= 1.0)) {
                return Status::InvalidInput(where + ": " + FormatDouble(*share) +
                                            " is outside [0, 1] (a share of the population; "
                                            "write an integer for a count)");
              }
              for (SelectionStep& s : c.selection) {
                if (s.method == method) s.share = *share;
              }
              return Status::Ok();
            }
            const auto v = n.value_exact<int64_t>();
            if (!v) return TypeError(where, "a share of the population (0.04) or a count (8)", n);
            if (*v < 0 || *v > 1000000) {
              return Status::InvalidInput(where + ": " + std::to_string(*v) +
                                          " is outside [0, 1000000]");
            }
            for (SelectionStep& s : c.selection) {
              if (s.method == method) {
                s.slots = static_cast<uint32_t>(*v);
                s.share.reset();
              }
            }
            return Status::Ok();
          }};
  key.type = "number or integer";
  key.range = "a share [0, 1] (a float) or a count [0, 1000000] (an integer)";
  // A share is written as a float, a count as an integer, so that the text parses back to
  // the same kind; a method not in selection.order is not written.
  key.write = [method](const C& c) -> std::optional<std::string> {
    for (const SelectionStep& step : c.selection) {
      if (step.method == method)
        return step.share ? RealText(*step.share) : std::to_string(step.slots);
    }
    return std::nullopt;
  };
  return key;
}

Status ReadSeedOrganism(const toml::node& n, C& c, const std::string& where) {
  if (const auto text = n.value_exact<std::string>()) {
    if (*text == "random") {
      c.seed_organism = 0;
      return Status::Ok();
    }
    if (text->rfind("key of ", 0) == 0 && text->size() > 7) {
      c.seed_key_of = text->substr(7);
      return Status::Ok();
    }
    return Status::InvalidInput(
        where + ": expected an organism id, \"random\" or \"key of STAGE\", found \"" + *text +
        "\"");
  }
  const auto v = n.value_exact<int64_t>();
  if (!v) return TypeError(where, "an organism id, \"random\" or \"key of STAGE\"", n);
  if (*v < 0)
    return Status::InvalidInput(where + ": " + std::to_string(*v) + " is not an organism id");
  c.seed_organism = static_cast<uint64_t>(*v);
  return Status::Ok();
}

Status ReadSelectionOrder(const toml::node& n, C& c, const std::string& where) {
  const toml::array* a = n.as_array();
  if (a == nullptr) return TypeError(where, "an array of method names", n);
  std::vector<SelectionStep> order;
  std::set<std::string> seen;
  for (const toml::node& item : *a) {
    const auto name = item.value_exact<std::string>();
    if (!name) return TypeError(where, "method names (strings)", item);
    const std::optional<SelectionMethod> method = EnumFromName<SelectionMethod>(*name);
    if (!method) {
      return Status::InvalidInput(where + ": unknown method '" + *name + "' (expected " +
                                  EnumAlternatives<SelectionMethod>() + ")");
    }
    if (!seen.insert(*name).second)
      return Status::InvalidInput(where + ": '" + *name + "' appears twice");
    SelectionStep step{*method, 0, std::nullopt};
    for (const SelectionStep& s : c.selection) {
      if (s.method == *method) step = s;
    }
    order.push_back(step);
  }
  if (order.size() != 3)
    return Status::InvalidInput(where + ": must name elite, roulette and tournament, each once");
  c.selection = order;
  return Status::Ok();
}

// [plugins] is read and acted on before the rest (run/plugin_loader.h), since other keys may
// name a plugin's components; here it is only checked. It is an instruction to load files,
// not part of the experiment: the canonical text leaves it out, and the store records the
// plugins an experiment used by name, version and file hash instead.
std::vector<Key> PluginKeys() {
  const auto unwritten = [](const C&) -> std::optional<std::string> { return std::nullopt; };
  return {
      Custom(
          "plugins.load",
          [](const toml::node& n, C&, const std::string& where) -> Status {
            const toml::array* files = n.as_array();
            if (files == nullptr) return TypeError(where, "an array of file names", n);
            for (const toml::node& f : *files) {
              if (!f.value_exact<std::string>()) return TypeError(where, "file names", f);
            }
            return Status::Ok();
          },
          "array of strings", "file names, relative to the config",
          "plugin files to load before the rest is read (docs/plugins.md); not part of the "
          "experiment",
          unwritten),
      Custom(
          "plugins.first",
          [](const toml::node& n, C&, const std::string& where) -> Status {
            if (!n.value_exact<bool>()) return TypeError(where, "true or false", n);
            return Status::Ok();
          },
          "boolean", "true or false",
          "plugins' components resolve before built-ins of the same name", unwritten),
  };
}

std::vector<Key> ExperimentKeys() {
  return {
      With(config_keys::Text<C>("experiment.name", &C::name, 200, 1),
           "a label; in a stage plan, the stage's name"),
      With(Integer<C>("experiment.seed", 0, INT64_MAX, &C::seed), "root of every random stream"),
      With(Integer<C>("experiment.repeats", 1, 100000, &C::repeats),
           "runs that differ only in their repeat index"),
      With(Integer<C>("experiment.generations", 1, 1000000, &C::generations),
           "generations per run (the paper: 40 to 50)"),
      Custom(
          "experiment.description",
          [](const toml::node& n, C& c, const std::string& where) -> Status {
            const auto v = n.value_exact<std::string>();
            if (!v) return TypeError(where, "a string (\"built-in\" or a file path)", n);
            if (v->empty()) return Status::InvalidInput(where + ": an empty path");
            if (std::string problem = ControlCharacterProblem(*v, where); !problem.empty())
              return Status::InvalidInput(problem);
            c.description = *v;
            return Status::Ok();
          },
          "string", "\"built-in\" or a file path", "genome description file (its text is stored)",
          [](const C& c) -> std::optional<std::string> { return Quoted(c.description); }),
  };
}

std::vector<Key> PopulationAndSelectionKeys() {
  return {
      With(Integer<C>("population.size", 1, 1000000, &C::population), "organisms per generation"),
      Custom("population.seed_organism", ReadSeedOrganism, "integer or string",
             "0, \"random\", an organism id or \"key of STAGE\"",
             "0 or \"random\": a random initial population; an id, or \"key of STAGE\" (that "
             "stage's key organism): size exact clones of it",
             [](const C& c) -> std::optional<std::string> {
               return c.seed_key_of.empty() ? std::to_string(c.seed_organism)
                                            : Quoted("key of " + c.seed_key_of);
             }),
      Custom("selection.order", ReadSelectionOrder, "array of strings",
             "elite, roulette and tournament, each once",
             "the order the selection methods fill the survivor slots in",
             [](const C& c) -> std::optional<std::string> {
               std::string t = "[";
               for (size_t i = 0; i < c.selection.size(); ++i)
                 t += std::string(i ? ", " : "") + Quoted(std::string(Name(c.selection[i].method)));
               return t + "]";
             }),
      With(SelectionSlots("selection.elite", SelectionMethod::kElite),
           "survivor slots filled by elite selection"),
      With(SelectionSlots("selection.roulette", SelectionMethod::kRoulette),
           "survivor slots filled by fitness-proportional draws"),
      With(SelectionSlots("selection.tournament", SelectionMethod::kTournament),
           "survivor slots filled by tournaments"),
      With(Integer<C>("selection.tournament_size", 1, 1000000, &C::tournament_size),
           "k, the organisms drawn for each tournament"),
      With(Number<C>("reproduction.clone_probability", 0, 1, &C::clone_probability),
           "a vacant slot gets a clone of a survivor, else a recombination"),
      With(Number<C>("reproduction.graft_probability", 0, 1, &C::graft_probability),
           "share of recombinations that are grafts (the rest crossovers)"),
      With(UnlessDefault(
               Enumerated<C>("reproduction.invalid", "invalid-organism policy", &C::invalid)),
           "an invalid birth is drawn again until the slot holds a valid organism (redraw), or "
           "kept with fitness 0 (keep: engine 4 and before)"),
      With(UnlessDefault(Integer<C>("reproduction.max_redraws", 1, 1000000, &C::max_redraws)),
           "draws at most for one slot before the run stops with an error"),
  };
}

std::vector<Key> EvaluationKeys() {
  using E = EvaluationSpec;
  return {
      With(Component("evaluation.fitness", "fitness function", FitnessFunctions(),
                     Evaluation<&E::fitness>{}),
           "the fitness function: a, b or c (docs/protocol.md section 5), or a plugin's "
           "(docs/plugins.md)"),
      With(Integer<C>("evaluation.directions", 1, 64, Evaluation<&E::directions>{}),
           "K primary directions (1, 2, 4, 8); under random placement, the number of simulations"),
      With(Integer<C>("evaluation.foods", 1, 100, Evaluation<&E::foods_per_simulation>{}),
           "food sources in sequence per simulation"),
      With(Component("evaluation.placement", "food placement", FoodPlacements(),
                     Evaluation<&E::placement>{}),
           "directional: one simulation per primary direction; random: in a 20 x 20 m square; "
           "fixed: given offsets (maps)"),
      With(UnlessDefault(Component("evaluation.sensors", "sensor set", SensorSets(),
                                   Evaluation<&E::sensors>{}, /*plugins_add=*/false)),
           "what a creature senses: paper (per block contact and joint angles; food angle and "
           "distance)"),
      With(Number<C>("evaluation.noise", 0, 10, Evaluation<&E::noise>{}),
           "placement noise, a fraction of the food distance per axis"),
      With(Number<C>("evaluation.food_distance", 0, 1e4, Evaluation<&E::food_distance>{}, true),
           "m from the organism to each food source"),
      With(Number<C>("evaluation.absorption_radius", 0, 1e4, Evaluation<&E::absorption_radius>{},
                     true),
           "m, in the ground plane, from the root"),
      With(Number<C>("evaluation.timer", 0, 3600, Evaluation<&E::timer>{}, true),
           "s to reach each food source (10, 30 or 60 in the paper)"),
      With(Number<C>("evaluation.settle_time", 0, 600, Evaluation<&E::settle_time>{}),
           "s of the activation sequence (brain off, motors holding)"),
      With(UnlessDefault(Enumerated<C>("evaluation.first_food", "food anchor",
                                       Evaluation<&E::first_food_from>{})),
           "where the first food is placed from: the root when the brain takes control "
           "(activation), or at birth (engine 4 and before)"),
      With(UnlessDefault(
               Enumerated<C>("evaluation.shuffle", "shuffle scope", Evaluation<&E::shuffle>{})),
           "which simulations share a solver shuffle seed: every one of an evaluation, or each its "
           "own (engine 4 and before)"),
  };
}

// Every key of a stage config, in canonical order.
const ConfigSchema<C>& Schema() {
  static const ConfigSchema<C> schema = [] {
    ConfigSchema<C> keys;
    for (std::vector<Key> part : {PluginKeys(), ExperimentKeys(), PopulationAndSelectionKeys(),
                                  EvaluationKeys(), config_keys::Lift(PhysicsKeys(), &C::physics)})
      for (Key& k : part) keys.push_back(std::move(k));
    return keys;
  }();
  return schema;
}

}  // namespace

void ApplyLegacyProtocol(ExperimentConfig& config, int stored_engine_version) {
  if (stored_engine_version >= 5) return;
  ApplyLegacyProtocol(config.evaluation);
  config.invalid = InvalidPolicy::kKeep;
}

Status ValidateConfig(const ExperimentConfig& c) {
  double shares = 0;
  for (const SelectionStep& s : c.selection) shares += s.share.value_or(0.0);
  if (shares > 1.0 + 1e-12) {
    return Status::InvalidInput("selection shares add up to " + FormatDouble(shares) +
                                ", more than the whole population");
  }
  if (c.survivors() == 0)
    return Status::InvalidInput("selection keeps no survivor (elite + roulette + tournament is 0)");
  if (c.survivors() > c.population) {
    return Status::InvalidInput("survivors " + std::to_string(c.survivors()) +
                                " (elite + roulette + tournament) exceed the population " +
                                std::to_string(c.population));
  }
  if (c.seed > static_cast<uint64_t>(INT64_MAX)) {
    return Status::InvalidInput("seed " + std::to_string(c.seed) +
                                " is outside [0, 9223372036854775807]");
  }
  EvaluationSpec checked = c.evaluation;
  if (absent_components_allowed) {
    // Every other field is checked as usual; a component no plugin here registers is not.
    if (FindFitnessFunction(checked.fitness) == nullptr) checked.fitness = EvaluationSpec{}.fitness;
    if (FindFoodPlacement(checked.placement) == nullptr) {
      checked.placement = EvaluationSpec{}.placement;
      checked.fixed_foods.clear();
    }
    if (FindSensorSet(checked.sensors) == nullptr) checked.sensors = EvaluationSpec{}.sensors;
  }
  if (Status s = Validate(checked); !s.ok()) return s.WithContext("evaluation");
  return Status::Ok();
}

Result<ExperimentConfig> ParseExperimentConfig(std::string_view text, std::string_view source,
                                               ComponentNames names) {
  struct Allowing {
    explicit Allowing(bool allow) : before(absent_components_allowed) {
      absent_components_allowed = allow;
    }
    ~Allowing() { absent_components_allowed = before; }
    bool before;
  } allowing(names == ComponentNames::kMayBeAbsent);
  ExperimentConfig config;
  // selection.order is read after the slot counts, so that either may come first in a file.
  if (Status s = ReadConfig(Schema(), text, source, config, {.read_last = {"selection.order"}});
      !s.ok())
    return s;
  if (Status s = ValidateConfig(config); !s.ok()) return s.WithContext(std::string(source));
  return config;
}

Result<StagePlan> ParseStagePlan(std::string_view text, std::string_view source) {
  Result<toml::table> parsed = toml_text::Parse(text, source);
  if (!parsed.ok()) return parsed.status();
  const toml::table& root = *parsed;
  StagePlan plan;
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k == "validation_seed") {
      const auto v = node.value_exact<int64_t>();
      if (!v || *v < 0)
        return Status::InvalidInput(Where(source, node, k) + ": expected a non-negative integer");
      plan.validation_seed = static_cast<uint64_t>(*v);
    } else if (k == "stage") {
      const toml::array* stages = node.as_array();
      if (stages == nullptr) return TypeError(Where(source, node, k), "[[stage]] tables", node);
      for (const toml::node& item : *stages) {
        const toml::table* t = item.as_table();
        if (t == nullptr) return TypeError(Where(source, item, k), "a [[stage]] table", item);
        StagePlan::Stage stage;
        for (const auto& [sk, sv] : *t) {
          const std::string name = "stage." + std::string(sk.str());
          const auto value = sv.value_exact<std::string>();
          if (sk.str() != "name" && sk.str() != "config") {
            return Status::InvalidInput(Where(source, sv, name) +
                                        ": unknown key (expected name, config)");
          }
          if (!value || value->empty())
            return TypeError(Where(source, sv, name), "a non-empty string", sv);
          if (std::string problem = ControlCharacterProblem(*value, Where(source, sv, name));
              !problem.empty())
            return Status::InvalidInput(problem);
          (sk.str() == "name" ? stage.name : stage.config) = *value;
        }
        if (stage.name.empty() || stage.config.empty()) {
          return Status::InvalidInput(Where(source, item, "stage") +
                                      ": every [[stage]] needs name and config");
        }
        for (const StagePlan::Stage& other : plan.stages) {
          if (other.name == stage.name) {
            return Status::InvalidInput(Where(source, item, "stage.name") + ": stage '" +
                                        stage.name + "' appears twice");
          }
        }
        plan.stages.push_back(stage);
      }
    } else {
      return Status::InvalidInput(Where(source, node, k) +
                                  ": unknown key (expected validation_seed, [[stage]])");
    }
  }
  if (plan.stages.empty()) return Status::InvalidInput(std::string(source) + ": no [[stage]]");
  return plan;
}

std::string CanonicalConfigText(const ExperimentConfig& c) {
  return CanonicalText(Schema(), c);
}

std::vector<ConfigKeyInfo> ConfigKeys() {
  return KeyInfos(Schema());
}

std::string ConfigKeysMarkdown() {
  return KeysMarkdown(ConfigKeys());
}

Result<PluginRequest> ParsePluginRequest(std::string_view text, std::string_view source) {
  PluginRequest request;
  toml::parse_result parsed = toml::parse(text, source);
  if (!parsed) return request;  // the full parse reports the syntax error, with its line
  const toml::node* plugins = parsed.table().get("plugins");
  if (plugins == nullptr) return request;
  const auto where = [&](const toml::node& n, const std::string& key) {
    return Where(source, n, "plugins." + key);
  };
  if (!plugins->is_table()) return Status::InvalidInput(where(*plugins, "") + ": expected a table");
  for (const auto& [key, node] : *plugins->as_table()) {
    const std::string k(key.str());
    if (k == "load") {
      const toml::array* files = node.as_array();
      if (files == nullptr)
        return Status::InvalidInput(where(node, k) + ": expected an array of file names");
      for (const toml::node& f : *files) {
        const auto file = f.value_exact<std::string>();
        if (!file || file->empty())
          return Status::InvalidInput(where(f, k) + ": expected a non-empty file name");
        request.load.push_back(*file);
      }
    } else if (k == "first") {
      const auto first = node.value_exact<bool>();
      if (!first) return Status::InvalidInput(where(node, k) + ": expected true or false");
      request.first = *first;
    } else {
      return Status::InvalidInput(where(node, k) + ": unknown key (plugins has load and first)");
    }
  }
  return request;
}

}  // namespace forage
