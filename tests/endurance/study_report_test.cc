// What a study run reports: the cases at the design speed, the longest range, and the range
// table of the series swept over speed.
#include "endurance/study_report.h"

#include <gtest/gtest.h>

namespace simauv::endurance {
namespace {

CaseResult Case(int index, const std::string& series, SpeedChoice choice, double v, double range_m) {
  CaseResult r;
  r.index = index;
  r.spec.series = series;
  r.spec.label = series + " " + std::to_string(v);
  r.spec.speed = choice;
  r.stw_mps = v;
  r.status = CaseStatus::kOk;
  r.quick.feasible = range_m > 0;
  r.quick.range_m = range_m;
  return r;
}

TEST(StudyReport, DesignPointLongestRangeAndRangeTable) {
  Study study;
  study.options.design_point = DesignPoint{2.0, 450e3};
  StudyResult res;
  res.cases = {Case(0, "a", SpeedChoice::kFixed, 1.5, 400e3),
      Case(1, "a", SpeedChoice::kFixed, 2.0, 460e3), Case(2, "b", SpeedChoice::kFixed, 1.5, 300e3),
      Case(3, "b", SpeedChoice::kFixed, 2.0, 350e3),
      Case(4, "c", SpeedChoice::kFixed, 2.0, 500e3),  // one speed only: no column
      Case(5, "a", SpeedChoice::kOptimal, 1.9, 470e3), Case(6, "b", SpeedChoice::kFixed, 2.5, 0)};
  const StudyReport r = SummarizeStudy(study, res);
  ASSERT_TRUE(r.design_point.has_value());
  ASSERT_EQ(r.design_point->at_design_speed.size(), 3u);  // a, b and c at 2.0 m/s
  EXPECT_TRUE(r.design_point->at_design_speed[0].meets_design_range);
  EXPECT_FALSE(r.design_point->at_design_speed[1].meets_design_range);
  EXPECT_NEAR(r.design_point->at_design_speed[1].range_over_design, 350.0 / 450 - 1, 1e-12);
  ASSERT_TRUE(r.longest_range.has_value());
  EXPECT_EQ(r.longest_range->case_index, 4);
  const RangeTable& t = r.range_table;
  EXPECT_EQ(t.series, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(t.speeds_mps, (std::vector<double>{1.5, 2.0}));  // 2.5 is infeasible
  ASSERT_EQ(t.cell.size(), 2u);
  EXPECT_EQ(t.cell[1], (std::vector<int>{1, 3}));
  EXPECT_EQ(t.at_design_speed, (std::vector<bool>{false, true}));
  EXPECT_FALSE(r.failed);
}

}  // namespace
}  // namespace simauv::endurance
