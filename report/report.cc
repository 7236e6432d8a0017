// `simauv report`: detects the run, builds its page, writes HTML, Markdown and the figures.
#include "report/report.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "missions/input_error.h"
#include "missions/output_files.h"
#include "report/sections.h"

namespace simauv::report {

namespace fs = std::filesystem;

bool ReportOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (gnuplot.empty()) return fail("no gnuplot executable");
  if (width_px < 200 || width_px > 4000 || height_px < 200 || height_px > 4000)
    return fail("the figure size must be within [200, 4000] px");
  if (max_points < 100) return fail("max_points must be >= 100");
  return true;
}

void SectionContext::AddFigure(const FigureSpec& spec) const {
  RenderedFigure f = RenderFigure(figures_dir, spec, options.gnuplot);
  page->Figure(f);
  figures->push_back(std::move(f));
}

void SectionContext::WriteData(const std::string& name, const std::string& text) const {
  WriteFileAtomically(figures_dir / name, text);
}

namespace {
ReportResult RenderReportInto(
    const fs::path& run_dir, const fs::path& out_dir, const ReportOptions& options);
}  // namespace

ReportResult RenderReport(
    const fs::path& run_dir, const fs::path& out_dir, const ReportOptions& options) {
  // A report that fails (bad run folder, gnuplot error) leaves nothing behind in a folder it
  // made itself.
  const bool existed = fs::exists(out_dir);
  try {
    return RenderReportInto(run_dir, out_dir, options);
  } catch (...) {
    std::error_code ec;
    if (!existed) fs::remove_all(out_dir, ec);
    throw;
  }
}

namespace {
ReportResult RenderReportInto(
    const fs::path& run_dir, const fs::path& out_dir, const ReportOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("report options: " + why);
  ReportResult result;
  result.kind = DetectRunKind(run_dir);
  result.figures_dir = fs::absolute(out_dir) / "figures";
  fs::create_directories(result.figures_dir);

  const std::string titles[] = {
      "Simulation report", "Speed schedule report", "Identification report", "Endurance study report"};
  Page page(titles[static_cast<int>(result.kind)]);
  SectionContext ctx;
  ctx.run_dir = run_dir;
  ctx.figures_dir = result.figures_dir;
  ctx.options = options;
  ctx.page = &page;
  ctx.figures = &result.figures;
  ctx.notes = &result.notes;
  page.Paragraph(
      fmt::format("Run folder: {} ({} run, detected from its files). Figures drawn by gnuplot; their "
                  "scripts and data are in figures/ beside this page.",
          fs::absolute(run_dir).lexically_normal().string(), RunKindName(result.kind)));
  switch (result.kind) {
    case RunKind::kSimulation:
      SimulationSection(ctx);
      break;
    case RunKind::kSchedule:
      ScheduleSection(ctx);
      break;
    case RunKind::kIdentification:
      IdentificationSection(ctx);
      break;
    case RunKind::kEndurance:
      EnduranceSection(ctx);
      break;
  }
  if (!result.notes.empty()) {
    page.Heading(1, "Notes");
    for (const std::string& n : result.notes) page.Paragraph(n);
  }

  nlohmann::json manifest = {{"kind", RunKindName(result.kind)},
      {"run_dir", fs::absolute(run_dir).lexically_normal().string()},
      {"figures", nlohmann::json::array()}};
  for (const RenderedFigure& f : result.figures) {
    const FigureSpec& s = f.spec;
    manifest["figures"].push_back({{"name", s.name}, {"title", s.title}, {"xlabel", s.xlabel},
        {"ylabel", s.ylabel}, {"cblabel", s.cblabel}, {"alt", s.alt}, {"width_px", s.width_px},
        {"height_px", s.height_px}, {"panels", s.panels}, {"script", s.name + ".gp"},
        {"svg", s.name + ".svg"}, {"png", s.name + ".png"}, {"data", s.data_files}});
  }
  result.manifest = result.figures_dir / "figures.json";
  WriteFileAtomically(result.manifest, manifest.dump(2) + "\n");
  result.html = fs::absolute(out_dir) / "report.html";
  result.markdown = fs::absolute(out_dir) / "report.md";
  WriteFileAtomically(result.html, page.Html());
  WriteFileAtomically(result.markdown, page.Markdown(fs::absolute(out_dir)));
  return result;
}
}  // namespace

}  // namespace simauv::report
