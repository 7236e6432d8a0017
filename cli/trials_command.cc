// simauv trials: the paper's level-flight, dive-climb and Figure 3 cases flown on a vehicle
// folder (and a second one side by side), scored against the trials and the paper's SIMAUV;
// optionally the cross-validated manoeuvre-metric identification.
#include <fmt/core.h>

#include "cli/command.h"
#include "identify/manoeuvre_fit.h"
#include "missions/control_reader.h"
#include "missions/trials_suite.h"
#include "missions/vehicle_reader.h"

namespace simauv::cli {

namespace {

namespace fs = std::filesystem;

struct TrialsArgs {
  std::string vehicle = "theseus";
  std::string compare;
  std::string suite = "missions/theseus/trials.yaml";
  std::string out = "out/trials";
  bool cross_validate = false;
  bool json = false;
};

int Run(const TrialsArgs& a) {
  const TrialsSuite suite = ReadTrialsSuite(a.suite);
  const fs::path vehicle = ResolveVehicle(a.vehicle);
  const fs::path compare = a.compare.empty() ? fs::path() : ResolveVehicle(a.compare);
  RunFolder folder(a.out);
  TrialsScoreboard board = RunTrialsSuite(suite, vehicle, compare);
  if (a.cross_validate) {
    if (suite.fit.candidates.empty())
      throw std::invalid_argument(
          "--cross-validate: the suite file " + a.suite + " has no manoeuvre_fit candidates");
    const fs::path base = compare.empty() ? vehicle : compare;
    const Vehicle v = ReadVehicle(base);
    const ControllerGains g = ReadControllerGains(base, v);
    identify::ManoeuvreFitOptions o;
    o.sigmas = suite.fit.sigmas;
    o.max_iterations = suite.fit.max_iterations;
    const identify::ManoeuvreCrossValidation cv = identify::CrossValidateManoeuvres(v, g,
        suite.fit.candidates, TrialsManoeuvreCases(suite), o, [](const identify::SelectionStep& s) {
          fmt::print(stderr, "cross-validation round {}: {} -> held-out RMS {:.3f}\n", s.round,
              s.candidate, s.held_out_rms);
        });
    if (!cv.ok) {
      fmt::print(stderr, "simauv: numerical failure: cross-validation: {}\n", cv.message);
      return kNumericalFailure;
    }
    AddCrossValidation(cv, suite.fit.candidates, &board);
  }
  WriteTrialsFolder(folder.staging(), board);
  folder.Commit();
  if (a.json) fmt::print("{}", TrialsJsonText(board));
  else fmt::print("{}\nwrote {}/summary.json, {}/scoreboard.md\n", TrialsMarkdown(board), a.out, a.out);
  if (!board.ok) {
    fmt::print(stderr, "simauv: numerical failure: {}\n", board.message);
    return kNumericalFailure;
  }
  return kDone;
}

}  // namespace

void RegisterTrials(CLI::App& app, Action* action) {
  auto a = std::make_shared<TrialsArgs>();
  CLI::App* sub = app.add_subcommand("trials",
      "Fly the paper's trials (Table 1 level flight, Table 2 dive and climb, Figure 3) on a vehicle and "
      "print "
      "the scoreboard against the trials and the paper's SIMAUV");
  sub->add_option("--vehicle", a->vehicle, "vehicle folder or built-in name")->capture_default_str();
  sub->add_option("--compare", a->compare,
      "a second vehicle folder flown side by side (e.g. the corrected folder simauv identify wrote)");
  sub->add_option("--suite", a->suite, "suite file (missions/README.md)")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  sub->add_flag("--cross-validate", a->cross_validate,
      "fit the suite's manoeuvre_fit candidates to Table 2 (fit on one speed, predict the others) on "
      "the last "
      "vehicle given; minutes");
  sub->add_option("--out", a->out, "output folder")->capture_default_str();
  sub->add_flag("--json", a->json, "print summary.json");
  sub->callback([a, action] { *action = [a] { return Run(*a); }; });
}

}  // namespace simauv::cli
