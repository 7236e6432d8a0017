// Opening reader input files: folder, missing and unreadable files named; the UTF-8 BOM skipped.
#include "missions/input_file.h"

#include <cerrno>
#include <cstring>
#include <sstream>
#include <system_error>

#include "missions/input_error.h"

namespace simauv {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

}  // namespace

std::string_view WithoutByteOrderMark(std::string_view text) {
  if (text.substr(0, kByteOrderMark.size()) == kByteOrderMark) text.remove_prefix(kByteOrderMark.size());
  return text;
}

std::ifstream OpenInputFile(const fs::path& path, const std::string& expected) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw InputError(path.string(), 0, "", "", expected + ", not a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const std::string reason = std::strerror(errno);
    throw InputError(path.string(), 0, "", "",
        expected + (fs::exists(path, ec) ? " (" + reason + ")" : std::string(" (it does not exist)")));
  }
  char head[3] = {0, 0, 0};
  in.read(head, 3);
  if (in.gcount() != 3 || std::string_view(head, 3) != kByteOrderMark) {
    in.clear();
    in.seekg(0);
  }
  return in;
}

std::string ReadInputText(const fs::path& path, const std::string& expected) {
  std::ifstream in = OpenInputFile(path, expected);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace simauv
