// Writing output files: atomically, and JSON numbers that are never NaN.
#include "missions/output_files.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <system_error>

#include "missions/io_error.h"

namespace simauv {

void WriteFileAtomically(const std::filesystem::path& path, const std::string& text) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.has_parent_path()) {
    fs::create_directories(path.parent_path(), ec);
    if (ec)
      throw IoError(path.parent_path().string(), "cannot create the folder (" + ec.message() + ")");
  }
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out)
      throw IoError(path.string(), std::string("cannot write the file (") + std::strerror(errno) + ")");
    out << text;
    out.flush();
    if (!out) throw IoError(path.string(), "write failed (is the disk full?)");
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(tmp, ec);
    throw IoError(path.string(), "cannot replace the file (" + why + ")");
  }
}

nlohmann::json JsonNumber(double x, int decimals) {
  if (!std::isfinite(x)) return nullptr;
  if (decimals < 0) return x;
  const double s = std::pow(10.0, decimals);
  return std::round(x * s) / s;
}

}  // namespace simauv
