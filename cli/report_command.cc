// simauv report: renders a run folder's outputs as one HTML page and Markdown with figures.
#include <fmt/core.h>

#include <algorithm>

#include "cli/command.h"
#include "missions/input_error.h"
#include "report/report.h"

namespace simauv::cli {

namespace {

struct ReportArgs {
  std::string run_dir;
  std::string out;  // default: RUN_DIR/report
  std::string gnuplot = "gnuplot";
  int width_px = 960, height_px = 600;
};

int RunReport(const ReportArgs& a) {
  namespace fs = std::filesystem;
  report::ReportOptions o;
  o.gnuplot = a.gnuplot;
  o.width_px = a.width_px;
  o.height_px = a.height_px;
  const fs::path out = a.out.empty() ? fs::path(a.run_dir) / "report" : fs::path(a.out);
  // The report is written whole or not at all (missions/output_files.h): it must not replace
  // the run folder it reads, nor a folder holding it.
  const fs::path run = fs::weakly_canonical(a.run_dir), target = fs::weakly_canonical(out);
  if (std::mismatch(target.begin(), target.end(), run.begin(), run.end()).first == target.end())
    throw InputError("--out", 0, "", out.string() + ": holds the run folder " + a.run_dir,
        "a folder of its own for the report (default: RUN_DIR/report)");
  RunFolder folder(out);
  report::ReportResult r;
  try {
    r = report::RenderReport(a.run_dir, folder.staging(), o);
  } catch (const report::GnuplotError& e) {
    throw NumericalFailure(std::string("gnuplot: ") + e.what());
  }
  folder.Commit();
  // The paths as they are now, in place.
  const fs::path from = fs::absolute(folder.staging()), to = fs::absolute(folder.out());
  auto moved = [&](const fs::path& p) { return to / fs::relative(p, from); };
  r.html = moved(r.html);
  r.markdown = moved(r.markdown);
  r.figures_dir = moved(r.figures_dir);
  fmt::print("{} report of {}: {} figures\n", report::RunKindName(r.kind), a.run_dir, r.figures.size());
  for (const report::RenderedFigure& f : r.figures)
    fmt::print("  {:<24} {}\n", f.spec.name, f.spec.title);
  for (const std::string& n : r.notes) fmt::print("  note: {}\n", n);
  fmt::print("wrote {} and {} (figures, scripts and data in {})\n", r.html.string(), r.markdown.string(),
      r.figures_dir.string());
  return kDone;
}

}  // namespace

void RegisterReport(CLI::App& app, Action* action) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* sub = app.add_subcommand("report",
      "Render a run folder (simulate, optimize, identify or endurance outputs) as one self-contained "
      "HTML page and "
      "Markdown, with gnuplot figures (SVG and PNG)");
  sub->add_option("run_dir", a->run_dir, "the run's output folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", a->out, "output folder (default: RUN_DIR/report)");
  sub->add_option("--gnuplot", a->gnuplot, "the gnuplot executable")->capture_default_str();
  sub->add_option("--width", a->width_px, "figure width, px")
      ->capture_default_str()
      ->check(CLI::Range(200, 4000));
  sub->add_option("--height", a->height_px, "figure height, px")
      ->capture_default_str()
      ->check(CLI::Range(200, 4000));
  sub->callback([a, action] { *action = [a] { return RunReport(*a); }; });
}

}  // namespace simauv::cli
