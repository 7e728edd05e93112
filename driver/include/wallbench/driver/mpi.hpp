#pragma once
// `mpirun wallbench compare ...` / `srun wallbench compare ...`: the cases of one study spread over
// MPI ranks (docs/compare.md "Running on a cluster"). Rank 0 plans the study, keeps the queue
// (longest case first), runs cases itself like every other rank and writes the tables; ranks 1..N-1
// run what rank 0 hands them, each case still a child `wallbench run` with its own threads and
// timeout, and write each case's record into the shared output folder. Nothing here blocks on MPI
// while it waits (probe and sleep), so a waiting rank costs no CPU the runs need.
//
// Built only when CMake found MPI (WALLBENCH_HAVE_MPI); without it, and when the process was not
// started by an MPI launcher, mpi_start() reports a world of one and nothing else changes.
#include <memory>

#include "wallbench/driver/cases.hpp"
#include "wallbench/driver/scheduler.hpp"

namespace wallbench::driver {

struct MpiWorld {
  bool active = false;  // MPI_Init was called (the process was started by mpirun/srun)
  int rank = 0, size = 1;
  int node_ranks = 1;  // ranks on this rank's node
};

// True when this build has MPI.
bool mpi_built();

// Initialises MPI when this build has it and an MPI launcher started the process (its environment
// has OMPI_COMM_WORLD_SIZE, PMIX_RANK, PMI_RANK or PMI_SIZE); otherwise a world of one.
MpiWorld mpi_start();

// Rank 0: tells every worker that is still waiting to stop, then waits for all ranks (without
// spinning) and finalises. Other ranks: waits and finalises. Harmless when MPI is not active.
void mpi_finish();

// Ranks 1..N-1: runs the cases rank 0 sends (one at a time, each as a child process) until rank 0
// says stop. `exe` is this executable. Returns the rank's exit code (0; 130 when interrupted).
int mpi_worker_loop(const std::string& exe);

// Rank 0: the other ranks as remote slots of the scheduler.
std::unique_ptr<RemoteSlots> mpi_remote_slots();

// The case record a rank writes into <case>/case.json when a case ends (compare_study.cpp).
void write_case_record(const CaseResult& r);

}  // namespace wallbench::driver
