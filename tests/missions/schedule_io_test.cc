// schedule.csv and summary.json: what is written reads back as the same record, to the
// decimals written; a truncated, wrong-kind or incomplete summary is an InputError naming
// the file and the key.
#include "missions/schedule_io.h"

#include <gtest/gtest.h>

#include <cmath>

#include "missions/input_error.h"
#include "tests/missions/sample_records.h"
#include "tests/missions/scratch_folder.h"

namespace simauv {
namespace {

using testing::ReadText;
using testing::SampleScheduleRecord;
using testing::ScratchFolder;

// The writer rounds: energies to 1e-4 Wh (summary) and 1e-6 Wh (schedule.csv), distances to
// 1 mm, speeds to 1e-6 m/s, the state of charge to 1e-8.
constexpr double kWhTolerance_J = 0.5e-4 * 3600;
constexpr double kCsvEnergyTolerance_J = 0.5e-6 * 3600;
constexpr double kDistanceTolerance_m = 0.5e-3;

TEST(ScheduleIo, WhatIsWrittenReadsBackAsTheSameRecord) {
  ScratchFolder f;
  const ScheduleRecord a = SampleScheduleRecord();
  WriteScheduleRun(f.dir() / "run", a);
  const ScheduleRecord b = ReadScheduleRun(f.dir() / "run");
  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.vehicle, a.vehicle);
  EXPECT_EQ(b.objective, a.objective);
  EXPECT_EQ(b.status, a.status);
  EXPECT_EQ(b.message, a.message);
  EXPECT_TRUE(b.has_answer);
  EXPECT_EQ(b.solver_report.iterations, a.solver_report.iterations);
  EXPECT_EQ(b.solver_report.scheme, a.solver_report.scheme);
  EXPECT_NEAR(b.range_m, a.range_m, kDistanceTolerance_m);
  EXPECT_NEAR(b.energy_J, a.energy_J, kWhTolerance_J);
  EXPECT_NEAR(b.budget_J, a.budget_J, kWhTolerance_J);
  EXPECT_NEAR(b.duration_s, a.duration_s, 0.5e-3);
  EXPECT_NEAR(b.final_soc, a.final_soc, 0.5e-6);
  EXPECT_TRUE(b.defect.computed);
  EXPECT_EQ(b.defect.substeps, a.defect.substeps);
  EXPECT_TRUE(b.constant.feasible);
  EXPECT_NEAR(b.constant.stw_mps, a.constant.stw_mps, 0.5e-6);
  EXPECT_EQ(b.gain_measure, "energy_fraction");
  EXPECT_NEAR(b.gain_fraction, a.gain_fraction, 0.5e-6);
  EXPECT_FALSE(b.infeasibility.has_value());
  ASSERT_TRUE(b.flight.has_value());
  EXPECT_EQ(b.flight->method, a.flight->method);
  EXPECT_NEAR(b.flight->simulated_energy_J, a.flight->simulated_energy_J, kWhTolerance_J);
  EXPECT_EQ(b.flight->integrator_steps, a.flight->integrator_steps);
  EXPECT_EQ(b.notes, a.notes);
  ASSERT_EQ(b.segments.size(), a.segments.size());
  EXPECT_EQ(b.segments[1].leg, 1);
  EXPECT_FALSE(b.segments[1].outbound);
  EXPECT_NEAR(b.segments[1].to_m, a.segments[1].to_m, kDistanceTolerance_m);
  EXPECT_EQ(b.configuration, a.configuration);
  ASSERT_EQ(b.nodes.size(), a.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_NEAR(b.nodes[i].distance_m, a.nodes[i].distance_m, kDistanceTolerance_m) << i;
    EXPECT_EQ(b.nodes[i].leg, a.nodes[i].leg) << i;
    EXPECT_NEAR(b.nodes[i].sog_mps, a.nodes[i].sog_mps, 0.5e-6) << i;
    EXPECT_NEAR(b.nodes[i].energy_J, a.nodes[i].energy_J, kCsvEnergyTolerance_J) << i;
    EXPECT_NEAR(b.nodes[i].soc, a.nodes[i].soc, 0.5e-8) << i;
    EXPECT_NEAR(b.nodes[i].heading_rad, a.nodes[i].heading_rad, 0.5e-3 * M_PI / 180) << i;
    EXPECT_EQ(b.nodes[i].outbound, a.nodes[i].outbound) << i;
  }
}

TEST(ScheduleIo, AnInfeasibleRequestKeepsItsAnswerAndNoFigures) {
  ScratchFolder f;
  ScheduleRecord a = SampleScheduleRecord();
  a.status = "infeasible";
  a.has_answer = false;
  a.gain_measure.clear();
  a.flight.reset();
  optimize::Infeasibility x;
  x.reason = "energy";
  x.message = "needs 310 kWh, has 300";
  x.needed_J = 310e3 * 3600;
  x.available_J = 300e3 * 3600;
  a.infeasibility = x;
  WriteScheduleRun(f.dir() / "run", a);
  const ScheduleRecord b = ReadScheduleRun(f.dir() / "run");
  EXPECT_FALSE(b.has_answer);
  EXPECT_TRUE(std::isnan(b.range_m));
  ASSERT_TRUE(b.infeasibility.has_value());
  EXPECT_EQ(b.infeasibility->reason, "energy");
  EXPECT_NEAR(b.infeasibility->needed_J - b.infeasibility->available_J, 10e3 * 3600, 1e-3 * 3600);
  EXPECT_TRUE(b.gain_measure.empty());
}

InputError ReadError(const std::filesystem::path& dir) {
  return testing::InputErrorOf([&] { ReadScheduleRun(dir); });
}

TEST(ScheduleIo, ATruncatedSummaryIsBadInputNamingTheFile) {
  ScratchFolder f;
  WriteScheduleRun(f.dir() / "run", SampleScheduleRecord());
  const std::string text = ReadText(f.dir() / "run" / "summary.json");
  f.Write("run/summary.json", text.substr(0, text.size() / 2));
  const InputError e = ReadError(f.dir() / "run");
  EXPECT_NE(e.file().find("summary.json"), std::string::npos) << e.what();
}

TEST(ScheduleIo, AWrongKindOrAMissingKeyIsBadInputNamingTheKey) {
  ScratchFolder f;
  WriteScheduleRun(f.dir() / "run", SampleScheduleRecord());
  const std::string text = ReadText(f.dir() / "run" / "summary.json");
  f.Write(
      "run/summary.json", testing::Replace(text, "\"kind\": \"schedule\"", "\"kind\": \"endurance\""));
  InputError e = ReadError(f.dir() / "run");
  EXPECT_EQ(e.key(), "kind");
  EXPECT_EQ(e.value(), "endurance");
  f.Write("run/summary.json",
      testing::Replace(text, "\"max_torque_violation_Nm\"", "\"max_torque_violation\""));
  e = ReadError(f.dir() / "run");
  EXPECT_EQ(e.key(), "defect.max_torque_violation_Nm") << e.what();
  EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos) << e.what();
}

// The wall-clock field was renamed (issue 14): a summary with the old key says so.
TEST(ScheduleIo, TheOldSolveTimeKeyIsRefusedAsRenamed) {
  ScratchFolder f;
  WriteScheduleRun(f.dir() / "run", SampleScheduleRecord());
  const std::string text = ReadText(f.dir() / "run" / "summary.json");
  f.Write("run/summary.json", testing::Replace(text, "\"solve_wall_s\"", "\"solve_time_s\""));
  const InputError e = ReadError(f.dir() / "run");
  EXPECT_EQ(e.key(), "solve_time_s");
  EXPECT_NE(e.expected().find("'solve_wall_s': the key was renamed"), std::string::npos) << e.what();
}

TEST(ScheduleIo, AScheduleCsvOfAnotherShapeIsBadInput) {
  ScratchFolder f;
  WriteScheduleRun(f.dir() / "run", SampleScheduleRecord());
  f.Write("run/schedule.csv", "distance_m,stw_mps\n0,1.8\n");
  const InputError e = ReadError(f.dir() / "run");
  EXPECT_NE(e.file().find("schedule.csv"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace simauv
