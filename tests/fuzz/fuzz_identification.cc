// libFuzzer harness: an identification result folder (ReadIdentification, ReadPredictions):
// report.json, then predictions.csv, joined by fuzz::kFileMarker.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "missions/identification_io.h"
#include "tests/fuzz/fuzz_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  simauv::fuzz::WriteFiles(bytes, {"report.json", "predictions.csv"});
  const auto& dir = simauv::fuzz::ScratchDir();
  simauv::fuzz::Run([&] { simauv::ReadIdentification(dir); });
  return simauv::fuzz::Run([&] { simauv::ReadPredictions(dir); });
}
