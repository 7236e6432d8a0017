// libFuzzer harness: a whole vehicle folder (ReadVehicle, ReadControllerGains, ReadHullGeometry);
// the input is its files in the order of kFiles, joined by fuzz::kFileMarker.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"
#include "tests/fuzz/fuzz_files.h"

namespace {
// The order scripts/fuzz.sh joins a shipped folder's files in.
const std::vector<std::string> kFiles = {"vehicle.yaml", "hydrodynamics.yaml", "planes.yaml",
    "propulsion.yaml", "mass.yaml", "power.yaml", "control.yaml", "geometry.yaml"};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  simauv::fuzz::WriteFiles(bytes, kFiles);
  const auto& dir = simauv::fuzz::ScratchDir();
  simauv::fuzz::Run([&] {
    simauv::FolderProvenance provenance;
    const simauv::Vehicle v = simauv::ReadVehicle(dir, &provenance);
    // With the vehicle just read: ReadControllerGains(dir) would parse the six vehicle files
    // again for the mode names (half the time of an execution).
    simauv::ReadControllerGains(dir, v);
  });
  return simauv::fuzz::Run([&] { simauv::ReadHullGeometry(dir); });
}
