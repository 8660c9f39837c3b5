#include "engine/forage/steering_assay.h"

#include <cmath>
#include <cstdio>

#include "engine/rng/distributions.h"
#include "engine/rng/philox_stream.h"
#include "engine/util/number_format.h"

namespace forage {
namespace {

// The approach of a simulation's one food: how much closer the root came, m.
double Approach(const SimulationResult& s) {
  if (s.episodes.empty()) return 0.0;
  return s.episodes[0].start_distance - s.episodes[0].end_distance;
}

// Two decimals, for the one-line reading (the JSON keeps every bit).
std::string Fixed(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

std::string JsonArray(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + FormatDouble(v[i]);
  return s + "]";
}

std::string JsonArray(const std::vector<uint32_t>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}

// Quotes and backslashes only: the assay JSON is stored, and its reading holds " < ", which
// the viewer pages' JsonString would escape and so change the stored bytes.
std::string StoredJsonString(const std::string& text) {
  std::string s = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') s += '\\';
    s += c;
  }
  return s + "\"";
}

}  // namespace

double SignFlipPValue(const std::vector<double>& differences, uint32_t permutations,
                      uint64_t seed) {
  double observed = 0;
  for (double d : differences) observed += d;
  RandomStream stream(seed, Purpose::kValidation, 0x61737361u /* "assa" */);
  uint64_t at_least = 1;
  for (uint32_t k = 0; k < permutations; ++k) {
    double sum = 0;
    uint64_t bits = 0;
    for (size_t i = 0; i < differences.size(); ++i) {
      if (i % 64 == 0) bits = stream.NextU64();
      sum += (bits & 1) ? differences[i] : -differences[i];
      bits >>= 1;
    }
    if (sum >= observed) ++at_least;
  }
  return static_cast<double>(at_least) / (static_cast<double>(permutations) + 1.0);
}

std::string AssaySettings::ProtocolText(const EvaluationSpec& spec) const {
  return "directions " + std::to_string(directions) + " seeds " + std::to_string(first_seed) + "-" +
         std::to_string(last_seed) + " ablation " + std::string(Name(ablation)) + " permutations " +
         std::to_string(permutations) + " alpha " + FormatDouble(alpha) + " share " +
         FormatDouble(min_direction_share) + " approach " + FormatDouble(min_approach) + " timer " +
         FormatDouble(spec.timer) + " distance " + FormatDouble(spec.food_distance) + " noise " +
         FormatDouble(spec.noise) + " radius " + FormatDouble(spec.absorption_radius) + " settle " +
         FormatDouble(spec.settle_time) + " sensors " + spec.sensors;
}

Status Validate(const AssaySettings& s) {
  if (s.directions != 1 && s.directions != 2 && s.directions != 4 && s.directions != 8)
    return Status::InvalidInput("directions " + std::to_string(s.directions) +
                                " is not one of 1, 2, 4, 8");
  if (s.last_seed < s.first_seed)
    return Status::InvalidInput("seeds " + std::to_string(s.first_seed) + "-" +
                                std::to_string(s.last_seed) + ": the last is below the first");
  if (s.last_seed - s.first_seed >= 1000)
    return Status::InvalidInput("seeds " + std::to_string(s.first_seed) + "-" +
                                std::to_string(s.last_seed) + ": at most 1000 seeds");
  if (s.permutations < 100 || s.permutations > 10000000)
    return Status::InvalidInput("permutations " + std::to_string(s.permutations) +
                                " is outside [100, 10000000]");
  if (!(s.alpha > 0 && s.alpha < 1))
    return Status::InvalidInput("alpha " + FormatDouble(s.alpha) + " is outside (0, 1)");
  if (!(s.min_approach >= 0 && s.min_approach < 1e4))
    return Status::InvalidInput("minimum approach " + FormatDouble(s.min_approach) +
                                " is outside [0, 10000) m");
  if (!(s.min_direction_share >= 0 && s.min_direction_share <= 1))
    return Status::InvalidInput("direction share " + FormatDouble(s.min_direction_share) +
                                " is outside [0, 1]");
  return Status::Ok();
}

Result<AssayReport> RunSteeringAssay(const Genome& genome, const EvaluationSpec& spec,
                                     const AssaySettings& settings, const PhysicsConfig& physics,
                                     const GrowthOptions& growth, const Evaluator& evaluator,
                                     const ProgressCallback& progress, FinishedJobs* finished) {
  if (Status s = Validate(settings); !s.ok()) return s;
  EvaluationSpec base = spec;
  base.placement = "directional";
  base.directions = settings.directions;
  base.foods_per_simulation = 1;
  base.fixed_foods.clear();
  base.end_when_decided = true;  // nothing after the one absorption changes the approach
  const Knockout ablated{{}, true, settings.ablation};
  std::vector<EvaluationJob> jobs;
  for (uint64_t seed = settings.first_seed;; ++seed) {
    EvaluationSpec one = base;
    one.food_seed = seed;
    jobs.push_back({&genome, one, nullptr});
    jobs.push_back({&genome, one, &ablated});
    if (seed == settings.last_seed) break;
  }
  Result<std::vector<EvaluationResult>> results =
      EvaluateEach(jobs, physics, growth, evaluator, progress, finished);
  if (!results.ok()) return results.status();
  AssayReport report;
  if (!(*results)[0].valid) {
    report.invalid_reason = (*results)[0].invalid_reason;
    return report;
  }
  report.valid = true;
  const uint32_t k = settings.directions;
  const double seeds = settings.seeds();
  report.intact.assign(k, 0.0);
  report.ablated.assign(k, 0.0);
  report.intact_absorbed.assign(k, 0);
  report.ablated_absorbed.assign(k, 0);
  std::vector<double> differences;
  for (size_t j = 0; j < results->size(); j += 2) {
    const EvaluationResult& on = (*results)[j];
    const EvaluationResult& off = (*results)[j + 1];
    for (uint32_t d = 0; d < k; ++d) {
      const double a = Approach(on.simulations[d]), b = Approach(off.simulations[d]);
      report.intact[d] += a / seeds;
      report.ablated[d] += b / seeds;
      report.intact_absorbed[d] += on.simulations[d].foods_absorbed;
      report.ablated_absorbed[d] += off.simulations[d].foods_absorbed;
      report.mean_intact += a;
      report.mean_ablated += b;
      differences.push_back(a - b);
    }
  }
  const auto pairs = static_cast<double>(differences.size());
  report.mean_intact /= pairs;
  report.mean_ablated /= pairs;
  for (double a : report.intact) report.directions_approached += a >= settings.min_approach ? 1 : 0;
  report.p_value = SignFlipPValue(differences, settings.permutations, settings.first_seed);
  const auto needed =
      static_cast<uint32_t>(std::ceil(settings.min_direction_share * static_cast<double>(k)));
  const bool significant = report.p_value < settings.alpha;
  const bool general = report.directions_approached >= needed;
  report.steers = significant && general;
  report.reading = std::string(report.steers ? "steers" : "does not steer") +
                   ": approaches food in " + std::to_string(report.directions_approached) + " of " +
                   std::to_string(k) + " directions by " + FormatDouble(settings.min_approach) +
                   " m or more (mean " + Fixed(report.mean_intact, 2) + " m; " +
                   std::to_string(needed) + " needed), " + Fixed(report.mean_ablated, 2) +
                   " m with its food sensors ablated (" + std::string(Name(settings.ablation)) +
                   "); paired sign-flip test p = " + FormatDouble(report.p_value) +
                   (significant ? " < " : " >= ") + FormatDouble(settings.alpha);
  return report;
}

std::string AssayJson(const AssayReport& r, const AssaySettings& s) {
  std::string j = "{\"steers\": " + std::string(r.steers ? "true" : "false");
  j += ", \"p_value\": " + FormatDouble(r.p_value);
  j += ", \"test\": \"one-sided paired sign-flip test of intact minus ablated approach\"";
  j += ", \"alpha\": " + FormatDouble(s.alpha);
  j += ", \"min_direction_share\": " + FormatDouble(s.min_direction_share);
  j += ", \"min_approach\": " + FormatDouble(s.min_approach);
  j += ", \"directions\": " + std::to_string(s.directions);
  j += ", \"seeds\": [" + std::to_string(s.first_seed) + ", " + std::to_string(s.last_seed) + "]";
  j += ", \"ablation\": \"" + std::string(Name(s.ablation)) + "\"";
  j += ", \"permutations\": " + std::to_string(s.permutations);
  j += ", \"intact\": " + JsonArray(r.intact);
  j += ", \"ablated\": " + JsonArray(r.ablated);
  j += ", \"intact_absorbed\": " + JsonArray(r.intact_absorbed);
  j += ", \"ablated_absorbed\": " + JsonArray(r.ablated_absorbed);
  j += ", \"mean_intact\": " + FormatDouble(r.mean_intact);
  j += ", \"mean_ablated\": " + FormatDouble(r.mean_ablated);
  j += ", \"directions_approached\": " + std::to_string(r.directions_approached);
  j += ", \"reading\": " + StoredJsonString(r.reading) + "}";
  return j;
}

}  // namespace forage
