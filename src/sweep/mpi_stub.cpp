// Built without STARLING_MPI: a sweep started by an MPI launcher on several
// ranks is refused (each rank would otherwise run the whole sweep into DIR).

#include <cstdlib>
#include <string>

#include "starling/common/errors.hpp"
#include "starling/sweep/mpi_sweep.hpp"

namespace starling::sweep {

namespace {
int env_int(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : 0;
}
}  // namespace

bool mpi_available() { return false; }
bool mpi_launched() { return env_int("OMPI_COMM_WORLD_SIZE") > 1 || env_int("PMI_SIZE") > 1; }

MpiSweepResult run_sweep_mpi(const SweepOptions&) {
  throw InputError("started on several MPI ranks, but this starling was built without MPI; "
                   "rebuild with -DSTARLING_MPI=ON (docs/SWEEPS.md, \"MPI\")");
}

}  // namespace starling::sweep
