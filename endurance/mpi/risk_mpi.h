// A risk study across processes (MPI): the session, and the gather of every rank's samples on
// rank 0.  Built against Open MPI when CMake finds it (risk_mpi.cc), else a stub that says MPI
// is absent (risk_mpi_absent.cc); nothing else in simauv includes an MPI header.
#pragma once

#include <vector>

#include "endurance/risk.h"

namespace simauv::endurance {

/// Whether this build has MPI.
bool MpiBuilt();

/// The number of processes mpirun (Open MPI, or a PMI launcher) says it started, from the
/// environment (OMPI_COMM_WORLD_SIZE, PMI_SIZE); 0 when not started by a launcher.
int LauncherWorldSize();

/// MPI for the lifetime of the object: MPI_Init on construction, MPI_Finalize on destruction.
class MpiSession {
 public:
  /// @throws std::invalid_argument when the build has no MPI (the message says so)
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

/// Every rank's samples, on rank 0 (in rank order; SummarizeRisk orders them); the other ranks
/// get an empty list.  `inputs`: RiskInputs::scalars.size().  Collective: every rank calls it.
std::vector<RiskSample> GatherRiskSamples(const std::vector<RiskSample>& mine, int inputs);

/// The largest of a value over the ranks, on every rank (the study's wall time).  Collective.
double AllReduceMax(double x);

}  // namespace simauv::endurance
