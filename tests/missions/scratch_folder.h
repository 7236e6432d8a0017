// Test support for the mission-layer readers: a temporary folder with files written or
// copied into it and edited one line at a time, and the line of a piece of text.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace simauv::testing {

inline std::string ReadText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// 1-based line of the single occurrence of `piece` in `text` (a test failure if not once).
inline int LineOf(const std::string& text, const std::string& piece) {
  const std::size_t at = text.find(piece);
  if (at == std::string::npos || text.find(piece, at + 1) != std::string::npos) {
    ADD_FAILURE() << "'" << piece << "' is not in the text exactly once";
    return 0;
  }
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
  return line;
}

// `text` with its single occurrence of `from` replaced by `to`.
inline std::string Replace(std::string text, const std::string& from, const std::string& to) {
  LineOf(text, from);
  const std::size_t at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// A fresh temporary folder, removed with everything in it when the test ends.
class ScratchFolder {
 public:
  ScratchFolder() {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::random_device random;
    dir_ = std::filesystem::temp_directory_path() /
           ("simauv_" + std::string(test->test_suite_name()) + "_" + test->name() + "_" +
               std::to_string(random()));
    std::filesystem::create_directories(dir_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  const std::filesystem::path& dir() const { return dir_; }

  // Writes `text` to dir/name and returns the path.
  std::filesystem::path Write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = dir_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
    return p;
  }

  // Copies a folder's files into dir/name and returns the copy's path.
  std::filesystem::path Copy(const std::filesystem::path& folder, const std::string& name) const {
    const std::filesystem::path p = dir_ / name;
    std::filesystem::create_directories(p);
    std::filesystem::copy(folder, p, std::filesystem::copy_options::recursive);
    return p;
  }

 private:
  std::filesystem::path dir_;
};

}  // namespace simauv::testing
