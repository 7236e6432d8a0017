// `simauv report`: detects the run, builds its page, writes HTML, Markdown and the figures.
#include "report/report.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "missions/input_error.h"
#include "report/sections.h"

namespace simauv::report {

namespace fs = std::filesystem;

namespace {

void WriteText(const fs::path& p, const std::string& text) {
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw InputError(p.string(), 0, "", "cannot write the file", "a writable output folder");
  }
  fs::rename(tmp, p);
}

}  // namespace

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
  WriteText(figures_dir / name, text);
}

nlohmann::json ReadJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), 0, "", "cannot open the file", "a readable JSON file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file.string(), 0, "", e.what(), "valid JSON");
  }
}

std::string ScalarText(const nlohmann::json& j) {
  if (j.is_string()) return j.get<std::string>();
  if (j.is_boolean()) return j.get<bool>() ? "true" : "false";
  if (j.is_null()) return "-";
  if (j.is_number_integer() || j.is_number_unsigned()) return j.dump();
  if (j.is_number_float()) {
    const double x = j.get<double>();
    if (!std::isfinite(x)) return "-";
    return fmt::format("{:.6g}", x);
  }
  if (j.is_array()) {
    bool scalars = j.size() <= 8;
    for (const auto& e : j) scalars = scalars && (e.is_number() || e.is_string() || e.is_boolean());
    if (scalars) {
      std::string s;
      for (const auto& e : j) s += (s.empty() ? "" : ", ") + ScalarText(e);
      return s;
    }
  }
  return "";
}

std::vector<std::pair<std::string, std::string>> ScalarRows(
    const nlohmann::json& j, const std::vector<std::string>& skip) {
  std::vector<std::pair<std::string, std::string>> rows;
  if (!j.is_object()) return rows;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(skip.begin(), skip.end(), it.key()) != skip.end()) continue;
    if (it->is_object()) {
      for (auto jt = it->begin(); jt != it->end(); ++jt) {
        const std::string t = ScalarText(*jt);
        if (!t.empty()) rows.push_back({it.key() + "." + jt.key(), t});
      }
      continue;
    }
    const std::string t = ScalarText(*it);
    if (!t.empty()) rows.push_back({it.key(), t});
  }
  return rows;
}

ReportResult RenderReport(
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
        {"height_px", s.height_px}, {"script", s.name + ".gp"}, {"svg", s.name + ".svg"},
        {"png", s.name + ".png"}, {"data", s.data_files}});
  }
  result.manifest = result.figures_dir / "figures.json";
  WriteText(result.manifest, manifest.dump(2) + "\n");
  result.html = fs::absolute(out_dir) / "report.html";
  result.markdown = fs::absolute(out_dir) / "report.md";
  WriteText(result.html, page.Html());
  WriteText(result.markdown, page.Markdown(fs::absolute(out_dir)));
  return result;
}

}  // namespace simauv::report
