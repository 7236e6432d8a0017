// libFuzzer harness: the run folders simauv report reads back: summary.json, then a CSV, joined
// by fuzz::kFileMarker, read as a simulation summary, a schedule run (schedule.csv) and a
// study run (cases.csv).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "missions/mission_result_io.h"
#include "missions/schedule_io.h"
#include "missions/study_io.h"
#include "tests/fuzz/fuzz_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  simauv::fuzz::WriteFiles(bytes, {"summary.json", "schedule.csv"});
  simauv::fuzz::WriteFiles(bytes, {"summary.json", "cases.csv"});
  const auto& dir = simauv::fuzz::ScratchDir();
  simauv::fuzz::Run([&] { simauv::ReadSummaryKind(dir / "summary.json"); });
  simauv::fuzz::Run([&] { simauv::ReadSimulationSummary(dir / "summary.json"); });
  simauv::fuzz::Run([&] { simauv::ReadScheduleRun(dir); });
  return simauv::fuzz::Run([&] { simauv::ReadStudyRun(dir); });
}
