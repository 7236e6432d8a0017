// The lines `simauv simulate` prints for a run (no logic: formatting of the typed summary).
#pragma once

#include <filesystem>

#include "missions/simulation_run.h"

namespace simauv::cli {

void PrintMissionRun(const MissionRun& run, const std::filesystem::path& out);
/// The loop check's warnings on stderr (before the flight).
void PrintLoopCheck(const LoopCheck& check);
void PrintPilotFlight(const PilotFlight& flight, const std::filesystem::path& out);

/// A progress bar on stderr, redrawn in place.
class ProgressBar {
 public:
  ProgressBar();
  void Draw(double fraction);
  void Clear();

 private:
  double start_s_;
  bool drawn_ = false;
};

}  // namespace simauv::cli
