// Command-line values parsed with messages that name the flag, and the one way commands fail.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "engine/sim/evaluator.h"
#include "engine/util/status.h"

namespace forage::cli {

// Prints "forage: error: MESSAGE" on stderr and returns the exit status 1.
int Fail(const Status& status);

Result<double> FiniteNumber(const std::string& flag, const std::string& text);
// A time limit of a trial: finite, at least one physics step, at most an hour.
Result<double> TimerSeconds(const std::string& flag, const std::string& text);
// The evaluator a command runs on, from its --threads text (0: every core).
Result<std::unique_ptr<Evaluator>> EvaluatorFor(const std::string& threads_text);

Result<uint64_t> Integer(const std::string& flag, const std::string& text, uint64_t lo,
                         uint64_t hi);
// --seeds "A-B" or "A" (the assay's food seeds, a world batch's world seeds): A <= B, at most
// 1000 seeds, each at most INT64_MAX.
Result<std::pair<uint64_t, uint64_t>> SeedRange(const std::string& text);
// Refuses an empty file name at parse time (`--out ''` must not mean "no output").
const CLI::Validator& NonEmptyPath();

// A path as one shell word, quoted when it needs to be, for the commands forage suggests.
std::string ShellWord(const std::string& path);

// A positive 64-bit id ("1 OR 1=1", "-1", "12abc" are refused).
Result<int64_t> PositiveId(const std::string& what, const std::string& text);

// --ablation's text: nothing when empty (not given), else zero, frozen or decoy.
Result<std::optional<FoodAblation>> AblationOption(const std::string& text);

}  // namespace forage::cli
