// libFuzzer harness support: the input's bytes as files in a private scratch folder, split into
// several files at a marker line, and the one exception a reader may throw (InputError).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "missions/input_error.h"

namespace simauv::fuzz {

/// The line that separates the files of a multi-file input (`scripts/fuzz.sh` joins the seed
/// files with it).  Parts beyond the last marker go to the last file.
inline constexpr std::string_view kFileMarker = "\n%%simauv-fuzz-next-file%%\n";

/// A folder private to this process, in /dev/shm when it exists (a file per execution costs
/// microseconds there), else the temporary directory.  Left in place at exit: libFuzzer ends
/// a run with exit(), and the few small files are what the last input was.
inline const std::filesystem::path& ScratchDir() {
  static const std::filesystem::path dir = [] {
    std::error_code ec;
    std::filesystem::path base = std::filesystem::is_directory("/dev/shm", ec)
                                     ? std::filesystem::path("/dev/shm")
                                     : std::filesystem::temp_directory_path();
    std::filesystem::path d = base / ("simauv_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// Writes `bytes` to ScratchDir()/name and returns the path.
inline std::filesystem::path WriteFile(const std::string& name, std::string_view bytes) {
  const std::filesystem::path p = ScratchDir() / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p;
}

/// Removes ScratchDir()/name if it is there.
inline void RemoveFile(const std::string& name) {
  std::error_code ec;
  std::filesystem::remove(ScratchDir() / name, ec);
}

/// `data` cut at kFileMarker into at most `count` parts (fewer when it has fewer markers).
inline std::vector<std::string_view> SplitFiles(std::string_view data, std::size_t count) {
  std::vector<std::string_view> parts;
  while (parts.size() + 1 < count) {
    const std::size_t at = data.find(kFileMarker);
    if (at == std::string_view::npos) break;
    parts.push_back(data.substr(0, at));
    data.remove_prefix(at + kFileMarker.size());
  }
  parts.push_back(data);
  return parts;
}

/// Writes the parts of `data` to the files `names` in ScratchDir(); a file without its part is
/// removed, so that the reader meets a missing file too.
inline void WriteFiles(std::string_view data, const std::vector<std::string>& names) {
  const std::vector<std::string_view> parts = SplitFiles(data, names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i < parts.size()) {
      WriteFile(names[i], parts[i]);
    } else {
      RemoveFile(names[i]);
    }
  }
}

/// Points the built-in vehicles at the source tree's data/ unless SIMAUV_DATA_DIR is set.
inline void UseSourceData() { ::setenv("SIMAUV_DATA_DIR", SIMAUV_DATA_DIR, 0); }

/// Runs `read`: InputError is the accepted outcome of bad bytes; any other exception escapes
/// to libFuzzer (std::terminate, a crash: a finding), as do sanitizer reports.
template <typename Fn>
int Run(Fn read) {
  try {
    read();
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace simauv::fuzz
