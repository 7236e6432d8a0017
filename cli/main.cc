// The simauv command: one executable, a subcommand per job.  Exit codes: cli/command.h.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "cli/command.h"
#include "cli/flag_checks.h"
#include "missions/stop_request.h"

int main(int argc, char** argv) {
  using namespace simauv::cli;
  CLI::App app{"simauv: mission and energy toolkit for autonomous underwater vehicles"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("simauv ") + SIMAUV_VERSION);
  Action action;
  RegisterTrim(app, &action);
  RegisterSimulate(app, &action);
  RegisterDerive(app, &action);
  RegisterIdentify(app, &action);
  RegisterOptimize(app, &action);
  RegisterEndurance(app, &action);
  RegisterReport(app, &action);
  RegisterTrials(app, &action);
  RegisterLinearise(app, &action);
  RegisterDesign(app, &action);
  app.footer(BuiltinVehiclesFooter);
  for (CLI::App* sub : app.get_subcommands({}))
    if (sub->get_option_no_throw("--vehicle") != nullptr) sub->footer(BuiltinVehiclesFooter);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ValidationError& e) {
    fmt::print(stderr, "simauv: bad input: {}\n", FlagMessage(e.what()));
    return kBadInput;
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, the version or the error
    if (code == 0) return kDone;
    fmt::print(stderr, "{}", Suggestions(app));
    return kBadInput;
  }
  simauv::InstallStopHandlers();
  return RunAction(action);
}
