// The exception for an output that cannot be written: which path, what failed.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace simauv {

/// An output file or folder that cannot be written (no permission, no space, a file where a
/// folder should be).  Unlike InputError it is not about what the user's input says, so the
/// CLI maps it to its own exit code (4).  what() reads `PATH: cannot write the file (why)`.
class IoError : public std::runtime_error {
 public:
  /// @param path  the file or folder being written
  /// @param what  what failed, e.g. `cannot write the file (Permission denied)`
  IoError(std::string path, const std::string& what)
      : std::runtime_error(path + ": " + what), path_(std::move(path)) {}

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace simauv
