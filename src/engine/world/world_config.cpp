#include "engine/world/world_config.h"

#include "engine/util/text_checks.h"

#include "engine/util/toml_text.h"

#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "engine/evolve/experiment_config.h"
#include "engine/util/number_format.h"

namespace forage {

using toml_text::Quoted;
using toml_text::RealText;
using toml_text::TypeError;
using toml_text::Where;

std::string_view DefaultWorldTextEmbedded();  // generated from experiments/world/default.toml

std::string_view DefaultWorldText() {
  return DefaultWorldTextEmbedded();
}

namespace {

// Steps in `seconds` at step `dt`, or 0 when it is not a whole number of steps.
uint64_t WholeSteps(double seconds, double dt) {
  const double steps = seconds / dt;
  const double rounded = std::round(steps);
  if (!(rounded >= 1) || std::fabs(steps - rounded) > 1e-6 * rounded) return 0;
  return static_cast<uint64_t>(rounded);
}

struct Key {
  std::string name;
  std::string type;
  std::function<Status(const toml::node&, WorldConfig&, const std::string& where)> read;
  std::function<std::string(const WorldConfig&)> write;
};

// A number in [lo, hi]; `positive` excludes 0.
Key Real(std::string name, double lo, double hi, double WorldConfig::*field,
         bool positive = false) {
  Key k{name, "number", nullptr, nullptr};
  k.read = [=](const toml::node& n, WorldConfig& c, const std::string& where) -> Status {
    std::optional<double> v;
    if (auto f = n.value_exact<double>()) v = *f;
    if (auto i = n.value_exact<int64_t>()) v = static_cast<double>(*i);
    if (!v) return TypeError(where, "a number", n);
    if (!std::isfinite(*v) || *v < lo || *v > hi || (positive && !(*v > 0))) {
      return Status::InvalidInput(where + ": " + FormatDouble(*v) + " is outside " +
                                  (positive ? "(" : "[") + FormatDouble(lo) + ", " +
                                  FormatDouble(hi) + "]");
    }
    c.*field = *v;
    return Status::Ok();
  };
  k.write = [field](const WorldConfig& c) { return RealText(c.*field); };
  return k;
}

template <typename T>
Key Integer(std::string name, int64_t lo, int64_t hi, T WorldConfig::*field) {
  Key k{name, "integer", nullptr, nullptr};
  k.read = [=](const toml::node& n, WorldConfig& c, const std::string& where) -> Status {
    const auto v = n.value_exact<int64_t>();
    if (!v) return TypeError(where, "an integer", n);
    if (*v < lo || *v > hi) {
      return Status::InvalidInput(where + ": " + std::to_string(*v) + " is outside [" +
                                  std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    c.*field = static_cast<T>(*v);
    return Status::Ok();
  };
  k.write = [field](const WorldConfig& c) { return std::to_string(c.*field); };
  return k;
}

Key Text(std::string name, std::string WorldConfig::*field) {
  Key k{name, "string", nullptr, nullptr};
  k.read = [=](const toml::node& n, WorldConfig& c, const std::string& where) -> Status {
    const auto v = n.value_exact<std::string>();
    if (!v) return TypeError(where, "a string", n);
    if (v->size() > 4096) return Status::InvalidInput(where + ": longer than 4096 characters");
    // DEL and C1 controls too: a name is printed and stored, and must not drive a terminal.
    if (std::string problem = ControlCharacterProblem(*v, where); !problem.empty())
      return Status::InvalidInput(problem);
    c.*field = *v;
    return Status::Ok();
  };
  k.write = [field](const WorldConfig& c) { return Quoted(c.*field); };
  return k;
}

Key Boolean(std::string name, bool WorldConfig::*field) {
  Key k{name, "boolean", nullptr, nullptr};
  k.read = [=](const toml::node& n, WorldConfig& c, const std::string& where) -> Status {
    const auto v = n.value_exact<bool>();
    if (!v) return TypeError(where, "true or false", n);
    c.*field = *v;
    return Status::Ok();
  };
  k.write = [field](const WorldConfig& c) { return std::string(c.*field ? "true" : "false"); };
  return k;
}

const std::vector<Key>& Schema() {
  static const std::vector<Key> keys = [] {
    using C = WorldConfig;
    std::vector<Key> k;
    k.push_back(Text("world.name", &C::name));
    k.push_back(Integer("world.seed", 0, INT64_MAX, &C::seed));
    k.push_back(Real("world.seconds", 0, 1e7, &C::seconds, true));
    k.push_back(Real("world.size", 0, 10000, &C::size, true));
    k.push_back(Boolean("world.collisions", &C::collisions));
    k.push_back(Real("world.epoch", 0, 1e6, &C::epoch, true));
    k.push_back(Real("world.census", 0, 1e6, &C::census, true));
    k.push_back(Real("food.rate", 0, 1000, &C::food_rate, true));
    k.push_back(Integer("food.max_items", 0, 100000, &C::food_max));
    k.push_back(Real("food.energy", 0, 1e9, &C::food_energy));
    k.push_back(Real("food.absorption_radius", 0, 1000, &C::absorption_radius, true));
    k.push_back(Real("food.margin", 0, 1000, &C::food_margin));
    k.push_back(Real("energy.initial", 0, 1e9, &C::initial_energy, true));
    k.push_back(Real("energy.basal", 0, 1e9, &C::basal_cost));
    k.push_back(Real("energy.motor", 0, 1e9, &C::motor_cost));
    k.push_back(Real("energy.reproduce_at", 0, 1e12, &C::reproduce_at, true));
    k.push_back(Real("energy.child_share", 0, 1, &C::child_share, true));
    k.push_back(Real("energy.max_age", 0, 1e7, &C::max_age, true));
    k.push_back(Text("population.seed", &C::seed_organism));
    k.push_back(Text("population.genome", &C::genome));
    k.push_back(Integer("population.founders", 1, 100000, &C::founders));
    k.push_back(Integer("population.cap", 1, 100000, &C::cap));
    k.push_back(Real("population.birth_distance", 0, 1000, &C::birth_distance));
    k.push_back(Real("population.settle", 0, 1e4, &C::settle));
    return k;
  }();
  return keys;
}

// The canonical [physics] table of a stage config with these physics.
// Line `line` (from 1) of `text`, without its end.
std::string LineOf(std::string_view text, size_t line) {
  size_t start = 0;
  for (size_t i = 1; i < line && start != std::string_view::npos; ++i) {
    start = text.find('\n', start);
    if (start != std::string_view::npos) ++start;
  }
  if (start == std::string_view::npos) return "";
  const size_t end = text.find('\n', start);
  return std::string(text.substr(start, end == std::string_view::npos ? end : end - start));
}

std::string PhysicsSection(const PhysicsConfig& physics) {
  ExperimentConfig c;
  c.physics = physics;
  const std::string text = CanonicalConfigText(c);
  const size_t start = text.find("[physics]\n");
  if (start == std::string::npos) return "";
  const size_t end = text.find("\n[", start + 1);
  return text.substr(start, end == std::string::npos ? std::string::npos : end + 1 - start);
}

}  // namespace

uint64_t WorldConfig::steps() const {
  return WholeSteps(seconds, physics.dt);
}
uint64_t WorldConfig::epoch_steps() const {
  return WholeSteps(epoch, physics.dt);
}
uint64_t WorldConfig::census_steps() const {
  return WholeSteps(census, physics.dt);
}
uint64_t WorldConfig::food_period_steps() const {
  return std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(1.0 / (food_rate * physics.dt))));
}
uint64_t WorldConfig::settle_steps() const {
  return static_cast<uint64_t>(std::llround(settle / physics.dt));
}
uint64_t WorldConfig::max_age_steps() const {
  return std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(max_age / physics.dt)));
}

Status ValidateWorldConfig(const WorldConfig& c) {
  if (c.seed > static_cast<uint64_t>(INT64_MAX))
    return Status::InvalidInput("world.seed: " + std::to_string(c.seed) + " exceeds 2^63 - 1");
  if (!(c.seconds > 0) || !std::isfinite(c.seconds))
    return Status::InvalidInput("world.seconds: " + FormatDouble(c.seconds) + " is not positive");
  if (c.epoch_steps() == 0) {
    return Status::InvalidInput("world.epoch: " + FormatDouble(c.epoch) +
                                " s is not a whole number of physics steps (physics.dt = " +
                                FormatDouble(c.physics.dt) + " s)");
  }
  if (c.census_steps() == 0 || c.epoch_steps() % c.census_steps() != 0) {
    return Status::InvalidInput("world.census: " + FormatDouble(c.census) +
                                " s does not divide world.epoch (" + FormatDouble(c.epoch) +
                                " s) into whole censuses");
  }
  if (c.steps() == 0 || c.steps() % c.epoch_steps() != 0) {
    return Status::InvalidInput(
        "world.seconds: " + FormatDouble(c.seconds) +
        " s is not a whole number of epochs (world.epoch = " + FormatDouble(c.epoch) + " s)");
  }
  if (!(c.food_margin * 2 < c.size)) {
    return Status::InvalidInput("food.margin: " + FormatDouble(c.food_margin) +
                                " m leaves no ground inside walls " + FormatDouble(c.size) +
                                " m apart (world.size)");
  }
  if (c.founders > c.cap) {
    return Status::InvalidInput("population.founders: " + std::to_string(c.founders) +
                                " exceeds population.cap (" + std::to_string(c.cap) + ")");
  }
  if (!c.genome.empty() && !c.seed_organism.empty()) {
    return Status::InvalidInput("population.genome: set together with population.seed ('" +
                                c.seed_organism + "'); give one (set seed = \"\" with a genome)");
  }
  if (c.genome.empty() && c.seed_organism.empty())
    return Status::InvalidInput("population.seed: empty, and no population.genome either");
  if (c.physics.dt <= 0 || !std::isfinite(c.physics.dt))
    return Status::InvalidInput("physics.dt: " + FormatDouble(c.physics.dt) + " is not positive");
  return Status::Ok();
}

Result<WorldConfig> ParseWorldConfig(std::string_view text, std::string_view source) {
  if (text.size() > (1u << 20)) {
    return Status::LimitExceeded(std::string(source) + ": larger than the 1 MiB limit for configs");
  }
  if (text.find('\0') != std::string_view::npos) {
    return Status::InvalidInput(std::string(source) +
                                ": holds a NUL byte: not a TOML text (a binary file?)");
  }
  Result<toml::table> parsed = toml_text::Parse(text, source);
  if (!parsed.ok()) return parsed.status();
  const toml::table& root = *parsed;
  std::map<std::string, const Key*> by_name;
  for (const Key& k : Schema()) by_name[k.name] = &k;
  const std::set<std::string> sections{"world", "food", "energy", "population", "physics"};
  WorldConfig config;
  for (const auto& [section_key, section_node] : root) {
    const std::string section(section_key.str());
    if (sections.count(section) == 0) {
      return Status::InvalidInput(Where(source, section_node, section) +
                                  ": unknown section (expected world, food, energy, population "
                                  "or physics)");
    }
    const toml::table* table = section_node.as_table();
    if (table == nullptr)
      return TypeError(Where(source, section_node, section), "a [section] table", section_node);
    if (section == "physics") {
      // Each physics key is read by a stage config's own parser, from its line of the file,
      // so that world physics mean what stage physics mean; its messages keep the line.
      for (const auto& [key, node] : *table) {
        const auto line = node.source().begin.line;
        std::string text_line = LineOf(text, line);
        if (text_line.rfind("physics.", 0) == 0) text_line = text_line.substr(8);
        const std::string mini = "[physics]\n" + text_line + "\n";
        Result<ExperimentConfig> checked = ParseExperimentConfig(mini, source);
        if (!checked.ok()) {
          std::string message = checked.status().message();
          const std::string wrong = std::string(source) + ":2:";
          if (message.rfind(wrong, 0) == 0)
            message = std::string(source) + ":" + std::to_string(line) + ":" +
                      message.substr(wrong.size());
          return Status::InvalidInput(message);
        }
        config.physics_keys.emplace_back(key.str());
        config.physics_text += text_line + "\n";
      }
      continue;
    }
    for (const auto& [key, node] : *table) {
      const std::string name = section + "." + std::string(key.str());
      const auto it = by_name.find(name);
      if (it == by_name.end()) {
        std::string expected;
        for (const Key& k : Schema()) {
          if (k.name.rfind(section + ".", 0) == 0)
            expected += (expected.empty() ? "" : ", ") + k.name.substr(section.size() + 1);
        }
        return Status::InvalidInput(Where(source, node, name) +
                                    ": unknown key (expected one of: " + expected + ")");
      }
      if (Status s = it->second->read(node, config, Where(source, node, name)); !s.ok()) return s;
    }
  }
  // The physics keys are checked now (against the defaults), so that a typo is named with the
  // file; ResolveWorldPhysics applies them to the seed's physics later.
  if (Status s = ResolveWorldPhysics(config, PhysicsConfig{}, source); !s.ok()) return s;
  if (Status s = ValidateWorldConfig(config); !s.ok()) return s.WithContext(std::string(source));
  return config;
}

Status ResolveWorldPhysics(WorldConfig& config, const PhysicsConfig& base,
                           std::string_view source) {
  // The file's keys take their values from the file, every other key from `base`.
  Result<ExperimentConfig> own = ParseExperimentConfig("[physics]\n" + config.physics_text, source);
  if (!own.ok()) return own.status();
  auto key_of = [](const std::string& line) { return line.substr(0, line.find(' ')); };
  std::string merged = "[physics]\n";
  for (const auto& [lines, from_file] :
       {std::pair{PhysicsSection(base), false}, std::pair{PhysicsSection(own->physics), true}}) {
    std::istringstream in(lines);
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '[') continue;
      bool set = false;
      for (const std::string& k : config.physics_keys) set |= k == key_of(line);
      if (set == from_file) merged += line + "\n";
    }
  }
  Result<ExperimentConfig> parsed = ParseExperimentConfig(merged, source);
  if (!parsed.ok()) return parsed.status();
  config.physics = parsed->physics;
  return Status::Ok();
}

std::string CanonicalWorldText(const WorldConfig& config) {
  std::string out;
  std::string section;
  for (const Key& k : Schema()) {
    const std::string s = k.name.substr(0, k.name.find('.'));
    if (s != section) {
      out += (section.empty() ? "" : "\n") + std::string("[") + s + "]\n";
      section = s;
    }
    out += k.name.substr(k.name.find('.') + 1) + " = " + k.write(config) + "\n";
  }
  return out + "\n" + PhysicsSection(config.physics);
}

}  // namespace forage
