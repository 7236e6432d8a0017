// Writing output files: atomically (never half-written), and JSON numbers that are never NaN.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace simauv {

/// Writes text to path atomically (a temporary file beside it, then a rename), creating
/// parent folders.  @throws IoError (missions/io_error.h) naming the path when it cannot be
/// written.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);

/// A JSON number rounded to `decimals` (< 0: as is); null for NaN or infinity, which readers
/// see as "not available" instead of a NaN in the output.
nlohmann::json JsonNumber(double x, int decimals = -1);

}  // namespace simauv
