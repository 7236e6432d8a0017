// Writing output files: atomically (never half-written), a run's folder whole or not at all,
// and JSON numbers that are never NaN.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace simauv {

/// Writes text to path atomically (a temporary file beside it, then a rename), creating
/// parent folders.  @throws IoError (missions/io_error.h) naming the path when it cannot be
/// written.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);

/// A run's output folder, written whole or not at all.  Made before the work starts, so a bad
/// --out is refused at once:
///   1. `out` is checked: not a file, not read-only, not a folder of other files (kRunMarker),
///      its parent creatable and writable;
///   2. the lock `.<name>.lock` beside it is taken (flock, released by the kernel if the
///      process dies): a second run into the same folder is refused while this one runs;
///   3. leftovers of killed runs into the same folder (`.<name>.tmp-*`) are removed;
///   4. the run writes into staging(), a fresh temporary folder `.<name>.tmp-<pid>` beside it;
///   5. Commit() puts it in place in one step (Linux renameat2 RENAME_EXCHANGE with the
///      previous folder, which is then removed; elsewhere rename, with a moment when `out` is
///      absent but never mixed).
/// Destroyed without Commit (an error, an exception, Interrupted), the staging folder is
/// removed and `out` is as it was.
class RunFolder {
 public:
  /// The hidden file every run folder holds: an existing `out` without it (and without the
  /// summary.json or report.json of an older run) is not replaced, lest a user's own folder
  /// be.
  static constexpr const char* kRunMarker = ".simauv_run";

  /// @param out   the folder the user asked for (--out)
  /// @param flag  how the user gave it, for messages (e.g. "--out")
  /// @throws InputError (exit 2) for an `out` that is a file, a read-only folder, a folder
  ///   that cannot be created, or one another run is writing
  explicit RunFolder(const std::filesystem::path& out, const std::string& flag = "--out");
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  /// Where the run writes its files.
  const std::filesystem::path& staging() const { return staging_; }
  /// Where they will be after Commit.
  const std::filesystem::path& out() const { return out_; }
  /// Moves staging() into place as `out`.  @throws Interrupted (missions/stop_request.h) when
  /// a stop signal arrived during the run (nothing is moved), IoError when the rename fails.
  void Commit();

 private:
  std::filesystem::path out_, staging_, lock_;
  int lock_fd_ = -1;
  bool committed_ = false;
};

/// A JSON number rounded to `decimals` (< 0: as is); null for NaN or infinity, which readers
/// see as "not available" instead of a NaN in the output.
nlohmann::json JsonNumber(double x, int decimals = -1);

}  // namespace simauv
