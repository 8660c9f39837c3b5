// Evaluation across the ranks of an MPI job (`mpirun -np N forage COMMAND ...`): rank 0 runs
// the command, alone opens the store, and hands evaluations out one job at a time to every
// rank's threads, its own included; the other ranks only evaluate. Results come back with
// the hashes of their genome and spec and are checked before use. Without mpirun nothing here
// runs and forage is a single process (docs/scale-out.md).
#pragma once

#include <memory>
#include <string>

#include "engine/util/status.h"

namespace forage::run {

class WorldEpochRunner;  // world_epoch_runner.h

struct MpiWorld {
  bool active = false;  // started by mpirun with more than one rank
  int rank = 0;
  int size = 1;
};

// First thing in main: under mpirun (OpenMPI's or a PMI launcher's environment) initialises
// MPI and registers the "mpi" evaluator. Without it, or when forage was built without MPI,
// returns an inactive world and touches nothing.
MpiWorld StartMpi(int* argc, char*** argv);
const MpiWorld& Mpi();

// Under mpirun, on rank 0: the epochs of `worlds` worlds run on every rank, `threads` worlds
// at once on each (0: every core), rank 0's share on its own threads, which step the islands
// of an island world when there are fewer worlds than threads, as LocalRunnerFor does
// (docs/world.md, "Many worlds"). Each epoch comes back with the hash of the job it answers,
// checked before it is used.
Result<std::unique_ptr<WorldEpochRunner>> MakeMpiWorldRunner(unsigned threads, size_t worlds);

// On a rank other than 0: evaluates what rank 0 sends until it says stop. The exit code.
int RunMpiWorker();

// On rank 0 before exit: tells every other rank to stop, waits for them, finalises MPI.
void StopMpi();

}  // namespace forage::run
