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

bool IsValidUtf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t n = 0;
    char32_t cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      n = 1, cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      n = 2, cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      n = 3, cp = c & 0x07;
    } else {
      return false;
    }
    if (i + n >= text.size()) return false;
    for (std::size_t k = 1; k <= n; ++k) {
      const auto d = static_cast<unsigned char>(text[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3F);
    }
    constexpr char32_t kMin[] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += n + 1;
  }
  return true;
}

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
