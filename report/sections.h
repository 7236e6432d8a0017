// The page sections of each kind of run (report.cc dispatches to them).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/page.h"
#include "report/report.h"

namespace simauv::report {

/// What a section builder gets: where the run is, where figures go, and what it adds to.
struct SectionContext {
  std::filesystem::path run_dir;
  std::filesystem::path figures_dir;
  ReportOptions options;
  Page* page = nullptr;
  std::vector<RenderedFigure>* figures = nullptr;
  std::vector<std::string>* notes = nullptr;

  /// Renders `spec` (its data already written), adds it to the page and the list.
  void AddFigure(const FigureSpec& spec) const;
  /// Writes `text` to figures_dir/name.
  void WriteData(const std::string& name, const std::string& text) const;
};

void SimulationSection(const SectionContext& ctx);
void ScheduleSection(const SectionContext& ctx);
void IdentificationSection(const SectionContext& ctx);
void EnduranceSection(const SectionContext& ctx);

}  // namespace simauv::report
