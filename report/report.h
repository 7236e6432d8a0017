// `simauv report`: a run folder's outputs as one self-contained HTML page and Markdown, with
// figures drawn by gnuplot to SVG and PNG.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/gnuplot.h"
#include "report/run_kind.h"

namespace simauv::report {

struct ReportOptions {
  std::string gnuplot = "gnuplot";  ///< the gnuplot executable (searched in PATH)
  int width_px = 960;               ///< of the line figures
  int height_px = 600;
  std::size_t max_points = 20000;  ///< time histories longer than this are thinned by a stride

  bool IsValid(std::string* why) const;
};

/// What RenderReport wrote.
struct ReportResult {
  RunKind kind = RunKind::kSimulation;
  std::filesystem::path html, markdown, figures_dir, manifest;  ///< manifest: figures/figures.json
  std::vector<RenderedFigure> figures;
  std::vector<std::string> notes;  ///< what was left out and why (a figure without data, ...)
};

/// Renders `run_dir` (its kind detected by DetectRunKind) into `out_dir`: report.html (one
/// self-contained file: figures as base64 PNG data URIs), report.md (figures linked from
/// figures/), and figures/ with each figure's gnuplot script, data, SVG and PNG, and
/// figures.json listing them with their titles, axis labels and pixel sizes.
/// Every page opens with a curated summary table; the full figures follow collapsed.
///  * simulation (timeseries.csv + summary.json): the paper's Figure 3 as one grid — speed over
///    ground, track north/east with the waypoints, rpm, pitch, depth with the sea surface,
///    roll, energy drawn and state of charge against time (h / min / s by duration);
///  * schedule (schedule.csv + summary.json): speed, state of charge, power and rpm along the
///    route (one grid), the flight check against the plan;
///  * identification (report.json [+ predictions.csv]): fitted values with sigmas, effects
///    with their evidence, confusable pairs, residuals with whiteness (Ljung-Box p), every
///    channel measured against the model before and after (one grid), steady rows with error
///    bars;
///  * endurance (cases.csv + summary.json): range, endurance and energy per km against speed
///    per series with the design point marked, and the endurance contour (capacity x speed).
/// @throws InputError for a folder with no run outputs or an unreadable or malformed file
/// @throws GnuplotError if gnuplot cannot be run or fails (with its stderr)
ReportResult RenderReport(const std::filesystem::path& run_dir, const std::filesystem::path& out_dir,
    const ReportOptions& options = {});

}  // namespace simauv::report
