// The study runner: quick model against the full simulation, parallel cases with the same
// output whatever the thread count, the progress count.
#include "endurance/study_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "endurance/steady_tables.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv::endurance {
namespace {

namespace fs = std::filesystem;

// Issue 6: the quick model and the full simulation agree within 2 % in range.
constexpr double kQuickVsFullTolerance = 0.02;

const fs::path kTheseus = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";

struct Fixture {
  Vehicle vehicle = ReadVehicle(kTheseus);
  ControllerGains gains = ReadControllerGains(kTheseus, vehicle);
};

const Fixture& Theseus() {
  static const Fixture f;
  return f;
}

Study SmallStudy() {
  Study s;
  s.options.name = "test";
  s.options.route_length_m = 450e3;
  for (double kWh : {150.0, 250.0}) {
    for (double v : {1.2, 1.6, 2.0, 2.4}) {
      CaseSpec c;
      c.capacity_kWh = kWh;
      c.hotel_W = 2000;
      c.stw_mps = v;
      c.label = std::to_string(kWh) + " kWh, " + std::to_string(v) + " m/s";
      c.series = std::to_string(kWh);
      s.cases.push_back(c);
    }
  }
  CaseSpec o;
  o.capacity_kWh = 200;
  o.speed = SpeedChoice::kOptimal;
  o.label = "optimal";
  s.cases.push_back(o);
  return s;
}

TEST(StudyRunner, QuickModelAndFullSimulationAgreeWithinTwoPercentInRange) {
  const Fixture& t = Theseus();
  StudyOptions o;
  o.confirmation.settle_s = 200;
  o.confirmation.length_m = 4000;  // 33 min at 2 m/s: a second or two of wall time
  CaseSpec c;
  c.capacity_kWh = 250;
  c.hotel_W = 2000;
  c.stw_mps = 2.0;
  c.confirm = true;
  const CaseResult r = RunCase(t.vehicle, t.gains, o, c, 0);
  ASSERT_EQ(r.status, CaseStatus::kOk) << r.message;
  ASSERT_TRUE(r.full && r.full->ok);
  EXPECT_NEAR(r.full->range_m / r.quick.range_m, 1.0, kQuickVsFullTolerance)
      << "quick " << r.quick.range_m / 1e3 << " km, full " << r.full->range_m / 1e3 << " km";
  EXPECT_NEAR(r.full->endurance_s / r.quick.endurance_s, 1.0, kQuickVsFullTolerance);
  // The loop held the set point over ground.
  EXPECT_NEAR(r.full->sog_mps, 2.0, 0.01);
  EXPECT_GE(r.full->window_m, 4000);
  EXPECT_NEAR(r.range_difference, r.full->range_m / r.quick.range_m - 1, 1e-15);
}

TEST(StudyRunner, InAHeadCurrentTheLoopHoldsSpeedOverGroundAndTheModelsAgree) {
  const Fixture& t = Theseus();
  StudyOptions o;
  o.confirmation.settle_s = 200;
  o.confirmation.length_m = 3000;
  CaseSpec c;
  c.capacity_kWh = 170;
  c.hotel_W = 2000;
  c.stw_mps = 2.0;
  c.current_mps = -0.3;
  c.confirm = true;
  const CaseResult r = RunCase(t.vehicle, t.gains, o, c, 0);
  ASSERT_EQ(r.status, CaseStatus::kOk) << r.message;
  EXPECT_NEAR(r.full->sog_mps, 1.7, 0.01);
  EXPECT_NEAR(r.full->range_m / r.quick.range_m, 1.0, kQuickVsFullTolerance);
}

TEST(StudyRunner, SameOutputWhateverTheThreadCount) {
  const Fixture& t = Theseus();
  const Study s = SmallStudy();
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const StudyResult a = RunStudy(t.vehicle, t.gains, s, one), b = RunStudy(t.vehicle, t.gains, s, two);
  ASSERT_EQ(a.cases.size(), s.cases.size());
  ASSERT_EQ(b.cases.size(), s.cases.size());
  EXPECT_EQ(b.threads, 2);
  for (std::size_t i = 0; i < s.cases.size(); ++i) {
    EXPECT_EQ(a.cases[i].index, static_cast<int>(i));
    EXPECT_EQ(b.cases[i].index, static_cast<int>(i));
    EXPECT_EQ(a.cases[i].spec.label, s.cases[i].label);
    EXPECT_EQ(b.cases[i].spec.label, s.cases[i].label);
    // Bit for bit: every case is computed the same way on any thread.
    EXPECT_EQ(a.cases[i].quick.range_m, b.cases[i].quick.range_m);
    EXPECT_EQ(a.cases[i].optimal.stw_mps, b.cases[i].optimal.stw_mps);
    EXPECT_EQ(a.cases[i].status, CaseStatus::kOk) << a.cases[i].message;
  }
  EXPECT_EQ(a.ok, static_cast<int>(s.cases.size()));
}

// The study's shared steady tables (one per hotel load) against a table built in each case:
// the same figures to the last bit, and a table only per distinct hotel load.
TEST(StudyRunner, SharedSteadyTablesGiveEachCaseItsOwnTablesFigures) {
  const Fixture& t = Theseus();
  Study s = SmallStudy();
  s.cases[1].hotel_W = 1000;
  s.cases[5].hotel_W = 3000;
  const SteadyTables tables(t.vehicle, s);
  EXPECT_EQ(tables.size(), 3);  // 2000 W (the optimal case's too: the vehicle's own), 1000 W, 3000 W
  const StudyResult shared = RunStudy(t.vehicle, t.gains, s);
  for (std::size_t i = 0; i < s.cases.size(); ++i) {
    const CaseResult own = RunCase(t.vehicle, t.gains, s.options, s.cases[i], static_cast<int>(i));
    EXPECT_EQ(shared.cases[i].quick.power_W, own.quick.power_W) << i;
    EXPECT_EQ(shared.cases[i].quick.range_m, own.quick.range_m) << i;
    EXPECT_EQ(shared.cases[i].optimal.stw_mps, own.optimal.stw_mps) << i;
  }
}

TEST(StudyRunner, ReportsProgressOncePerCase) {
  const Fixture& t = Theseus();
  const Study s = SmallStudy();
  RunOptions o;
  o.threads = 2;
  int calls = 0, last = 0;
  o.progress = [&](int done, int total) {
    ++calls;
    EXPECT_EQ(total, static_cast<int>(s.cases.size()));
    EXPECT_EQ(done, last + 1);
    last = done;
  };
  RunStudy(t.vehicle, t.gains, s, o);
  EXPECT_EQ(calls, static_cast<int>(s.cases.size()));
}

TEST(StudyRunner, InvalidStudiesThrow) {
  const Fixture& t = Theseus();
  Study s;
  EXPECT_THROW(RunStudy(t.vehicle, t.gains, s), std::invalid_argument);  // no cases
  s = SmallStudy();
  s.cases[2].capacity_fraction = 1.5;
  try {
    RunStudy(t.vehicle, t.gains, s);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("case 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("capacity_fraction"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace simauv::endurance
