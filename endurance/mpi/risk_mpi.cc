// A risk study across MPI processes: the session and the gather of samples on rank 0.
#include <mpi.h>

#include <cstdlib>
#include <stdexcept>

#include "endurance/mpi/risk_mpi.h"

namespace simauv::endurance {

// Every call goes through the profiling names PMPI_*: the sequential MUMPS that Ipopt links
// (libdmumps_seq, libmumps_common_seq) exports a fake MPI_Init, MPI_Comm_rank and MPI_Finalize
// for its own use, which come first in the link order and would answer rank 0 on every rank.

bool MpiBuilt() { return true; }

int LauncherWorldSize() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* v = std::getenv(name)) return std::atoi(v);
  return 0;
}

MpiSession::MpiSession() {
  int initialized = 0;
  PMPI_Initialized(&initialized);
  if (!initialized) {
    int provided = 0;
    // Worker threads run cases; only the main thread calls MPI.
    PMPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  }
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  PMPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  int finalized = 0;
  PMPI_Finalized(&finalized);
  if (!finalized) PMPI_Finalize();
}

std::vector<RiskSample> GatherRiskSamples(const std::vector<RiskSample>& mine, int inputs) {
  int rank = 0, size = 1;
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
  PMPI_Comm_size(MPI_COMM_WORLD, &size);
  const int width = RiskSample::PackedSize(inputs);
  std::vector<double> flat;
  flat.reserve(mine.size() * width);
  for (const RiskSample& s : mine) {
    std::vector<double> p = s.Pack();
    p.resize(width, 0.0);  // block 1+ samples carry no inputs: padded to the fixed width
    flat.insert(flat.end(), p.begin(), p.end());
  }
  const int count = static_cast<int>(flat.size());
  std::vector<int> counts(size), displs(size);
  PMPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<double> all;
  if (rank == 0) {
    long long total = 0;
    for (int r = 0; r < size; ++r) {
      displs[r] = static_cast<int>(total);
      total += counts[r];
    }
    if (total > 2147483647LL) throw std::invalid_argument("too many samples to gather in one message");
    all.resize(total);
  }
  PMPI_Gatherv(flat.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0,
      MPI_COMM_WORLD);
  std::vector<RiskSample> out;
  if (rank == 0)
    for (std::size_t i = 0; i + width <= all.size(); i += width)
      out.push_back(RiskSample::Unpack(&all[i], inputs));
  return out;
}

double AllReduceMax(double x) {
  double y = x;
  PMPI_Allreduce(&x, &y, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return y;
}

}  // namespace simauv::endurance
