// Opens an input file for a reader: a folder, a missing or unreadable file are InputErrors; a BOM is skipped.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace simauv {

/// Opens `path` for reading (binary, so CR stays for the reader to strip) and skips a
/// leading UTF-8 byte-order mark (EF BB BF), as yaml-cpp does for YAML: spreadsheet programs
/// write one at the start of a "CSV UTF-8" file, and without this the first column's name
/// would carry it.
/// @param expected  what the file should be, e.g. `a CSV file` or `a trials log (CSV)`
/// @throws InputError `PATH: expected EXPECTED, not a folder` for a folder,
///         `PATH: expected EXPECTED (it does not exist)` for a missing file, and
///         `PATH: expected EXPECTED (REASON)` when it cannot be opened
std::ifstream OpenInputFile(const std::filesystem::path& path, const std::string& expected);

/// The whole text of `path`, opened as OpenInputFile does (without the BOM).
/// @throws InputError as OpenInputFile
std::string ReadInputText(const std::filesystem::path& path, const std::string& expected);

/// True if `text` is well-formed UTF-8 (no stray continuation byte, no truncated, overlong or
/// surrogate sequence, nothing above U+10FFFF).  Text read from a file goes into JSON outputs,
/// which must be UTF-8.
bool IsValidUtf8(std::string_view text);

/// `text` without a leading UTF-8 byte-order mark.
std::string_view WithoutByteOrderMark(std::string_view text);

}  // namespace simauv
