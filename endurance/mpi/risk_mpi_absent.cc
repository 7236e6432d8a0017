// This build has no MPI: a risk study runs in one process, and asking for MPI says so.
#include <cstdlib>
#include <stdexcept>

#include "endurance/mpi/risk_mpi.h"

namespace simauv::endurance {

bool MpiBuilt() { return false; }

int LauncherWorldSize() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* v = std::getenv(name)) return std::atoi(v);
  return 0;
}

MpiSession::MpiSession() {
  throw std::invalid_argument(
      "MPI is absent from this build of simauv (CMake found no MPI; install libopenmpi-dev and "
      "openmpi-bin and reconfigure): run the study as one process, without mpirun or --mpi");
}

MpiSession::~MpiSession() = default;

std::vector<RiskSample> GatherRiskSamples(const std::vector<RiskSample>& mine, int) { return mine; }

double AllReduceMax(double x) { return x; }

}  // namespace simauv::endurance
