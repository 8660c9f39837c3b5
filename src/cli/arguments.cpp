#include "cli/arguments.h"

#include <cctype>
#include <cstdio>

#include "engine/sim/physics_config.h"
#include "engine/util/number_format.h"
#include "engine/util/text_checks.h"
#include "run/mpi_evaluator.h"

namespace forage::cli {

const CLI::Validator& NonEmptyPath() {
  static const CLI::Validator validator(
      [](std::string& path) {
        return path.empty() ? std::string("an empty path; name a file") : std::string();
      },
      "PATH");
  return validator;
}

std::string ShellWord(const std::string& path) {
  bool plain = !path.empty();
  for (char c : path) {
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '/' || c == '.' ||
                      c == '_' || c == '-' || c == '+' || c == ',');
  }
  if (plain) return path;
  std::string quoted = "'";
  for (char c : path) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

int Fail(const Status& status) {
  // Messages quote what users and stores supplied: print it escaped, never raw.
  std::fprintf(stderr, "forage: error: %s\n", EscapeControl(status.message(), true).c_str());
  return 1;
}

Result<double> FiniteNumber(const std::string& flag, const std::string& text) {
  std::optional<double> v = ParseFiniteDouble(text);
  if (!v) return Status::InvalidInput(flag + ": '" + text + "' is not a finite number");
  return *v;
}

Result<double> TimerSeconds(const std::string& flag, const std::string& text) {
  Result<double> v = FiniteNumber(flag, text);
  if (!v.ok()) return v.status();
  const double step = PhysicsConfig{}.dt;
  if (!(*v >= step) || *v > 3600) {
    return Status::InvalidInput(flag + ": " + text + " s is outside [" + FormatDouble(step) +
                                ", 3600] seconds (at least one physics step)");
  }
  return *v;
}

Result<std::unique_ptr<Evaluator>> EvaluatorFor(const std::string& threads_text) {
  Result<uint64_t> threads = Integer("--threads", threads_text, 0, 1024);
  if (!threads.ok()) return threads.status();
  EvaluatorOptions options;
  options.threads = static_cast<unsigned>(*threads);
  return MakeEvaluator(run::Mpi().active ? "mpi" : "local", options);
}

Result<uint64_t> Integer(const std::string& flag, const std::string& text, uint64_t lo,
                         uint64_t hi) {
  std::optional<uint64_t> v = ParseUint64(text);
  if (!v || *v < lo || *v > hi) {
    return Status::InvalidInput(flag + ": '" + text + "' is not an integer in [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return *v;
}

Result<std::pair<uint64_t, uint64_t>> SeedRange(const std::string& text) {
  const size_t dash = text.find('-');
  const std::string first = dash == std::string::npos ? text : text.substr(0, dash);
  const std::string last = dash == std::string::npos ? text : text.substr(dash + 1);
  Result<uint64_t> a = Integer("--seeds", first, 0, static_cast<uint64_t>(INT64_MAX));
  Result<uint64_t> b = Integer("--seeds", last, 0, static_cast<uint64_t>(INT64_MAX));
  if (!a.ok() || !b.ok() || *b < *a || *b - *a >= 1000) {
    return Status::InvalidInput("--seeds: '" + EscapeControl(text) +
                                "' is not A-B with A <= B, at most 1000 seeds (e.g. 1-5)");
  }
  return std::make_pair(*a, *b);
}

Result<int64_t> PositiveId(const std::string& what, const std::string& text) {
  std::optional<int64_t> v = ParseInt64(text);
  if (!v || *v < 1)
    return Status::InvalidInput(what + ": '" + text + "' is not an id (a positive integer)");
  return *v;
}

Result<std::optional<FoodAblation>> AblationOption(const std::string& text) {
  if (text.empty()) return std::optional<FoodAblation>();
  if (std::optional<FoodAblation> a = ParseFoodAblation(text)) return a;
  return Status::InvalidInput("--ablation: '" + text +
                              "' is not an ablation (expected zero, frozen or decoy)");
}

}  // namespace forage::cli
