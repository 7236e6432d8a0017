// A grid of gnuplot panels in one figure (multiplot), two columns, each panel with its own
// title, axis labels (units in parentheses) and legend.
#pragma once

#include <string>
#include <vector>

#include "report/gnuplot.h"

namespace simauv::report {

/// One panel: its title ("(a) " is prefixed), labels with units, settings and one plot command.
struct GridPanel {
  std::string title, xlabel, ylabel;
  std::string settings;  ///< gnuplot settings for this panel only (ranges, key position, ...)
  std::string plot;      ///< one `plot ...` command
};

/// The geometry of a two-column grid in pixels: margins, gaps and each panel's plot area.
struct GridGeometry {
  static constexpr int kTopPx = 80, kBottomPx = 60, kLeftPx = 80, kRightPx = 20, kHGapPx = 100,
                       kVGapPx = 105;
  int width_px = 1200;
  int row_px = 360;  ///< a panel's plot-area height

  /// The grid for figures of `base_width_px` (the report's line-figure width): at least 1200
  /// px wide, panels 0.3 of the width tall (0.22 for `compact` grids of many panels).
  static GridGeometry For(int base_width_px, bool compact = false);
  double CellWidthPx() const { return (width_px - kLeftPx - kRightPx - kHGapPx) / 2.0; }
  int HeightPx(int rows) const;
};

/// A multiplot FigureSpec of `panels` (two columns, rows first) named `name` with the
/// figure-wide `title`; data_files, caption and alt are the caller's.  The spec's xlabel and
/// ylabel (figures.json) are `xlabel` and "each panel's quantity (unit in its label)".
/// Every panel resets the ranges (autoscaled, x fitted to the data), leaves headroom for its
/// key, then applies its own settings.
FigureSpec GridFigure(const std::string& name, const std::string& title, const std::string& xlabel,
    const std::vector<GridPanel>& panels, const GridGeometry& geometry);

}  // namespace simauv::report
