#include "cli/eval_spec_options.h"

#include "cli/arguments.h"
#include "cli/file_input.h"
#include "engine/fitness/fitness_function.h"
#include "engine/genome/limits.h"
#include "engine/util/number_format.h"
#include "engine/util/text_checks.h"

namespace forage::cli {
namespace {

Result<uint64_t> Unsigned(const std::string& flag, const std::string& text, uint64_t max) {
  std::optional<uint64_t> v = ParseUint64(text);
  if (!v || *v > max) {
    return Status::InvalidInput(flag + ": '" + text + "' is not an integer in [0, " +
                                std::to_string(max) + "]");
  }
  return *v;
}

}  // namespace

Result<EvaluationSpec> BuildSpec(const SpecOptions& o) {
  EvaluationSpec spec;
  Result<uint64_t> seed = Unsigned("--seed", o.seed, UINT64_MAX);
  if (!seed.ok()) return seed.status();
  spec.food_seed = *seed;
  Result<uint64_t> k = Unsigned("--directions", o.directions, 64);
  if (!k.ok()) return k.status();
  spec.directions = static_cast<uint32_t>(*k);
  Result<uint64_t> foods = Unsigned("--foods", o.foods, 100);
  if (!foods.ok()) return foods.status();
  spec.foods_per_simulation = static_cast<uint32_t>(*foods);
  if (o.random_placement && !o.noise.empty()) {
    return Status::InvalidInput("--noise and --random-placement exclude each other");
  }
  if (o.random_placement) spec.placement = "random";
  if (!o.noise.empty()) {
    Result<double> noise = FiniteNumber("--noise", o.noise);
    if (!noise.ok()) return noise.status();
    if (*noise < 0)
      return Status::InvalidInput("--noise: " + o.noise +
                                  " is negative (expected a fraction >= 0, e.g. 0.05 for 5 %)");
    spec.noise = *noise;
  }
  Result<double> distance = FiniteNumber("--food-distance", o.food_distance);
  if (!distance.ok()) return distance.status();
  spec.food_distance = *distance;
  Result<double> timer = TimerSeconds("--timer", o.timer);
  if (!timer.ok()) return timer.status();
  spec.timer = *timer;
  Result<double> radius = FiniteNumber("--radius", o.radius);
  if (!radius.ok()) return radius.status();
  if (!(*radius > 0)) return Status::InvalidInput("--radius: " + o.radius + " must be > 0 metres");
  spec.absorption_radius = *radius;
  Result<double> settle = FiniteNumber("--settle", o.settle);
  if (!settle.ok()) return settle.status();
  if (*settle < 0) return Status::InvalidInput("--settle: " + o.settle + " must be >= 0 seconds");
  spec.settle_time = *settle;
  spec.fitness = o.fitness;
  if (FindFitnessFunction(spec.fitness) == nullptr) {
    return Status::InvalidInput("--fitness: unknown fitness function '" + EscapeControl(o.fitness) +
                                "' (expected " + FitnessFunctions().Names() +
                                ", or a plugin's: forage plugins lists them)");
  }
  if (Status s = Validate(spec); !s.ok()) return s;
  return spec;
}

Result<EvaluationSpec> OverrideSpec(const CLI::App& command, const SpecOptions& o,
                                    EvaluationSpec stored, std::string* changed) {
  changed->clear();
  if (!SpecOptionGiven(command)) return stored;
  if (!o.description_file.empty()) {
    return Status::InvalidInput(
        "--description applies to a genome file; a stored organism grows under its "
        "experiment's description");
  }
  if (o.random_placement && !o.noise.empty()) {
    return Status::InvalidInput("--noise and --random-placement exclude each other");
  }
  // The given options parsed (and checked) as BuildSpec does; only they are copied over.
  SpecOptions given = o;
  given.fitness = command.get_option("--fitness")->count() > 0 ? o.fitness : stored.fitness;
  Result<EvaluationSpec> parsed = BuildSpec(given);
  if (!parsed.ok()) return parsed.status();
  const EvaluationSpec& p = *parsed;
  auto given_flag = [&](const char* flag) {
    if (command.get_option(flag)->count() == 0) return false;
    *changed += (changed->empty() ? "" : " ") + std::string(flag);
    return true;
  };
  if (given_flag("--seed")) stored.food_seed = p.food_seed;
  if (given_flag("--directions")) stored.directions = p.directions;
  if (given_flag("--foods")) stored.foods_per_simulation = p.foods_per_simulation;
  if (given_flag("--noise")) {
    stored.noise = p.noise;
    if (stored.placement == "random") stored.placement = "directional";
  }
  if (given_flag("--random-placement")) stored.placement = "random";
  if (given_flag("--food-distance")) stored.food_distance = p.food_distance;
  if (given_flag("--timer")) stored.timer = p.timer;
  if (given_flag("--radius")) stored.absorption_radius = p.absorption_radius;
  if (given_flag("--settle")) stored.settle_time = p.settle_time;
  if (given_flag("--fitness")) stored.fitness = p.fitness;
  if (Status s = Validate(stored); !s.ok()) return s;
  return stored;
}

std::string DescribeProtocol(const EvaluationSpec& s) {
  std::string text = s.placement == "random"
                         ? std::to_string(s.directions) + " simulations x " +
                               std::to_string(s.foods_per_simulation) + " foods placed at random"
                         : std::to_string(s.directions) + " directions x " +
                               std::to_string(s.foods_per_simulation) + " foods at " +
                               FormatDouble(s.food_distance) + " m (" + s.placement + ", noise " +
                               FormatDouble(s.noise) + ")";
  text += ", timer " + FormatDouble(s.timer) + " s, radius " + FormatDouble(s.absorption_radius) +
          " m, settle " + FormatDouble(s.settle_time) + " s, fitness " + s.fitness + ", sensors " +
          s.sensors + ", first food from " +
          (s.first_food_from == FoodAnchor::kActivation ? "activation" : "birth") +
          ", one shuffle seed per " +
          (s.shuffle == ShuffleScope::kEvaluation ? "evaluation" : "simulation") + ", food seed " +
          std::to_string(s.food_seed);
  return text;
}

Result<Description> LoadDescription(const SpecOptions& o) {
  if (o.description_file.empty()) return DefaultDescription();
  Result<std::string> text = ReadInputFile(o.description_file, limits::kMaxDescriptionBytes);
  if (!text.ok()) return text.status();
  return ParseDescription(*text, o.description_file);
}

namespace {
constexpr const char* kGroup = "Evaluation";
}  // namespace

std::optional<std::string> SpecOptionGiven(const CLI::App& command) {
  for (const CLI::Option* option : command.get_options()) {
    if (option->get_group() == kGroup && option->count() > 0) return option->get_name();
  }
  return std::nullopt;
}

void AddSpecOptions(CLI::App* command, SpecOptions& o) {
  const size_t before = command->get_options().size();
  command->add_option("--seed", o.seed, "Evaluation seed: food noise and placement, solver shuffle")
      ->capture_default_str();
  command
      ->add_option("--directions", o.directions,
                   "K primary directions (1, 2, 4, 8); simulations under random placement")
      ->capture_default_str();
  command->add_option("--foods", o.foods, "Food sources in sequence per simulation")
      ->capture_default_str();
  command->add_option("--noise", o.noise,
                      "Placement noise as a fraction of the food distance (default 0.001)");
  command->add_flag("--random-placement", o.random_placement,
                    "Foods uniformly in a 20 x 20 m square, none within 4 m");
  command
      ->add_option("--food-distance", o.food_distance,
                   "Metres from the organism to each food source")
      ->capture_default_str();
  command->add_option("--timer", o.timer, "Seconds to reach each food source")
      ->capture_default_str();
  command->add_option("--radius", o.radius, "Absorption radius in metres (ground plane)")
      ->capture_default_str();
  command
      ->add_option("--settle", o.settle,
                   "Seconds of the activation sequence (brain off, motors holding)")
      ->capture_default_str();
  command
      ->add_option("--fitness", o.fitness,
                   "Fitness function a, b or c (docs/protocol.md section 5)")
      ->capture_default_str();
  command
      ->add_option("--description", o.description_file,
                   "Genome description (block cap, size bounds)")
      ->check(NonEmptyPath());
  std::vector<CLI::Option*> options = command->get_options();
  for (size_t k = before; k < options.size(); ++k) options[k]->group(kGroup);
}

}  // namespace forage::cli
