// Writing output files: atomically, and JSON numbers that are never NaN.
#include "missions/output_files.h"

#include <cmath>
#include <fstream>

#include "missions/input_error.h"

namespace simauv {

void WriteFileAtomically(const std::filesystem::path& path, const std::string& text) {
  namespace fs = std::filesystem;
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError(path.string(), 0, "", "cannot write the file", "a writable output folder");
    out << text;
    if (!out) throw InputError(path.string(), 0, "", "write failed", "a writable output folder with space");
  }
  fs::rename(tmp, path);
}

nlohmann::json JsonNumber(double x, int decimals) {
  if (!std::isfinite(x)) return nullptr;
  if (decimals < 0) return x;
  const double s = std::pow(10.0, decimals);
  return std::round(x * s) / s;
}

}  // namespace simauv
