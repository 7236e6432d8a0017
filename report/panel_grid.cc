// A grid of gnuplot panels in one figure (multiplot).
#include "report/panel_grid.h"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

namespace simauv::report {

GridGeometry GridGeometry::For(int base_width_px, bool compact) {
  GridGeometry g;
  g.width_px = std::min(4000, std::max(1200, base_width_px * 5 / 4));
  g.row_px = g.width_px * (compact ? 22 : 30) / 100;
  return g;
}

int GridGeometry::HeightPx(int rows) const {
  return std::min(4000, kTopPx + kBottomPx + rows * row_px + std::max(0, rows - 1) * kVGapPx);
}

namespace {

// "a" .. "z", then "aa", "ab", ...
std::string Letter(std::size_t k) {
  std::string s;
  do {
    s.insert(s.begin(), static_cast<char>('a' + k % 26));
    k = k / 26;
  } while (k-- > 0);
  return s;
}

}  // namespace

FigureSpec GridFigure(const std::string& name, const std::string& title, const std::string& xlabel,
    const std::vector<GridPanel>& panels, const GridGeometry& g) {
  const int rows = static_cast<int>((panels.size() + 1) / 2);
  FigureSpec s;
  s.name = name;
  s.title = title;
  s.xlabel = xlabel;
  s.ylabel = "each panel's quantity (unit in its label)";
  s.width_px = g.width_px;
  s.height_px = g.HeightPx(rows);
  s.multiplot = true;
  s.panels = static_cast<int>(panels.size());
  // Margins and spacing as fractions of the canvas.
  const double W = s.width_px, H = s.height_px;
  std::ostringstream c;
  c << fmt::format(
      "set multiplot layout {},2 rowsfirst title {} font ',15' margins {:.4f},{:.4f},{:.4f},{:.4f} "
      "spacing {:.4f},{:.4f}\n",
      rows, GnuplotQuote(title), g.kLeftPx / W, 1 - g.kRightPx / W, g.kBottomPx / H, 1 - g.kTopPx / H,
      g.kHGapPx / W, g.kVGapPx / H);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const GridPanel& p = panels[k];
    c << "# (" << Letter(k) << ") " << p.title << "\n"
      << "set title " << GnuplotQuote(fmt::format("({}) {}", Letter(k), p.title)) << "\n"
      << "set xlabel " << GnuplotQuote(p.xlabel) << " offset 0,0.4\n"
      << "set ylabel " << GnuplotQuote(p.ylabel) << "\n"
      << "set key top right box opaque font ',10' samplen 2 spacing 0.9\n"
      << "set xrange [*:*]\nset yrange [*:*]\nset autoscale xfix\nset size noratio\n"
      << "set offsets 0,0,graph 0.2,0\n"  // room for the key above the lines
      << p.settings << p.plot << "\n";
  }
  c << "unset multiplot\n";
  s.commands = c.str();
  return s;
}

}  // namespace simauv::report
