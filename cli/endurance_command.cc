// simauv endurance: a what-if study of range and endurance, case by case, in parallel.
#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <optional>

#include "cli/command.h"
#include "cli/flag_checks.h"
#include "cli/endurance_print.h"
#include "cli/progress_bar.h"
#include "cli/risk_print.h"
#include "endurance/mpi/risk_mpi.h"
#include "endurance/risk.h"
#include "endurance/study_report.h"
#include "missions/control_reader.h"
#include "missions/study_io.h"
#include "missions/study_navigation.h"
#include "missions/study_reader.h"
#include "missions/study_risk_io.h"
#include "missions/vehicle_reader.h"

namespace simauv::cli {

namespace {

namespace fs = std::filesystem;
using namespace simauv::endurance;

struct EnduranceArgs {
  std::string study;
  std::string out;  // default: out/<study file stem>
  bool json = false;
  int threads = 0;
  bool mpi = false;
};

int RunEndurance(const EnduranceArgs& a) {
  // Under mpirun (or --mpi) the risk samples are split across the ranks; rank 0 writes.
  std::optional<MpiSession> mpi;
  if (a.mpi || LauncherWorldSize() > 1) mpi.emplace();
  const int rank = mpi ? mpi->rank() : 0, ranks = mpi ? mpi->size() : 1;
  const StudyFile sf = ReadStudy(a.study);
  const Vehicle v = ReadVehicle(sf.vehicle_folder);
  const ControllerGains gains = ReadControllerGains(sf.vehicle_folder, v);
  RunOptions ro;
  ro.threads = a.threads;
  // Rank 0 alone owns the output folder (checked, locked and staged before the work).
  const fs::path out = a.out.empty() ? fs::path("out") / fs::path(a.study).stem() : fs::path(a.out);
  std::optional<RunFolder> folder;
  if (rank == 0) folder.emplace(out);
  const bool tty = rank == 0 && isatty(fileno(stderr)) != 0;
  ProgressBar bar;
  if (tty) ro.progress = [&bar](int done, int total) { bar.Draw(done, total); };
  const StudyReport report = RunStudyReport(v, gains, sf.study, ro);
  if (tty) bar.Clear();

  const StudyResult& res = report.result;
  std::optional<RiskResult> risk;
  std::vector<RiskSample> samples;
  double risk_wall_s = 0;
  if (sf.study.uncertainty) {
    const auto t0 = std::chrono::steady_clock::now();
    RiskRunOptions rr;
    rr.threads = a.threads;
    rr.rank = rank;
    rr.ranks = ranks;
    if (tty) rr.progress = [&bar](int done, int total) { bar.Draw(done, total); };
    samples = RunRiskSamples(v, gains, sf.study, res, rr);
    if (tty) bar.Clear();
    if (mpi)
      samples = GatherRiskSamples(
          samples, static_cast<int>(DescribeInputs(*sf.study.uncertainty).scalars.size()));
    risk_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (mpi) risk_wall_s = AllReduceMax(risk_wall_s);
    if (rank == 0) risk = SummarizeRisk(sf.study, res, samples);
  }
  if (rank != 0) return kDone;
  // The navigation worlds (endurance/README.md §11): rank 0 alone, on its threads.
  std::optional<NavigationRisk> nav;
  if (risk && sf.study.uncertainty->navigation)
    nav = RunStudyNavigation(*sf.study.uncertainty->navigation, a.threads);
  const StudyRecord record = MakeStudyRecord(sf, v, report);
  WriteStudyRun(folder->staging(), record);
  if (risk) WriteRiskRun(folder->staging(), sf, *risk, samples, nav ? &*nav : nullptr);
  folder->Commit();
  if (a.json) {
    fmt::print("{}\n", StudySummaryJson(record));
  } else {
    PrintStudy(sf.study.options, v.name, report);
    fmt::print("\n{} cases in {:.2f} s wall on {} thread(s) ({:.1f} cases/s); wrote {} and {}\n",
        res.cases.size(), res.wall_time_s, res.threads,
        res.wall_time_s > 0 ? res.cases.size() / res.wall_time_s : 0.0, (out / "cases.csv").string(),
        (out / "summary.json").string());
    if (risk) {
      PrintRisk(*risk);
      fmt::print("{} evaluations in {:.2f} s wall on {} process(es) ({:.0f} /s); wrote {} and {}\n",
          risk->evaluations, risk_wall_s, ranks, risk_wall_s > 0 ? risk->evaluations / risk_wall_s : 0.0,
          (out / "risk.json").string(), (out / "risk_samples.csv").string());
    }
    if (nav) PrintNavigationRisk(*nav);
  }
  if (nav && !nav->flight_ok)
    throw NumericalFailure(fmt::format("navigation: the mission {} flown on the truth stopped ({}): {}",
        nav->spec.mission, nav->flight_stop_reason, nav->flight_message));
  for (const CaseResult& r : res.cases)
    if (r.status == CaseStatus::kFailed)
      throw NumericalFailure(fmt::format("{} of {} cases failed; case {} ({}): {}", res.failed,
          res.cases.size(), r.index, r.spec.label, r.message));
  return kDone;
}

}  // namespace

void RegisterEndurance(CLI::App& app, Action* action) {
  auto a = std::make_shared<EnduranceArgs>();
  CLI::App* sub = app.add_subcommand("endurance",
      "What-if study of range, endurance, energy per km, optimal speed and route margin "
      "(endurance/README.md)");
  sub->add_option("study", a->study, "study YAML file (endurance/README.md §6)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", a->out, "output folder (default: out/<study file name>)");
  sub->add_option("--threads", a->threads, "worker threads (0: all cores)")
      ->capture_default_str()
      ->check(InRange({0, 1024, "a thread count", "", false, true}));
  sub->add_flag("--json", a->json, "print the summary JSON instead of the table");
  sub->add_flag("--mpi", a->mpi,
      "split the risk samples across MPI ranks (automatic under mpirun; an error if this build has no "
      "MPI)");
  sub->callback([a, action] { *action = [a] { return RunEndurance(*a); }; });
}

}  // namespace simauv::cli
