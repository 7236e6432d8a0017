// libFuzzer harness: a mapped log (ReadMappedLog): the mapping YAML, then the log (alog or CSV,
// as the mapping says), joined by fuzz::kFileMarker; for the built-in theseus.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "missions/mapped_log.h"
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
  simauv::fuzz::WriteFiles(bytes, {"log.map.yaml", "log.data"});
  const auto& dir = simauv::fuzz::ScratchDir();
  return simauv::fuzz::Run(
      [&] { simauv::ReadMappedLog(dir / "log.data", dir / "log.map.yaml", Theseus()); });
}
