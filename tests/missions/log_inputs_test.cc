// identify's logs read in one pass (missions/log_inputs.h): the same runs as the shipped log
// gives, and a memory growth the estimate's reading share (missions/run_limits.h) bounds.
#include "missions/log_inputs.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "missions/run_limits.h"
#include "missions/trials_reader.h"
#include "missions/vehicle_reader.h"
#include "tests/heavy_test.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;

const fs::path kShippedLog = fs::path(SIMAUV_DATA_DIR) / "trials" / "theseus_synthetic.csv";

const Vehicle& Theseus() {
  static const Vehicle v = ReadVehicle(fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus");
  return v;
}

// A file name in the temporary folder of this test alone: ctest runs the tests of one
// executable as parallel processes, so a shared name would be written and removed under
// another test's feet.
fs::path TempFile(const std::string& stem) {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  return fs::temp_directory_path() / (stem + "_" + test + "_" + std::to_string(getpid()) + ".csv");
}

// The shipped log's data rows repeated `copies` times, each copy's runs renumbered after the
// previous copy's (4 runs a copy), written row by row.
fs::path WriteRepeatedLog(int copies) {
  std::ifstream in(kShippedLog);
  std::string line, header;
  std::vector<std::pair<int, std::string>> rows;  // run, row with the run cell cut out
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty()) {
      header = line;
      continue;
    }
    const std::size_t a = line.find(','), b = line.find(',', a + 1);
    rows.emplace_back(
        std::stoi(line.substr(a + 1, b - a - 1)), line.substr(0, a) + "|" + line.substr(b));
  }
  const fs::path p = TempFile("simauv_log_inputs_repeated");
  std::ofstream out(p);
  out << header << '\n';
  for (int k = 0; k < copies; ++k)
    for (const auto& [run, row] : rows) {
      const std::size_t bar = row.find('|');
      out << row.substr(0, bar) << ',' << run + 4 * k << row.substr(bar + 1) << '\n';
    }
  return p;
}

// The repeated log as a mapped CSV: one clock (each run starts 100 s after the previous one
// ended: a gap that ends a run), the `run` column unmapped, every other column mapped to
// itself; returns the mapping file.
fs::path WriteMappedCsv(const fs::path& log, const fs::path& csv) {
  std::ifstream in(log);
  std::ofstream out(csv);
  std::string line, header;
  std::getline(in, header);
  out << header << '\n';
  std::string run;
  double offset = 0, last = 0;
  while (std::getline(in, line)) {
    const std::size_t a = line.find(','), b = line.find(',', a + 1);
    const std::string r = line.substr(a + 1, b - a - 1);
    if (r != run) offset = last + 100, run = r;
    last = std::stod(line.substr(0, a)) + offset;
    char t[32];
    std::snprintf(t, sizeof t, "%.2f", last);
    out << t << line.substr(a) << '\n';
  }
  const fs::path map = csv.string() + ".map.yaml";
  std::ofstream m(map);
  m << "format: csv\ntime_column: t_s\ngrid_s: 0.5\nmax_gap_s: 1.5\nchannels:\n";
  std::stringstream cells(header);
  std::string c;
  while (std::getline(cells, c, ',')) {
    if (c == "t_s" || c == "run") continue;
    const std::string suffix = c.substr(c.rfind('_') + 1);
    const std::string unit = suffix == "mps"   ? "m/s"
                             : suffix == "dps" ? "deg/s"
                             : suffix == "rpm" ? "rpm"
                                               : suffix;
    m << "  " << c << ": {name: " << c << ", unit: " << (c == "rpm" ? "rpm" : unit) << "}\n";
  }
  return map;
}

long CurrentRssBytes() {
  std::ifstream f("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  f >> pages_total >> pages_resident;
  return pages_resident * 4096L;
}

TEST(LogInputs, StreamedRunsEqualTheShippedLogsRuns) {
  // Two copies of the shipped log: runs 1-4 as the file has them, 5-8 the same data.
  const fs::path p = WriteRepeatedLog(2);
  const std::vector<identify::LoggedRun> runs = ReadLoggedRuns({p.string()}, "", Theseus(), 1);
  const TrialsLog shipped = ReadTrialsLog(kShippedLog, Theseus());
  ASSERT_EQ(shipped.runs.size(), 4u);
  ASSERT_EQ(runs.size(), 8u);
  EXPECT_EQ(runs[5].label, p.filename().string() + " run 6");
  for (int k = 0; k < 8; ++k) {
    const TrialsLogRun& s = shipped.runs[k % 4];
    ASSERT_EQ(runs[k].size(), s.line.size());
    for (std::size_t i = 0; i < s.line.size(); i += 97) {
      EXPECT_EQ(runs[k].t_s[i], s.columns.at("t_s")[i]);
      EXPECT_EQ(runs[k].rpm[i], s.columns.at("rpm")[i]);
      EXPECT_DOUBLE_EQ(runs[k].y[identify::kChPitch][i] * kDegPerRad, s.columns.at("pitch_deg")[i]);
      EXPECT_EQ(runs[k].y[identify::kChDepth][i], s.columns.at("depth_m")[i]);
    }
  }
  fs::remove(p);
}

TEST(LogInputs, ReadingGrowsMemoryByAtMostTheEstimatesShare) {
  // ASan's shadow memory and quarantine make RSS meaningless there.
  SIMAUV_HEAVY_TEST();
  // 40 copies: about 15 MB of text, 96,400 rows of 25 columns.
  const fs::path p = WriteRepeatedLog(40);
  const double file_bytes = static_cast<double>(fs::file_size(p));
  Theseus();
  const long before = CurrentRssBytes();
  std::vector<identify::LoggedRun> runs = ReadLoggedRuns({p.string()}, "", Theseus(), 1);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const double growth = static_cast<double>(u.ru_maxrss) * 1024.0 - static_cast<double>(before);
  // What the fit needs and the reader must keep: t_s, rpm, 14 channels, 6 planes, fore and
  // aft (24 doubles) and the line (an int) a sample.
  std::size_t samples = 0;
  for (const auto& r : runs) samples += r.size();
  EXPECT_EQ(samples, 40u * 2404u);
  const double columns = static_cast<double>(samples) * (24 * 8 + 4);
  EXPECT_GE(growth, 0.9 * columns) << "the runs themselves are not in the measured growth";
  EXPECT_LE(growth, kLogReadBytesPerByte * file_bytes)
      << "reading " << file_bytes / 1e6 << " MB grew the RSS by " << growth / 1e6 << " MB ("
      << growth / file_bytes << " a byte; the compact columns are " << columns / file_bytes << ")";
  fs::remove(p);
}

TEST(LogInputs, MappedReadingGrowsMemoryByAtMostTheEstimatesShare) {
  SIMAUV_HEAVY_TEST();  // RSS under ASan means nothing
  const fs::path log = WriteRepeatedLog(40);
  const fs::path csv = TempFile("simauv_log_inputs_mapped");
  const fs::path map = WriteMappedCsv(log, csv);
  fs::remove(log);
  const double file_bytes = static_cast<double>(fs::file_size(csv));
  Theseus();
  const long before = CurrentRssBytes();
  std::vector<identify::LoggedRun> runs = ReadLoggedRuns({csv.string()}, map.string(), Theseus(), 1);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const double growth = static_cast<double>(u.ru_maxrss) * 1024.0 - static_cast<double>(before);
  // Every 300 s run on the 0.5 s grid: 601 points, 160 runs (the 100 s gaps end them).
  ASSERT_EQ(runs.size(), 160u);
  for (const auto& r : runs) ASSERT_EQ(r.size(), 601u);
  EXPECT_LE(growth, kMappedLogReadBytesPerByte * file_bytes)
      << "reading " << file_bytes / 1e6 << " MB through a mapping grew the RSS by " << growth / 1e6
      << " MB (" << growth / file_bytes << " a byte)";
  fs::remove(csv);
  fs::remove(map);
}

}  // namespace
}  // namespace simauv
