// One epoch of a world as bytes, for running it in another process (an MPI rank) and
// bringing back what happened: the setup as the store holds it (canonical config and
// description texts), the start state with every living organism's genome, and the epoch's
// events with every newborn's genome and mutations. Every double travels bit for bit, so an
// epoch run elsewhere gives the same store as one run here (docs/world.md, "Many worlds").
#pragma once

#include <string>
#include <string_view>

#include "engine/world/world.h"

namespace forage {

// The setup a world is rebuilt from: its stored config text (physics resolved) and
// description text; `where` names them in messages.
Result<WorldSetup> WorldSetupFromTexts(const std::string& config_text,
                                       const std::string& description_text,
                                       const std::string& where);

struct WorldEpochJob {
  std::string config_text, description_text;
  WorldState start;  // with its organisms' genomes
};
std::string EncodeWorldEpochJob(const WorldEpochJob& job);
Result<WorldEpochJob> DecodeWorldEpochJob(std::string_view bytes);

struct WorldEpochOutcome {
  WorldEvents events;  // births with their genomes
  WorldState reached;  // genomes are not carried: the store holds them once the epoch is in
};
std::string EncodeWorldEpochOutcome(const WorldEpochOutcome& outcome);
Result<WorldEpochOutcome> DecodeWorldEpochOutcome(std::string_view bytes);

// Runs the job's epoch, an island world's islands on `threads` threads (any number gives the
// same outcome): what a rank does with a job.
Result<WorldEpochOutcome> RunWorldEpochJob(const WorldEpochJob& job, unsigned threads = 1);

}  // namespace forage
