#include "engine/evolve/experiment_config.h"
#include "engine/fitness/fitness_function.h"

#include "engine/util/text_checks.h"

#define TOML_EXCEPTIONS 0
#define TOML_ENABLE_FORMATTERS 0
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "engine/util/number_format.h"

namespace forage {

std::string_view Name(SelectionMethod method) {
  switch (method) {
    case SelectionMethod::kElite:
      return "elite";
    case SelectionMethod::kRoulette:
      return "roulette";
    case SelectionMethod::kTournament:
      return "tournament";
  }
  return "?";
}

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
struct Key {
  std::string name;  // "section.key"
  std::function<Status(const toml::node&, ExperimentConfig&, const std::string& where)> read;
};

std::string Where(std::string_view source, const toml::node& node, const std::string& key) {
  const auto line = node.source().begin.line;
  return std::string(source) + (line > 0 ? ":" + std::to_string(line) : "") + ": key '" + key + "'";
}

Status TypeError(const std::string& where, const char* expected, const toml::node& node) {
  std::string found = "something else";
  switch (node.type()) {
    case toml::node_type::string:
      found = "a string";
      break;
    case toml::node_type::integer:
      found = "an integer";
      break;
    case toml::node_type::floating_point:
      found = "a float";
      break;
    case toml::node_type::boolean:
      found = "a boolean";
      break;
    case toml::node_type::array:
      found = "an array";
      break;
    case toml::node_type::table:
      found = "a table";
      break;
    default:
      break;
  }
  return Status::InvalidInput(where + ": expected " + expected + ", found " + found);
}

template <typename T>
Key Integer(std::string name, int64_t lo, int64_t hi, T ExperimentConfig::*field) {
  return {name, [=](const toml::node& n, ExperimentConfig& c, const std::string& where) -> Status {
            const auto v = n.value_exact<int64_t>();
            if (!v) return TypeError(where, "an integer", n);
            if (*v < lo || *v > hi) {
              return Status::InvalidInput(where + ": " + std::to_string(*v) + " is outside [" +
                                          std::to_string(lo) + ", " + std::to_string(hi) + "]");
            }
            c.*field = static_cast<T>(*v);
            return Status::Ok();
          }};
}

// A real key read through an accessor, so nested structs (evaluation, physics) work too.
Key Real(std::string name, double lo, double hi, std::function<double&(ExperimentConfig&)> at,
         bool positive = false) {
  return {name, [=](const toml::node& n, ExperimentConfig& c, const std::string& where) -> Status {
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
}

Key UnsignedAt(std::string name, int64_t lo, int64_t hi,
               std::function<uint32_t&(ExperimentConfig&)> at) {
  return {name, [=](const toml::node& n, ExperimentConfig& c, const std::string& where) -> Status {
            const auto v = n.value_exact<int64_t>();
            if (!v) return TypeError(where, "an integer", n);
            if (*v < lo || *v > hi) {
              return Status::InvalidInput(where + ": " + std::to_string(*v) + " is outside [" +
                                          std::to_string(lo) + ", " + std::to_string(hi) + "]");
            }
            at(c) = static_cast<uint32_t>(*v);
            return Status::Ok();
          }};
}

// A string key with a fixed set of values.
template <typename E>
Key Enumerated(std::string name, std::string noun, std::vector<std::pair<std::string, E>> values,
               std::function<E&(ExperimentConfig&)> at) {
  return {name, [=](const toml::node& n, ExperimentConfig& c, const std::string& where) -> Status {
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
}

// A string key naming a registered component (built-in or a loaded plugin's).
template <typename T>
Key Component(std::string name, std::string noun, const Registry<T>& registry,
              std::function<std::string&(ExperimentConfig&)> at) {
  return {
      name,
      [=, &registry](const toml::node& n, ExperimentConfig& c, const std::string& where) -> Status {
        const auto v = n.value_exact<std::string>();
        if (!v) return TypeError(where, "a string", n);
        if (registry.Find(*v) == nullptr) {
          return Status::InvalidInput(where + ": unknown " + noun + " '" + *v + "' (expected " +
                                      registry.Names() +
                                      ", or a plugin's: load it with --plugin or [plugins] "
                                      "load, and forage plugins lists them)");
        }
        at(c) = *v;
        return Status::Ok();
      }};
}

Key SelectionSlots(std::string name, SelectionMethod method) {
  return {name, [=](const toml::node& n, ExperimentConfig& c, const std::string& where) -> Status {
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
}

std::vector<Key> Schema() {
  using C = ExperimentConfig;
  std::vector<Key> keys;
  // [plugins] is read and acted on before the rest (run/plugin_loader.h), since other keys may
  // name a plugin's components; here it is only checked. It is an instruction to load files,
  // not part of the experiment: the canonical text leaves it out, and the store records the
  // plugins an experiment used by name, version and file hash instead.
  keys.push_back({"plugins.load", [](const toml::node& n, C&, const std::string& where) -> Status {
                    const toml::array* files = n.as_array();
                    if (files == nullptr) return TypeError(where, "an array of file names", n);
                    for (const toml::node& f : *files) {
                      if (!f.value_exact<std::string>()) return TypeError(where, "file names", f);
                    }
                    return Status::Ok();
                  }});
  keys.push_back({"plugins.first", [](const toml::node& n, C&, const std::string& where) -> Status {
                    if (!n.value_exact<bool>()) return TypeError(where, "true or false", n);
                    return Status::Ok();
                  }});
  keys.push_back(
      {"experiment.name", [](const toml::node& n, C& c, const std::string& where) -> Status {
         const auto v = n.value_exact<std::string>();
         if (!v) return TypeError(where, "a string", n);
         if (v->empty() || v->size() > 200)
           return Status::InvalidInput(where + ": must be 1 to 200 characters");
         if (std::string problem = ControlCharacterProblem(*v, where); !problem.empty())
           return Status::InvalidInput(problem);
         c.name = *v;
         return Status::Ok();
       }});
  keys.push_back(Integer("experiment.seed", 0, INT64_MAX, &C::seed));
  keys.push_back(Integer("experiment.repeats", 1, 100000, &C::repeats));
  keys.push_back(Integer("experiment.generations", 1, 1000000, &C::generations));
  keys.push_back(
      {"experiment.description", [](const toml::node& n, C& c, const std::string& where) -> Status {
         const auto v = n.value_exact<std::string>();
         if (!v) return TypeError(where, "a string (\"built-in\" or a file path)", n);
         if (v->empty()) return Status::InvalidInput(where + ": an empty path");
         if (std::string problem = ControlCharacterProblem(*v, where); !problem.empty())
           return Status::InvalidInput(problem);
         c.description = *v;
         return Status::Ok();
       }});
  keys.push_back(Integer("population.size", 1, 1000000, &C::population));
  keys.push_back({"population.seed_organism",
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
                          where +
                          ": expected an organism id, \"random\" or \"key of STAGE\", found \"" +
                          *text + "\"");
                    }
                    const auto v = n.value_exact<int64_t>();
                    if (!v)
                      return TypeError(where, "an organism id, \"random\" or \"key of STAGE\"", n);
                    if (*v < 0)
                      return Status::InvalidInput(where + ": " + std::to_string(*v) +
                                                  " is not an organism id");
                    c.seed_organism = static_cast<uint64_t>(*v);
                    return Status::Ok();
                  }});
  keys.push_back(
      {"selection.order", [](const toml::node& n, C& c, const std::string& where) -> Status {
         const toml::array* a = n.as_array();
         if (a == nullptr) return TypeError(where, "an array of method names", n);
         std::vector<SelectionStep> order;
         std::set<std::string> seen;
         for (const toml::node& item : *a) {
           const auto name = item.value_exact<std::string>();
           if (!name) return TypeError(where, "method names (strings)", item);
           SelectionMethod m;
           if (*name == "elite")
             m = SelectionMethod::kElite;
           else if (*name == "roulette")
             m = SelectionMethod::kRoulette;
           else if (*name == "tournament")
             m = SelectionMethod::kTournament;
           else
             return Status::InvalidInput(where + ": unknown method '" + *name +
                                         "' (expected elite, roulette or tournament)");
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
       }});
  keys.push_back(SelectionSlots("selection.elite", SelectionMethod::kElite));
  keys.push_back(SelectionSlots("selection.roulette", SelectionMethod::kRoulette));
  keys.push_back(SelectionSlots("selection.tournament", SelectionMethod::kTournament));
  keys.push_back(Integer("selection.tournament_size", 1, 1000000, &C::tournament_size));
  keys.push_back(Real("reproduction.clone_probability", 0, 1,
                      [](C& c) -> double& { return c.clone_probability; }));
  keys.push_back(Real("reproduction.graft_probability", 0, 1,
                      [](C& c) -> double& { return c.graft_probability; }));
  keys.push_back(Component("evaluation.fitness", "fitness function", FitnessFunctions(),
                           [](C& c) -> std::string& { return c.evaluation.fitness; }));
  keys.push_back(UnsignedAt("evaluation.directions", 1, 64,
                            [](C& c) -> uint32_t& { return c.evaluation.directions; }));
  keys.push_back(UnsignedAt("evaluation.foods", 1, 100,
                            [](C& c) -> uint32_t& { return c.evaluation.foods_per_simulation; }));
  keys.push_back(Enumerated<Placement>(
      "evaluation.placement", "placement",
      {{"directional", Placement::kDirectional}, {"random", Placement::kRandom}},
      [](C& c) -> Placement& { return c.evaluation.placement; }));
  keys.push_back(
      Real("evaluation.noise", 0, 10, [](C& c) -> double& { return c.evaluation.noise; }));
  keys.push_back(Real(
      "evaluation.food_distance", 0, 1e4,
      [](C& c) -> double& { return c.evaluation.food_distance; }, true));
  keys.push_back(Real(
      "evaluation.absorption_radius", 0, 1e4,
      [](C& c) -> double& { return c.evaluation.absorption_radius; }, true));
  keys.push_back(Real(
      "evaluation.timer", 0, 3600, [](C& c) -> double& { return c.evaluation.timer; }, true));
  keys.push_back(Real("evaluation.settle_time", 0, 600,
                      [](C& c) -> double& { return c.evaluation.settle_time; }));
  keys.push_back(Real(
      "physics.dt", 0, 1, [](C& c) -> double& { return c.physics.dt; }, true));
  keys.push_back(
      Real("physics.gravity", -1000, 1000, [](C& c) -> double& { return c.physics.gravity; }));
  keys.push_back(UnsignedAt("physics.solver_iterations", 1, 1000,
                            [](C& c) -> uint32_t& { return c.physics.solver_iterations; }));
  keys.push_back(Real("physics.erp", 0, 1, [](C& c) -> double& { return c.physics.erp; }));
  keys.push_back(Real("physics.cfm", 0, 1, [](C& c) -> double& { return c.physics.cfm; }));
  keys.push_back(
      Real("physics.friction", 0, 1e9, [](C& c) -> double& { return c.physics.friction; }));
  keys.push_back(
      Real("physics.contact_erp", 0, 1, [](C& c) -> double& { return c.physics.contact_erp; }));
  keys.push_back(
      Real("physics.contact_cfm", 0, 1, [](C& c) -> double& { return c.physics.contact_cfm; }));
  keys.push_back(UnsignedAt("physics.max_contacts", 1, 16,
                            [](C& c) -> uint32_t& { return c.physics.max_contacts; }));
  keys.push_back(Real(
      "physics.density", 0, 1e6, [](C& c) -> double& { return c.physics.density; }, true));
  keys.push_back(Real("physics.motor_strength", 0, 1e12,
                      [](C& c) -> double& { return c.physics.motor_strength; }));
  keys.push_back(Real("physics.max_joint_speed", 0, 1e6,
                      [](C& c) -> double& { return c.physics.max_joint_speed; }));
  keys.push_back(
      Real("physics.spawn_gap", 0, 100, [](C& c) -> double& { return c.physics.spawn_gap; }));
  keys.push_back(Real("physics.penetration_tolerance", 0, 100,
                      [](C& c) -> double& { return c.physics.penetration_tolerance; }));
  keys.push_back(UnsignedAt("physics.brain_updates_per_step", 1, 100,
                            [](C& c) -> uint32_t& { return c.physics.brain_updates_per_step; }));
  keys.push_back(Real("physics.contact_max_correcting_vel", 1e-6, 1e6,
                      [](C& c) -> double& { return c.physics.contact_max_correcting_vel; }));
  keys.push_back(Real("physics.max_motor_acceleration", 0, 1e9,
                      [](C& c) -> double& { return c.physics.max_motor_acceleration; }));
  keys.push_back(Real("physics.max_root_speed", 1e-6, 1e9,
                      [](C& c) -> double& { return c.physics.max_root_speed; }));
  keys.push_back(Real("physics.max_ground_penetration", 0, 1e9,
                      [](C& c) -> double& { return c.physics.max_ground_penetration; }));
  keys.push_back(Real("physics.max_settle_energy_gain", 0, 1e9,
                      [](C& c) -> double& { return c.physics.max_settle_energy_gain; }));
  return keys;
}

}  // namespace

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
  if (Status s = Validate(c.evaluation); !s.ok()) return s.WithContext("evaluation");
  return Status::Ok();
}

Result<ExperimentConfig> ParseExperimentConfig(std::string_view text, std::string_view source) {
  if (text.size() > (1u << 20)) {
    return Status::LimitExceeded(std::string(source) + ": larger than the 1 MiB limit for configs");
  }
  toml::parse_result parsed = toml::parse(text, source);
  if (!parsed) {
    const toml::parse_error& e = parsed.error();
    return Status::InvalidInput(std::string(source) + ":" + std::to_string(e.source().begin.line) +
                                ":" + std::to_string(e.source().begin.column) + ": " +
                                std::string(e.description()));
  }
  const toml::table& root = parsed.table();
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
  toml::parse_result parsed = toml::parse(text, source);
  if (!parsed) {
    const toml::parse_error& e = parsed.error();
    return Status::InvalidInput(std::string(source) + ":" + std::to_string(e.source().begin.line) +
                                ":" + std::to_string(e.source().begin.column) + ": " +
                                std::string(e.description()));
  }
  const toml::table& root = parsed.table();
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
  auto real = [](double v) {
    std::string s = FormatDouble(v);
    // TOML needs a fraction or an exponent to read a float back as a float.
    if (s.find_first_of(".eE") == std::string::npos && s.find("inf") == std::string::npos)
      s += ".0";
    return s;
  };
  auto quoted = [](const std::string& s) {
    std::string out = "\"";
    for (char ch : s) {
      if (ch == '"' || ch == '\\') out += '\\';
      out += ch;
    }
    return out + "\"";
  };
  std::string t;
  t += "[experiment]\n";
  t += "name = " + quoted(c.name) + "\n";
  t += "seed = " + std::to_string(c.seed) + "\n";
  t += "repeats = " + std::to_string(c.repeats) + "\n";
  t += "generations = " + std::to_string(c.generations) + "\n";
  t += "description = " + quoted(c.description) + "\n\n";
  t += "[population]\n";
  t += "size = " + std::to_string(c.population) + "\n";
  t += "seed_organism = " +
       (c.seed_key_of.empty() ? std::to_string(c.seed_organism)
                              : quoted("key of " + c.seed_key_of)) +
       "\n\n";
  t += "[selection]\norder = [";
  for (size_t i = 0; i < c.selection.size(); ++i) {
    t += std::string(i ? ", " : "") + "\"" + std::string(Name(c.selection[i].method)) + "\"";
  }
  t += "]\n";
  for (SelectionMethod m :
       {SelectionMethod::kElite, SelectionMethod::kRoulette, SelectionMethod::kTournament}) {
    for (const SelectionStep& s : c.selection) {
      if (s.method != m) continue;
      // A share is written as a float, a count as an integer, so that the text parses back
      // to the same kind.
      t += std::string(Name(m)) + " = " + (s.share ? real(*s.share) : std::to_string(s.slots)) +
           "\n";
    }
  }
  t += "tournament_size = " + std::to_string(c.tournament_size) + "\n\n";
  t += "[reproduction]\n";
  t += "clone_probability = " + real(c.clone_probability) + "\n";
  t += "graft_probability = " + real(c.graft_probability) + "\n\n";
  const EvaluationSpec& e = c.evaluation;
  t += "[evaluation]\n";
  t += "fitness = \"" + e.fitness + "\"\n";
  t += "directions = " + std::to_string(e.directions) + "\n";
  t += "foods = " + std::to_string(e.foods_per_simulation) + "\n";
  t += std::string("placement = \"") +
       (e.placement == Placement::kRandom ? "random" : "directional") + "\"\n";
  t += "noise = " + real(e.noise) + "\n";
  t += "food_distance = " + real(e.food_distance) + "\n";
  t += "absorption_radius = " + real(e.absorption_radius) + "\n";
  t += "timer = " + real(e.timer) + "\n";
  t += "settle_time = " + real(e.settle_time) + "\n\n";
  const PhysicsConfig& p = c.physics;
  t += "[physics]\n";
  t += "dt = " + real(p.dt) + "\n";
  t += "gravity = " + real(p.gravity) + "\n";
  t += "solver_iterations = " + std::to_string(p.solver_iterations) + "\n";
  t += "erp = " + real(p.erp) + "\n";
  t += "cfm = " + real(p.cfm) + "\n";
  t += "friction = " + real(p.friction) + "\n";
  t += "contact_erp = " + real(p.contact_erp) + "\n";
  t += "contact_cfm = " + real(p.contact_cfm) + "\n";
  t += "max_contacts = " + std::to_string(p.max_contacts) + "\n";
  t += "density = " + real(p.density) + "\n";
  t += "motor_strength = " + real(p.motor_strength) + "\n";
  t += "max_joint_speed = " + real(p.max_joint_speed) + "\n";
  t += "spawn_gap = " + real(p.spawn_gap) + "\n";
  t += "penetration_tolerance = " + real(p.penetration_tolerance) + "\n";
  t += "brain_updates_per_step = " + std::to_string(p.brain_updates_per_step) + "\n";
  t += "contact_max_correcting_vel = " + real(p.contact_max_correcting_vel) + "\n";
  t += "max_motor_acceleration = " + real(p.max_motor_acceleration) + "\n";
  t += "max_root_speed = " + real(p.max_root_speed) + "\n";
  t += "max_ground_penetration = " + real(p.max_ground_penetration) + "\n";
  t += "max_settle_energy_gain = " + real(p.max_settle_energy_gain) + "\n";
  return t;
}

Result<PluginRequest> ParsePluginRequest(std::string_view text, std::string_view source) {
  PluginRequest request;
  toml::parse_result parsed = toml::parse(text, source);
  if (!parsed) return request;  // the full parse reports the syntax error, with its line
  const toml::node* plugins = parsed.table().get("plugins");
  if (plugins == nullptr) return request;
  const auto where = [&](const toml::node& n, const std::string& key) {
    const auto line = n.source().begin.line;
    return std::string(source) + (line > 0 ? ":" + std::to_string(line) : "") + ": key 'plugins." +
           key + "'";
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
