// RunFolder (missions/output_files.h): a run's folder is whole or absent.  A committed run
// replaces the previous folder entirely; a run destroyed before Commit (an error) or stopped by
// a signal leaves the previous folder byte for byte as it was and no staging folder; a second
// RunFolder on the same --out is refused while the first holds it; a file as --out is refused.
#include "missions/output_files.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <stdexcept>

#include "missions/input_error.h"
#include "missions/stop_request.h"
#include "tests/missions/scratch_folder.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::ScratchFolder;

// The names in `dir`, sorted.
std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> n;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    n.push_back(e.path().filename().string());
  std::sort(n.begin(), n.end());
  return n;
}

// The previous run: a.txt and b.txt.
fs::path PreviousRun(const ScratchFolder& f) {
  const fs::path out = f.dir() / "run";
  RunFolder r(out);
  WriteFileAtomically(r.staging() / "a.txt", "old a\n");
  WriteFileAtomically(r.staging() / "b.txt", "old b\n");
  r.Commit();
  return out;
}

TEST(RunFolder, ACommittedRunReplacesTheWholeFolder) {
  ScratchFolder f;
  const fs::path out = PreviousRun(f);
  {
    RunFolder r(out);
    EXPECT_EQ(r.staging().parent_path(), out.parent_path());
    WriteFileAtomically(r.staging() / "a.txt", "new a\n");
    r.Commit();
  }
  EXPECT_EQ(Names(out), (std::vector<std::string>{".simauv_run", "a.txt"}));  // b.txt was the old run's
  EXPECT_EQ(ReadText(out / "a.txt"), "new a\n");
  EXPECT_EQ(Names(f.dir()), std::vector<std::string>{"run"});  // no staging folder, no lock
}

TEST(RunFolder, ARunThatFailsOrIsInterruptedLeavesThePreviousOne) {
  ScratchFolder f;
  const fs::path out = PreviousRun(f);
  try {
    RunFolder r(out);
    WriteFileAtomically(r.staging() / "a.txt", "half\n");
    throw std::runtime_error("the work failed");
  } catch (const std::runtime_error&) {
  }
  {
    RunFolder r(out);
    WriteFileAtomically(r.staging() / "a.txt", "half\n");
    SetStopSignalForTesting(SIGINT);
    EXPECT_THROW(r.Commit(), Interrupted);
    SetStopSignalForTesting(0);
  }
  EXPECT_EQ(Names(out), (std::vector<std::string>{".simauv_run", "a.txt", "b.txt"}));
  EXPECT_EQ(ReadText(out / "a.txt"), "old a\n");
  EXPECT_EQ(Names(f.dir()), std::vector<std::string>{"run"});
}

TEST(RunFolder, ASecondRunIntoTheSameFolderIsRefusedWhileTheFirstRuns) {
  ScratchFolder f;
  RunFolder first(f.dir() / "run");
  try {
    RunFolder second(f.dir() / "run");
    ADD_FAILURE() << "a second RunFolder on the same folder was allowed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another simauv run"), std::string::npos) << e.what();
  }
}

TEST(RunFolder, AFileAsTheFolderIsRefusedNamingIt) {
  ScratchFolder f;
  WriteFileAtomically(f.dir() / "afile", "x");
  try {
    RunFolder r(f.dir() / "afile");
    ADD_FAILURE() << "a file was taken as the run folder";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "--out");
    EXPECT_NE(std::string(e.what()).find("afile: is a file, not a folder"), std::string::npos)
        << e.what();
  }
}

TEST(RunFolder, AFolderOfOtherFilesIsNotReplaced) {
  ScratchFolder f;
  WriteFileAtomically(f.dir() / "mine" / "thesis.tex", "x");
  try {
    RunFolder r(f.dir() / "mine");
    ADD_FAILURE() << "a folder of the user's own files was taken as the run folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds files no simauv run wrote"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::exists(f.dir() / "mine" / "thesis.tex"));
  RunFolder empty(f.dir() / "empty");  // new, or empty: fine
}

TEST(RunFolder, LeftoversOfAKilledRunAreSwept) {
  ScratchFolder f;
  const fs::path out = PreviousRun(f);
  fs::create_directory(f.dir() / ".run.tmp-999999");  // a run killed by a second signal
  {
    RunFolder r(out);
    r.Commit();
  }
  EXPECT_EQ(Names(f.dir()), std::vector<std::string>{"run"});
}

}  // namespace
}  // namespace simauv
