// The simauv command: one executable, a subcommand per job.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "cli/command.h"
#include "missions/input_error.h"

int main(int argc, char** argv) {
  using namespace simauv::cli;
  CLI::App app{"simauv: mission and energy toolkit for autonomous underwater vehicles"};
  app.require_subcommand(1);
  Action action;
  RegisterTrim(app, &action);
  RegisterSimulate(app, &action);
  RegisterDerive(app, &action);
  RegisterIdentify(app, &action);
  RegisterOptimize(app, &action);
  RegisterEndurance(app, &action);
  RegisterReport(app, &action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }
  try {
    return action ? action() : kBadInput;
  } catch (const simauv::InputError& e) {
    fmt::print(stderr, "simauv: bad input: {}\n", e.what());
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "simauv: bad input: {}\n", e.what());
    return kBadInput;
  } catch (const NumericalFailure& e) {
    fmt::print(stderr, "simauv: numerical failure: {}\n", e.what());
    return kNumericalFailure;
  } catch (const std::exception& e) {
    fmt::print(stderr, "simauv: error: {}\n", e.what());
    return kNumericalFailure;
  }
}
