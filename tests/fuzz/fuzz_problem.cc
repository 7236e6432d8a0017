// libFuzzer harness: a speed-schedule problem file (ReadSpeedProblem).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "missions/problem_reader.h"
#include "tests/fuzz/fuzz_files.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  simauv::fuzz::UseSourceData();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const auto file = simauv::fuzz::WriteFile("problem.yaml", bytes);
  return simauv::fuzz::Run([&] { simauv::ReadSpeedProblem(file); });
}
