#pragma once
// The sweep across MPI ranks (CMake option STARLING_MPI; docs/SWEEPS.md, "MPI").
// Rank 0 is the coordinator: it alone reads and writes DIR, hands out runs one
// at a time to the ranks asking for work, and gathers their rows; every other
// rank runs what it is given on `--jobs` threads (default 1 per rank). Every
// rank builds the same run list from the sweep file, so only run indices and
// result rows travel. The files are byte-identical to a threaded sweep's.

#include "starling/sweep/sweep.hpp"

namespace starling::sweep {

/// True when this build has MPI and the process was started by an MPI launcher
/// (mpirun/mpiexec or Slurm srun: OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_RANK set).
bool mpi_launched();
/// Whether this build has MPI support at all.
bool mpi_available();

struct MpiSweepResult {
  bool writer = false;   ///< rank 0 (or a single rank): `outcome` is the sweep's
  int exit_code = 0;     ///< for the other ranks: 0, 2 (bad input) or 130 (stopped)
  SweepOutcome outcome;
};

/// Initialises MPI, runs the sweep over all ranks, finalises MPI.
/// @throws InputError on rank 0 (the others return exit_code 2) for a bad sweep.
MpiSweepResult run_sweep_mpi(const SweepOptions& options);

}  // namespace starling::sweep
