// The open world's commands: world (run one into a store), replay world (an epoch against
// the next epoch's stored state), and what resume and history --world call.
#pragma once

#include <CLI/CLI.hpp>
#include "cli/figure_output.h"
#include "figure/plots.h"

#include <string>

#include "store/lineage_store.h"
#include "store/world_store.h"

namespace forage::cli {

// After AddStoreCommands: `replay world` joins the replay command.
void AddWorldCommands(CLI::App& app, int* exit_code);

// The world a command names by its --run text, or with none the store's newest world.
Result<store::WorldRecord> ChosenWorld(store::LineageStore& store, const std::string& run);

// `forage history --world`: the census of a world (--run, else the newest) as a table, CSV
// and plot (`plot` and `data` checked by the caller).
int RunWorldHistory(const std::string& db, const std::string& run,
                    const std::optional<FigureOutput>& plot, const std::string& data, bool json);

// --seconds of world and resume: nothing when not given, else a positive, finite number of
// simulated seconds no larger than kMaxWorldSeconds; checked before anything is opened.
inline constexpr double kMaxWorldSeconds = 100 * 365.25 * 24 * 3600;
Result<std::optional<double>> WorldSeconds(const std::string& text);

// `forage resume`: every unfinished world, to its config's seconds or `seconds_text`.

// `threads_text`: --threads, the threads that step island worlds (0: every core).
Result<int> ResumeStoredWorlds(store::LineageStore& store, const std::string& seconds_text,
                               const std::string& threads_text = "1");

// --threads for a world: how many threads step its islands (0: every core).
Result<unsigned> WorldThreads(const std::string& text);

}  // namespace forage::cli
