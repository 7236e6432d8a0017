// libFuzzer harness: an open-loop pilot CSV (ReadPilotSchedule) for the built-in theseus.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "missions/pilot_reader.h"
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
  const auto file = simauv::fuzz::WriteFile("pilot.csv", bytes);
  const int mode = size > 0 ? data[0] % 3 : 0;
  return simauv::fuzz::Run([&] { simauv::ReadPilotSchedule(file, Theseus(), mode); });
}
