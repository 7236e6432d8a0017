// Writing output files: atomically, a run's folder whole or not at all, and JSON numbers
// that are never NaN.
#include "missions/output_files.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

#include "missions/input_error.h"
#include "missions/io_error.h"
#include "missions/stop_request.h"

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

namespace {

namespace fs = std::filesystem;

// No write permission for anyone: the user marked it read-only (refused even for root, whom
// access(2) would let write).
bool MarkedReadOnly(const fs::path& p) {
  struct stat st;
  if (stat(p.c_str(), &st) != 0) return false;
  return (st.st_mode & 0222) == 0 || access(p.c_str(), W_OK) != 0;
}

}  // namespace

RunFolder::RunFolder(const fs::path& out, const std::string& flag) {
  constexpr const char* kRunMarker = RunFolder::kRunMarker;
  fs::path given = out;
  if (!given.has_filename()) given = given.parent_path();  // "run/" -> "run"
  const std::string name = given.filename().string();
  auto refuse = [&](const std::string& why) {
    throw InputError(flag, 0, "", out.string() + ": " + why,
        "a folder simauv can create or replace (not a file, not read-only)");
  };
  if (name.empty() || name == "." || name == ".." || given == given.root_path())
    refuse("not a folder name of its own (the run replaces the whole folder)");
  out_ = given;
  const fs::path parent = given.has_parent_path() ? given.parent_path() : fs::path(".");
  std::error_code ec;
  if (fs::exists(given, ec) && !fs::is_directory(given, ec)) refuse("is a file, not a folder");
  if (fs::is_directory(given, ec) && MarkedReadOnly(given)) refuse("is a read-only folder");
  // The run replaces the whole folder: only one a simauv run wrote (its marker, or from before
  // the marker its summary.json / report.json, or a report's figures/figures.json), or an
  // empty one.
  if (fs::is_directory(given, ec) && !fs::is_empty(given, ec) && !fs::exists(given / kRunMarker, ec) &&
      !fs::exists(given / "summary.json", ec) && !fs::exists(given / "report.json", ec) &&
      !fs::exists(given / "figures" / "figures.json", ec))
    refuse(std::string("holds files no simauv run wrote (no ") + kRunMarker +
           "), which the run would replace; give a new or empty folder");
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    refuse("cannot create its parent folder " + parent.string() + (ec ? " (" + ec.message() + ")" : ""));
  if (MarkedReadOnly(parent)) refuse("its parent folder " + parent.string() + " is read-only");

  lock_ = parent / ("." + name + ".lock");
  lock_fd_ = open(lock_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    refuse("cannot create the lock file " + lock_.string() + " (" + std::strerror(errno) + ")");
  if (flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {0};
    const ssize_t n = pread(lock_fd_, pid, sizeof pid - 1, 0);
    close(lock_fd_);
    lock_fd_ = -1;
    refuse("another simauv run" +
           (n > 0 ? " (pid " + std::string(pid, static_cast<std::size_t>(n)) + ")" : std::string()) +
           " is writing it (lock " + lock_.string() + "); wait for it or choose another folder");
  }
  const std::string pid = std::to_string(getpid());
  if (ftruncate(lock_fd_, 0) == 0) {
    const ssize_t n = pwrite(lock_fd_, pid.data(), pid.size(), 0);
    (void)n;
  }
  // With the lock held no other run into `out` is alive: any staging folder is a leftover.
  const std::string prefix = "." + name + ".tmp-";
  for (const fs::directory_entry& e : fs::directory_iterator(parent, ec))
    if (e.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(e.path(), ec);
  staging_ = parent / (prefix + pid);
  fs::create_directory(staging_, ec);
  if (ec) refuse("cannot create the folder " + staging_.string() + " beside it (" + ec.message() + ")");
  WriteFileAtomically(staging_ / kRunMarker, "a folder written whole by one simauv run\n");
}

RunFolder::~RunFolder() {
  std::error_code ec;
  if (!committed_ && !staging_.empty()) fs::remove_all(staging_, ec);
  if (lock_fd_ >= 0) {
    unlink(lock_.c_str());
    close(lock_fd_);
  }
}

void RunFolder::Commit() {
  ThrowIfStopRequested();
  std::error_code ec;
  if (!fs::exists(out_, ec)) {
    fs::rename(staging_, out_, ec);
    if (ec)
      throw IoError(out_.string(), "cannot move the finished run into place (" + ec.message() + ")");
    committed_ = true;
    return;
  }
  // One step: the new folder and the previous one change places; staging then holds the old.
  if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, out_.c_str(), RENAME_EXCHANGE) != 0) {
    if (errno != EINVAL && errno != ENOSYS)
      throw IoError(out_.string(),
          std::string("cannot move the finished run into place (") + std::strerror(errno) + ")");
    // No exchange on this file system: the previous folder out of the way, then the new one.
    const fs::path old = staging_.string() + "-old";
    fs::rename(out_, old, ec);
    if (ec) throw IoError(out_.string(), "cannot move the previous run aside (" + ec.message() + ")");
    fs::rename(staging_, out_, ec);
    if (ec) {
      std::error_code ignored;
      fs::rename(old, out_, ignored);
      throw IoError(out_.string(), "cannot move the finished run into place (" + ec.message() + ")");
    }
    fs::rename(old, staging_, ec);
  }
  committed_ = true;
  fs::remove_all(staging_, ec);  // the previous run
}

nlohmann::json JsonNumber(double x, int decimals) {
  if (!std::isfinite(x)) return nullptr;
  if (decimals < 0) return x;
  const double s = std::pow(10.0, decimals);
  return std::round(x * s) / s;
}

}  // namespace simauv
