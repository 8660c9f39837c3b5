#include "engine/evolve/experiment_config.h"
#include "engine/fitness/fitness_function.h"
#include "engine/sim/food_placement.h"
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

// One key of the schema: how to read it into a config.
// Set while a config is parsed with ComponentNames::kMayBeAbsent (this thread only).
thread_local bool absent_components_allowed = false;

struct Key {
  std::string name;  // "section.key"
  std::function<Status(const toml::node&, ExperimentConfig&, const std::string& where)> read;
  std::string type{};   // what a value is: "integer", "number", "string", ...
  std::string range{};  // what values it may take
  std::string doc{};    // one line: what it means
  // The value's canonical TOML text, or nothing when the key is not written (absent, or not
  // part of the experiment).
  std::function<std::optional<std::string>(const ExperimentConfig&)> write{};
  // The default as docs/config.md shows it, for keys not written at their default.
  std::string shown_default{};
};

// A key whose reading is its own: with its type, range, meaning and writer.
Key Custom(Key key, std::string type, std::string range, std::string doc,
           std::function<std::optional<std::string>(const ExperimentConfig&)> write) {
  key.type = std::move(type);
  key.range = std::move(range);
  key.doc = std::move(doc);
  key.write = std::move(write);
  return key;
}

// The key with its one-line meaning (every key of the schema has one).
Key With(Key key, std::string doc) {
  key.doc = std::move(doc);
  return key;
}

template <typename T>
Key Integer(std::string name, int64_t lo, int64_t hi, T ExperimentConfig::*field) {
  Key key{name, [=](const toml::node& n, ExperimentConfig& c, const std::string& where) -> Status {
            const auto v = n.value_exact<int64_t>();
            if (!v) return TypeError(where, "an integer", n);
            if (*v < lo || *v > hi) {
              return Status::InvalidInput(where + ": " + std::to_string(*v) + " is outside [" +
                                          std::to_string(lo) + ", " + std::to_string(hi) + "]");
            }
            c.*field = static_cast<T>(*v);
            return Status::Ok();
          }};
  key.type = "integer";
  key.range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  key.write = [field](const ExperimentConfig& c) -> std::optional<std::string> {
    return std::to_string(c.*field);
  };
  return key;
}

// A real key read through an accessor, so nested structs (evaluation, physics) work too.
Key Real(std::string name, double lo, double hi, std::function<double&(ExperimentConfig&)> at,
         bool positive = false) {
  Key key{name, [=](const toml::node& n, ExperimentConfig& c, const std::string& where) -> Status {
            std::optional<double> v;
            if (auto f = n.value_exact<double>()) v = *f;
            if (auto i = n.value_exact<int64_t>()) v = static_cast<double>(*i);
            if (!v) return TypeError(where, "a number", n);
            if (!std::isfinite(*v) || *v < lo || *v > hi || (positive && !(*v > 0))) {
              return Status::InvalidInput(where + ": " + FormatDouble(*v) + " is outside " +
                                          (positive ? "(" : "[") + FormatDouble(lo) + ", " +
                                          FormatDouble(hi) + "]");
            }
            at(c) = *v;
            return Status::Ok();
          }};
  key.type = "number";
  key.range = (positive ? "(" : "[") + FormatDouble(lo) + ", " + FormatDouble(hi) + "]";
  key.write = [at](const ExperimentConfig& c) -> std::optional<std::string> {
    return RealText(at(const_cast<ExperimentConfig&>(c)));  // `at` only reads here
  };
  return key;
}

Key UnsignedAt(std::string name, int64_t lo, int64_t hi,
               std::function<uint32_t&(ExperimentConfig&)> at) {
  Key key{name, [=](const toml::node& n, ExperimentConfig& c, const std::string& where) -> Status {
            const auto v = n.value_exact<int64_t>();
            if (!v) return TypeError(where, "an integer", n);
            if (*v < lo || *v > hi) {
              return Status::InvalidInput(where + ": " + std::to_string(*v) + " is outside [" +
                                          std::to_string(lo) + ", " + std::to_string(hi) + "]");
            }
            at(c) = static_cast<uint32_t>(*v);
            return Status::Ok();
          }};
  key.type = "integer";
  key.range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  key.write = [at](const ExperimentConfig& c) -> std::optional<std::string> {
    return std::to_string(at(const_cast<ExperimentConfig&>(c)));
  };
  return key;
}

// A string key with a fixed set of values.
template <typename E>
Key Enumerated(std::string name, std::string noun, std::function<E&(ExperimentConfig&)> at) {
  std::vector<std::pair<std::string, E>> values;
  for (const NamedValue<E>& v : NamesOf(E{})) values.emplace_back(std::string(v.name), v.value);
  Key key{name, [=](const toml::node& n, ExperimentConfig& c, const std::string& where) -> Status {
            const auto v = n.value_exact<std::string>();
            if (!v) return TypeError(where, "a string", n);
            std::string expected;
            for (size_t i = 0; i < values.size(); ++i) {
              if (*v == values[i].first) {
                at(c) = values[i].second;
                return Status::Ok();
              }
              expected += (i == 0 ? "" : i + 1 == values.size() ? " or " : ", ") + values[i].first;
            }
            return Status::InvalidInput(where + ": unknown " + noun + " '" + *v + "' (expected " +
                                        expected + ")");
          }};
  key.type = "string";
  for (size_t i = 0; i < values.size(); ++i)
    key.range += (i == 0 ? "" : i + 1 == values.size() ? " or " : ", ") + Quoted(values[i].first);
  key.write = [values, at](const ExperimentConfig& c) -> std::optional<std::string> {
    const E value = at(const_cast<ExperimentConfig&>(c));
    for (const auto& [text, v] : values)
      if (v == value) return Quoted(text);
    return std::nullopt;
  };
  return key;
}

// A string key naming a registered component (built-in or a loaded plugin's).
template <typename T>
Key Component(std::string name, std::string noun, const Registry<T>& registry,
              std::function<std::string&(ExperimentConfig&)> at, bool plugins_add = true) {
  Key key{
      name,
      [=, &registry](const toml::node& n, ExperimentConfig& c, const std::string& where) -> Status {
        const auto v = n.value_exact<std::string>();
        if (!v) return TypeError(where, "a string", n);
        if (registry.Find(*v) == nullptr && !(absent_components_allowed && IsComponentName(*v))) {
          return Status::InvalidInput(
              where + ": unknown " + noun + " '" + *v + "' (expected " + registry.Names() +
              (plugins_add ? ", or a plugin's: load it with --plugin or [plugins] load, and "
                             "forage plugins lists them)"
                           : ")"));
        }
        at(c) = *v;
        return Status::Ok();
      }};
  key.type = "string";
  key.range = "a registered " + noun + " (forage plugins lists them)";
  key.write = [at](const ExperimentConfig& c) -> std::optional<std::string> {
    return Quoted(at(const_cast<ExperimentConfig&>(c)));
  };
  return key;
}

// A key added after stores existed: written into the canonical config text only when it differs
// from its default, so that every earlier experiment's canonical text (and hash) stays as it was.
Key ComponentUnlessDefault(Key key) {
  const auto write = key.write;
  const ExperimentConfig defaults;
  const std::optional<std::string> default_text = write(defaults);
  key.write = [write, default_text](const ExperimentConfig& c) -> std::optional<std::string> {
    std::optional<std::string> text = write(c);
    return text == default_text ? std::nullopt : text;
  };
  key.shown_default = default_text.value_or("");
  return key;
}

Key SelectionSlots(std::string name, SelectionMethod method) {
  Key key{name, [=](const toml::node& n, ExperimentConfig& c, const std::string& where) -> Status {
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
  key.write = [method](const ExperimentConfig& c) -> std::optional<std::string> {
    for (const SelectionStep& step : c.selection) {
      if (step.method == method)
        return step.share ? RealText(*step.share) : std::to_string(step.slots);
    }
    return std::nullopt;
  };
  return key;
}

std::vector<Key> Schema() {
  using C = ExperimentConfig;
  std::vector<Key> keys;
  // [plugins] is read and acted on before the rest (run/plugin_loader.h), since other keys may
  // name a plugin's components; here it is only checked. It is an instruction to load files,
  // not part of the experiment: the canonical text leaves it out, and the store records the
  // plugins an experiment used by name, version and file hash instead.
  keys.push_back(Custom(
      {"plugins.load",
       [](const toml::node& n, C&, const std::string& where) -> Status {
         const toml::array* files = n.as_array();
         if (files == nullptr) return TypeError(where, "an array of file names", n);
         for (const toml::node& f : *files) {
           if (!f.value_exact<std::string>()) return TypeError(where, "file names", f);
         }
         return Status::Ok();
       }},
      "array of strings", "file names, relative to the config",
      "plugin files to load before the rest is read (docs/plugins.md); not part of the experiment",
      [](const C&) -> std::optional<std::string> { return std::nullopt; }));
  keys.push_back(Custom({"plugins.first",
                         [](const toml::node& n, C&, const std::string& where) -> Status {
                           if (!n.value_exact<bool>()) return TypeError(where, "true or false", n);
                           return Status::Ok();
                         }},
                        "boolean", "true or false",
                        "plugins' components resolve before built-ins of the same name",
                        [](const C&) -> std::optional<std::string> { return std::nullopt; }));
  keys.push_back(Custom({"experiment.name",
                         [](const toml::node& n, C& c, const std::string& where) -> Status {
                           const auto v = n.value_exact<std::string>();
                           if (!v) return TypeError(where, "a string", n);
                           if (v->empty() || v->size() > 200)
                             return Status::InvalidInput(where + ": must be 1 to 200 characters");
                           if (std::string problem = ControlCharacterProblem(*v, where);
                               !problem.empty())
                             return Status::InvalidInput(problem);
                           c.name = *v;
                           return Status::Ok();
                         }},
                        "string", "1 to 200 characters, no control characters",
                        "a label; in a stage plan, the stage's name",
                        [](const C& c) -> std::optional<std::string> { return Quoted(c.name); }));
  keys.push_back(
      With(Integer("experiment.seed", 0, INT64_MAX, &C::seed), "root of every random stream"));
  keys.push_back(With(Integer("experiment.repeats", 1, 100000, &C::repeats),
                      "runs that differ only in their repeat index"));
  keys.push_back(With(Integer("experiment.generations", 1, 1000000, &C::generations),
                      "generations per run (the paper: 40 to 50)"));
  keys.push_back(Custom(
      {"experiment.description",
       [](const toml::node& n, C& c, const std::string& where) -> Status {
         const auto v = n.value_exact<std::string>();
         if (!v) return TypeError(where, "a string (\"built-in\" or a file path)", n);
         if (v->empty()) return Status::InvalidInput(where + ": an empty path");
         if (std::string problem = ControlCharacterProblem(*v, where); !problem.empty())
           return Status::InvalidInput(problem);
         c.description = *v;
         return Status::Ok();
       }},
      "string", "\"built-in\" or a file path", "genome description file (its text is stored)",
      [](const C& c) -> std::optional<std::string> { return Quoted(c.description); }));
  keys.push_back(
      With(Integer("population.size", 1, 1000000, &C::population), "organisms per generation"));
  keys.push_back(Custom(
      {"population.seed_organism",
       [](const toml::node& n, C& c, const std::string& where) -> Status {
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
               where + ": expected an organism id, \"random\" or \"key of STAGE\", found \"" +
               *text + "\"");
         }
         const auto v = n.value_exact<int64_t>();
         if (!v) return TypeError(where, "an organism id, \"random\" or \"key of STAGE\"", n);
         if (*v < 0)
           return Status::InvalidInput(where + ": " + std::to_string(*v) +
                                       " is not an organism id");
         c.seed_organism = static_cast<uint64_t>(*v);
         return Status::Ok();
       }},
      "integer or string", "0, \"random\", an organism id or \"key of STAGE\"",
      "0 or \"random\": a random initial population; an id, or \"key of STAGE\" (that stage's key "
      "organism): size exact clones of it",
      [](const C& c) -> std::optional<std::string> {
        return c.seed_key_of.empty() ? std::to_string(c.seed_organism)
                                     : Quoted("key of " + c.seed_key_of);
      }));
  keys.push_back(Custom(
      {"selection.order",
       [](const toml::node& n, C& c, const std::string& where) -> Status {
         const toml::array* a = n.as_array();
         if (a == nullptr) return TypeError(where, "an array of method names", n);
         std::vector<SelectionStep> order;
         std::set<std::string> seen;
         for (const toml::node& item : *a) {
           const auto name = item.value_exact<std::string>();
           if (!name) return TypeError(where, "method names (strings)", item);
           const std::optional<SelectionMethod> method = EnumFromName<SelectionMethod>(*name);
           if (!method)
             return Status::InvalidInput(where + ": unknown method '" + *name + "' (expected " +
                                         EnumAlternatives<SelectionMethod>() + ")");
           const SelectionMethod m = *method;
           if (!seen.insert(*name).second)
             return Status::InvalidInput(where + ": '" + *name + "' appears twice");
           SelectionStep step{m, 0, std::nullopt};
           for (const SelectionStep& s : c.selection) {
             if (s.method == m) step = s;
           }
           order.push_back(step);
         }
         if (order.size() != 3)
           return Status::InvalidInput(where +
                                       ": must name elite, roulette and tournament, each once");
         c.selection = order;
         return Status::Ok();
       }},
      "array of strings", "elite, roulette and tournament, each once",
      "the order the selection methods fill the survivor slots in",
      [](const C& c) -> std::optional<std::string> {
        std::string t = "[";
        for (size_t i = 0; i < c.selection.size(); ++i)
          t += std::string(i ? ", " : "") + Quoted(std::string(Name(c.selection[i].method)));
        return t + "]";
      }));
  keys.push_back(With(SelectionSlots("selection.elite", SelectionMethod::kElite),
                      "survivor slots filled by elite selection"));
  keys.push_back(With(SelectionSlots("selection.roulette", SelectionMethod::kRoulette),
                      "survivor slots filled by fitness-proportional draws"));
  keys.push_back(With(SelectionSlots("selection.tournament", SelectionMethod::kTournament),
                      "survivor slots filled by tournaments"));
  keys.push_back(With(Integer("selection.tournament_size", 1, 1000000, &C::tournament_size),
                      "k, the organisms drawn for each tournament"));
  keys.push_back(With(Real("reproduction.clone_probability", 0, 1,
                           [](C& c) -> double& { return c.clone_probability; }),
                      "a vacant slot gets a clone of a survivor, else a recombination"));
  keys.push_back(With(Real("reproduction.graft_probability", 0, 1,
                           [](C& c) -> double& { return c.graft_probability; }),
                      "share of recombinations that are grafts (the rest crossovers)"));
  keys.push_back(With(ComponentUnlessDefault(Enumerated<InvalidPolicy>(
                          "reproduction.invalid", "invalid-organism policy",
                          [](C& c) -> InvalidPolicy& { return c.invalid; })),
                      "an invalid birth is drawn again until the slot holds a valid organism "
                      "(redraw), or kept with fitness 0 (keep: engine 4 and before)"));
  keys.push_back(
      With(ComponentUnlessDefault(UnsignedAt("reproduction.max_redraws", 1, 1000000,
                                             [](C& c) -> uint32_t& { return c.max_redraws; })),
           "draws at most for one slot before the run stops with an error"));
  keys.push_back(With(Component("evaluation.fitness", "fitness function", FitnessFunctions(),
                                [](C& c) -> std::string& { return c.evaluation.fitness; }),
                      "the fitness function: a, b or c (docs/protocol.md section 5), or a plugin's "
                      "(docs/plugins.md)"));
  keys.push_back(
      With(UnsignedAt("evaluation.directions", 1, 64,
                      [](C& c) -> uint32_t& { return c.evaluation.directions; }),
           "K primary directions (1, 2, 4, 8); under random placement, the number of simulations"));
  keys.push_back(
      With(UnsignedAt("evaluation.foods", 1, 100,
                      [](C& c) -> uint32_t& { return c.evaluation.foods_per_simulation; }),
           "food sources in sequence per simulation"));
  keys.push_back(
      With(Component("evaluation.placement", "food placement", FoodPlacements(),
                     [](C& c) -> std::string& { return c.evaluation.placement; }),
           "directional: one simulation per primary direction; random: in a 20 x 20 m square; "
           "fixed: given offsets (maps)"));
  keys.push_back(With(ComponentUnlessDefault(Component(
                          "evaluation.sensors", "sensor set", SensorSets(),
                          [](C& c) -> std::string& { return c.evaluation.sensors; },
                          /*plugins_add=*/false)),
                      "what a creature senses: paper (per block contact and joint angles; food "
                      "angle and distance)"));
  keys.push_back(
      With(Real("evaluation.noise", 0, 10, [](C& c) -> double& { return c.evaluation.noise; }),
           "placement noise, a fraction of the food distance per axis"));
  keys.push_back(With(Real(
                          "evaluation.food_distance", 0, 1e4,
                          [](C& c) -> double& { return c.evaluation.food_distance; }, true),
                      "m from the organism to each food source"));
  keys.push_back(With(Real(
                          "evaluation.absorption_radius", 0, 1e4,
                          [](C& c) -> double& { return c.evaluation.absorption_radius; }, true),
                      "m, in the ground plane, from the root"));
  keys.push_back(With(
      Real(
          "evaluation.timer", 0, 3600, [](C& c) -> double& { return c.evaluation.timer; }, true),
      "s to reach each food source (10, 30 or 60 in the paper)"));
  keys.push_back(With(Real("evaluation.settle_time", 0, 600,
                           [](C& c) -> double& { return c.evaluation.settle_time; }),
                      "s of the activation sequence (brain off, motors holding)"));
  keys.push_back(With(ComponentUnlessDefault(Enumerated<FoodAnchor>(
                          "evaluation.first_food", "food anchor",
                          [](C& c) -> FoodAnchor& { return c.evaluation.first_food_from; })),
                      "where the first food is placed from: the root when the brain takes control "
                      "(activation), or at birth (engine 4 and before)"));
  keys.push_back(With(ComponentUnlessDefault(Enumerated<ShuffleScope>(
                          "evaluation.shuffle", "shuffle scope",
                          [](C& c) -> ShuffleScope& { return c.evaluation.shuffle; })),
                      "which simulations share a solver shuffle seed: every one of an evaluation, "
                      "or each its own (engine 4 and before)"));
  keys.push_back(With(Real(
                          "physics.dt", 0, 1, [](C& c) -> double& { return c.physics.dt; }, true),
                      "s, the fixed step"));
  keys.push_back(
      With(Real("physics.gravity", -1000, 1000, [](C& c) -> double& { return c.physics.gravity; }),
           "m/s^2 along z"));
  keys.push_back(With(UnsignedAt("physics.solver_iterations", 1, 1000,
                                 [](C& c) -> uint32_t& { return c.physics.solver_iterations; }),
                      "quickstep iterations per step"));
  keys.push_back(With(Real("physics.erp", 0, 1, [](C& c) -> double& { return c.physics.erp; }),
                      "world error reduction parameter"));
  keys.push_back(With(Real("physics.cfm", 0, 1, [](C& c) -> double& { return c.physics.cfm; }),
                      "world constraint force mixing"));
  keys.push_back(
      With(Real("physics.friction", 0, 1e9, [](C& c) -> double& { return c.physics.friction; }),
           "Coulomb friction coefficient of the ground contact"));
  keys.push_back(
      With(Real("physics.contact_erp", 0, 1, [](C& c) -> double& { return c.physics.contact_erp; }),
           "error reduction of contacts"));
  keys.push_back(
      With(Real("physics.contact_cfm", 0, 1, [](C& c) -> double& { return c.physics.contact_cfm; }),
           "constraint force mixing of contacts"));
  keys.push_back(With(UnsignedAt("physics.max_contacts", 1, 16,
                                 [](C& c) -> uint32_t& { return c.physics.max_contacts; }),
                      "contact points per colliding pair"));
  keys.push_back(
      With(Real(
               "physics.density", 0, 1e6, [](C& c) -> double& { return c.physics.density; }, true),
           "kg/m^3 of every block"));
  keys.push_back(With(Real("physics.motor_strength", 0, 1e12,
                           [](C& c) -> double& { return c.physics.motor_strength; }),
                      "motor torque scale (docs/simulation.md)"));
  keys.push_back(With(Real("physics.max_joint_speed", 0, 1e6,
                           [](C& c) -> double& { return c.physics.max_joint_speed; }),
                      "rad/s a motor may ask for"));
  keys.push_back(
      With(Real("physics.spawn_gap", 0, 100, [](C& c) -> double& { return c.physics.spawn_gap; }),
           "m between the lowest block and the ground at birth"));
  keys.push_back(With(Real("physics.penetration_tolerance", 0, 100,
                           [](C& c) -> double& { return c.physics.penetration_tolerance; }),
                      "m two blocks may overlap at birth (more: invalid)"));
  keys.push_back(
      With(UnsignedAt("physics.brain_updates_per_step", 1, 100,
                      [](C& c) -> uint32_t& { return c.physics.brain_updates_per_step; }),
           "brain updates per physics step"));
  keys.push_back(With(Real("physics.contact_max_correcting_vel", 1e-6, 1e6,
                           [](C& c) -> double& { return c.physics.contact_max_correcting_vel; }),
                      "m/s at most that a contact corrects penetration with"));
  keys.push_back(With(Real("physics.max_motor_acceleration", 0, 1e9,
                           [](C& c) -> double& { return c.physics.max_motor_acceleration; }),
                      "rad/s^2 at most that a motor accelerates its joint"));
  keys.push_back(With(Real("physics.max_root_speed", 1e-6, 1e9,
                           [](C& c) -> double& { return c.physics.max_root_speed; }),
                      "m/s: a faster root ends the simulation as implausible"));
  keys.push_back(With(Real("physics.max_ground_penetration", 0, 1e9,
                           [](C& c) -> double& { return c.physics.max_ground_penetration; }),
                      "m: a block deeper in the ground ends it as implausible"));
  keys.push_back(With(Real("physics.max_settle_energy_gain", 0, 1e9,
                           [](C& c) -> double& { return c.physics.max_settle_energy_gain; }),
                      "J/kg gained while the motors hold still ends it as implausible"));
  return keys;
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
  if (text.size() > (1u << 20)) {
    return Status::LimitExceeded(std::string(source) + ": larger than the 1 MiB limit for configs");
  }
  Result<toml::table> parsed = toml_text::Parse(text, source);
  if (!parsed.ok()) return parsed.status();
  const toml::table& root = *parsed;
  const std::vector<Key> schema = Schema();
  std::map<std::string, const Key*> by_name;
  std::set<std::string> sections;
  for (const Key& k : schema) {
    by_name[k.name] = &k;
    sections.insert(k.name.substr(0, k.name.find('.')));
  }
  ExperimentConfig config;
  // Unknown sections and keys are errors: a typo must never fall back to a default.
  for (const auto& [section_key, section_node] : root) {
    const std::string section(section_key.str());
    if (sections.count(section) == 0) {
      return Status::InvalidInput(Where(source, section_node, section) +
                                  ": unknown section (expected experiment, population, selection, "
                                  "reproduction, evaluation, physics or plugins)");
    }
    const toml::table* table = section_node.as_table();
    if (table == nullptr)
      return TypeError(Where(source, section_node, section), "a [section] table", section_node);
  }
  // Keys in schema order, so that selection.order applies before or after the slot counts
  // alike: read the order last.
  for (const auto& [section_key, section_node] : root) {
    for (const auto& [key, node] : *section_node.as_table()) {
      const std::string name = std::string(section_key.str()) + "." + std::string(key.str());
      if (by_name.count(name) == 0) {
        std::string expected;
        for (const Key& k : schema) {
          if (k.name.rfind(std::string(section_key.str()) + ".", 0) == 0) {
            expected += (expected.empty() ? "" : ", ") + k.name.substr(k.name.find('.') + 1);
          }
        }
        return Status::InvalidInput(Where(source, node, name) +
                                    ": unknown key (expected one of: " + expected + ")");
      }
    }
  }
  for (const Key& k : schema) {
    if (k.name == "selection.order") continue;
    const toml::node_view<const toml::node> node = root.at_path(k.name);
    if (!node) continue;
    if (Status s = k.read(*node.node(), config, Where(source, *node.node(), k.name)); !s.ok())
      return s;
  }
  if (const auto order = root.at_path("selection.order")) {
    if (Status s = by_name["selection.order"]->read(
            *order.node(), config, Where(source, *order.node(), "selection.order"));
        !s.ok()) {
      return s;
    }
  }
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
  // Every key the experiment consists of, in schema order, a blank line between sections.
  std::string t, section;
  for (const Key& k : Schema()) {
    const std::optional<std::string> value = k.write(c);
    if (!value) continue;
    const std::string s = k.name.substr(0, k.name.find('.'));
    if (s != section) {
      t += (t.empty() ? "[" : "\n[") + s + "]\n";
      section = s;
    }
    t += k.name.substr(k.name.find('.') + 1) + " = " + *value + "\n";
  }
  return t;
}

std::vector<ConfigKeyInfo> ConfigKeys() {
  std::vector<ConfigKeyInfo> keys;
  const ExperimentConfig defaults;
  for (const Key& k : Schema()) {
    const std::optional<std::string> value = k.write(defaults);
    std::string shown = value                      ? *value
                        : !k.shown_default.empty() ? k.shown_default
                        : k.type == "boolean"      ? "false"
                                                   : "[]";
    keys.push_back({k.name, k.type, shown, k.range, k.doc});
  }
  return keys;
}

std::string ConfigKeysMarkdown() {
  std::string t = "| key | type | default | range | meaning |\n|---|---|---|---|---|\n";
  const auto cell = [](const std::string& text) {
    std::string out;
    for (char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
    return out;
  };
  for (const ConfigKeyInfo& k : ConfigKeys()) {
    t += "| `" + k.name + "` | " + cell(k.type) + " | `" + cell(k.default_value) + "` | " +
         cell(k.range) + " | " + cell(k.doc) + " |\n";
  }
  return t;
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
