// Evaluation across the ranks of an MPI job (`mpirun -np N forage COMMAND ...`): rank 0 runs
// the command, alone opens the store, and hands evaluations out one job at a time to every
// rank's threads, its own included; the other ranks only evaluate. Results come back with
// the hashes of their genome and spec and are checked before use. Without mpirun nothing here
// runs and forage is a single process (docs/scale-out.md).
#pragma once

#include <string>

namespace forage::run {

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

// On a rank other than 0: evaluates what rank 0 sends until it says stop. The exit code.
int RunMpiWorker();

// On rank 0 before exit: tells every other rank to stop, waits for them, finalises MPI.
void StopMpi();

}  // namespace forage::run
