// libFuzzer harness: a trials log CSV (ReadTrialsLog for the built-in theseus), the same bytes
// as a steady-run table (ReadSteadyRuns) and as a time history (ReadTimeSeries).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "missions/time_series_log.h"
#include "missions/trials_reader.h"
#include "missions/vehicle_reader.h"
#include "tests/fuzz/fuzz_files.h"

namespace {
const simauv::Vehicle& Theseus() {
  static const simauv::Vehicle v =
      simauv::ReadVehicle(std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus");
  return v;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const auto file = simauv::fuzz::WriteFile("log.csv", bytes);
  simauv::fuzz::Run([&] { simauv::ReadTrialsLog(file, Theseus()); });
  simauv::fuzz::Run([&] { simauv::ReadSteadyRuns(file); });
  return simauv::fuzz::Run([&] { simauv::ReadTimeSeries(file); });
}
