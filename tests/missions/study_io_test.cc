// cases.csv and summary.json of a study: what is written reads back as the same record, to
// the decimals written; cases.csv carries the closed-form figures; a truncated, wrong-kind
// or incomplete summary is an InputError naming the file and the key.
#include "missions/study_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "missions/csv_table.h"
#include "missions/input_error.h"
#include "tests/missions/sample_records.h"
#include "tests/missions/scratch_folder.h"

namespace simauv {
namespace {

using testing::ReadText;
using testing::SamplePower_W;
using testing::SampleStudyRecord;
using testing::ScratchFolder;

// summary.json rounds ranges to 1e-4 km, endurance to 1e-4 h, energies to 1e-6 kWh.
constexpr double kRangeTolerance_m = 0.05e-3 * 1e3;
constexpr double kEnduranceTolerance_s = 0.5e-4 * 3600;

InputError ReadError(const std::filesystem::path& dir) {
  return testing::InputErrorOf([&] { ReadStudyRun(dir); });
}

TEST(StudyIo, WhatIsWrittenReadsBackAsTheSameRecord) {
  ScratchFolder f;
  const StudyRecord a = SampleStudyRecord();
  WriteStudyRun(f.dir() / "run", a);
  const StudyRecord b = ReadStudyRun(f.dir() / "run");
  EXPECT_EQ(b.study, a.study);
  EXPECT_EQ(b.vehicle, a.vehicle);
  EXPECT_EQ(b.status, "done");
  EXPECT_EQ(b.cases, a.cases);
  EXPECT_EQ(b.confirmed, 1);
  EXPECT_EQ(b.quick_model, "steady");
  EXPECT_DOUBLE_EQ(b.route_length_m, 450e3);
  EXPECT_NEAR(b.max_abs_range_difference, 0.01, 1e-6);
  EXPECT_NEAR(b.requirement, endurance::kQuickVsFullRequirement, 1e-12);
  ASSERT_TRUE(b.design_point.has_value());
  EXPECT_DOUBLE_EQ(b.design_point->stw_mps, 2.0);
  ASSERT_EQ(b.design_point->at_design_speed.size(), 2u);
  EXPECT_EQ(b.design_point->at_design_speed[0].series, "150 kWh");
  EXPECT_FALSE(b.design_point->at_design_speed[0].meets_design_range);
  ASSERT_TRUE(b.longest_range.has_value());
  EXPECT_EQ(b.longest_range->case_index, a.longest_range->case_index);
  ASSERT_EQ(b.case_records.size(), a.case_records.size());
  for (std::size_t i = 0; i < a.case_records.size(); ++i) {
    const StudyCaseRecord &x = a.case_records[i], &y = b.case_records[i];
    EXPECT_EQ(y.index, x.index);
    EXPECT_EQ(y.label, x.label);
    EXPECT_EQ(y.speed_choice, x.speed_choice);
    EXPECT_NEAR(y.conditions.usable_J, x.conditions.usable_J, 0.5e-6 * 3.6e6);
    EXPECT_TRUE(y.quick.feasible);
    EXPECT_NEAR(y.quick.range_m, x.quick.range_m, kRangeTolerance_m) << i;
    EXPECT_NEAR(y.quick.endurance_s, x.quick.endurance_s, kEnduranceTolerance_s) << i;
    EXPECT_EQ(y.quick.reaches_route, x.quick.reaches_route) << i;
    EXPECT_NEAR(y.at_optimal.range_m, x.at_optimal.range_m, kRangeTolerance_m) << i;
    EXPECT_EQ(y.full.has_value(), x.full.has_value()) << i;
  }
  ASSERT_TRUE(b.case_records[6].full.has_value());
  EXPECT_NEAR(b.case_records[6].range_difference, -0.01, 1e-6);
  EXPECT_EQ(b.configuration, a.configuration);
}

TEST(StudyIo, CasesCsvCarriesRangeAsUsableEnergyTimesSpeedOverPower) {
  ScratchFolder f;
  WriteStudyRun(f.dir() / "run", SampleStudyRecord());
  const std::string csv = ReadText(f.dir() / "run" / "cases.csv");
  EXPECT_EQ(csv.rfind("case,label,series,capacity_kWh,", 0), 0u);
  // Labels hold a comma and are quoted: "150 kWh, 1 m/s".
  EXPECT_NE(csv.find(",\"150 kWh, 1 m/s\",150 kWh,"), std::string::npos) << csv.substr(0, 400);
  const StudyRecord b = ReadStudyRun(f.dir() / "run");
  ASSERT_EQ(b.case_rows.size(), 9u);
  for (const StudyCaseRow& r : b.case_rows) {
    EXPECT_EQ(r.label, b.case_records[r.index].label);
    // cases.csv rounds ranges to 1 m, energies per km to 0.01 Wh/km.
    EXPECT_NEAR(r.range_km, r.usable_kWh * 3.6e6 * r.stw_mps / SamplePower_W(r.stw_mps) / 1e3, 0.5e-3)
        << r.label;
    EXPECT_NEAR(r.energy_Wh_per_km, SamplePower_W(r.stw_mps) / r.stw_mps / 3.6, 0.5e-2) << r.label;
    EXPECT_EQ(r.confirmed, r.index == 6) << r.label;
    EXPECT_EQ(std::isfinite(r.full_range_km), r.index == 6) << r.label;
    EXPECT_EQ(r.status, "ok");
  }
  EXPECT_NEAR(b.case_rows[6].range_difference_pct, -1.0, 0.5e-3);
}

TEST(StudyIo, ACasesCsvCellThatIsNotANumberIsBadInputNamingLineAndColumn) {
  ScratchFolder f;
  WriteStudyRun(f.dir() / "run", SampleStudyRecord());
  const std::string csv = ReadText(f.dir() / "run" / "cases.csv");
  const std::size_t line3 = csv.find('\n', csv.find('\n') + 1) + 1;  // the second case
  std::string bad = csv;
  bad.replace(bad.find("kWh,", bad.find("\",", line3)) + 4, 3, "abc");  // capacity_kWh
  f.Write("run/cases.csv", bad);
  const InputError e = ReadError(f.dir() / "run");
  EXPECT_EQ(e.line(), 3) << e.what();
  EXPECT_EQ(e.key(), "capacity_kWh") << e.what();
}

TEST(StudyIo, ATruncatedSummaryIsBadInputNamingTheFile) {
  ScratchFolder f;
  WriteStudyRun(f.dir() / "run", SampleStudyRecord());
  const std::string text = ReadText(f.dir() / "run" / "summary.json");
  f.Write("run/summary.json", text.substr(0, text.size() - 40));
  const InputError e = ReadError(f.dir() / "run");
  EXPECT_NE(e.file().find("summary.json"), std::string::npos) << e.what();
}

TEST(StudyIo, AWrongKindOrAMissingKeyIsBadInputNamingTheKey) {
  ScratchFolder f;
  WriteStudyRun(f.dir() / "run", SampleStudyRecord());
  const std::string text = ReadText(f.dir() / "run" / "summary.json");
  f.Write(
      "run/summary.json", testing::Replace(text, "\"kind\": \"endurance\"", "\"kind\": \"schedule\""));
  InputError e = ReadError(f.dir() / "run");
  EXPECT_EQ(e.key(), "kind");
  f.Write("run/summary.json",
      testing::Replace(text, "\"max_abs_range_difference_pct\"", "\"max_difference\""));
  e = ReadError(f.dir() / "run");
  EXPECT_EQ(e.key(), "quick_vs_full.max_abs_range_difference_pct") << e.what();
  nlohmann::json j = nlohmann::json::parse(text);
  j["cases"][0]["conditions"].erase("usable_kWh");
  f.Write("run/summary.json", j.dump(2));
  e = ReadError(f.dir() / "run");
  EXPECT_EQ(e.key(), "cases[0].conditions.usable_kWh") << e.what();
}

}  // namespace
}  // namespace simauv
