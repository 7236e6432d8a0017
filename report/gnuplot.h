// A figure drawn by gnuplot: its script and data written beside it, gnuplot run as a subprocess.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace simauv::report {

/// gnuplot could not be started, failed (non-zero exit status) or wrote no image.
class GnuplotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One figure: what it shows and the gnuplot commands that draw it.  The script RenderFigure
/// writes sets the terminal (svg, then pngcairo at the same size), the title and the axis
/// labels from these fields, then runs `commands`, which must end in one `plot` or `splot`
/// (redrawn for the PNG by `replot`); a `multiplot` figure's commands are run once per terminal.
struct FigureSpec {
  std::string name;     ///< file stem: figures/<name>.gp, .svg, .png
  std::string title;    ///< says what the figure shows
  std::string xlabel;   ///< with its unit in parentheses: "time (s)"
  std::string ylabel;   ///< with its unit in parentheses: "depth (m)"
  std::string cblabel;  ///< colour-box label with unit (contour maps), or empty
  std::string caption;  ///< a sentence under the figure
  std::string alt;      ///< alt text of the image
  int width_px = 960;
  int height_px = 600;
  std::string commands;  ///< settings and the plot command
  /// A grid of panels: `commands` hold `set multiplot ...`, each panel's labels and plot, and
  /// `unset multiplot`; the script runs them once per terminal (replot cannot redraw a
  /// multiplot) and sets no figure-wide title or axis labels (each panel sets its own).
  bool multiplot = false;
  int panels = 1;                       ///< panels drawn (figures.json)
  std::vector<std::string> data_files;  ///< written by the caller into the figures folder

  /// False with the reason if a field is empty, a label has no "(unit)", or the size is
  /// outside [200, 4000] px.
  bool IsValid(std::string* why) const;
};

/// The figure as drawn.
struct RenderedFigure {
  FigureSpec spec;
  std::filesystem::path script, svg, png;  ///< absolute
  std::string gnuplot_messages;            ///< what gnuplot wrote on stderr (warnings)
};

/// The gnuplot script for `spec` (what RenderFigure writes), relative file names.
std::string GnuplotScript(const FigureSpec& spec);

/// Writes figures_dir/<name>.gp and runs `gnuplot <name>.gp` in figures_dir.
/// @throws std::invalid_argument if `spec` is invalid
/// @throws GnuplotError if gnuplot cannot be run, exits non-zero (with its stderr), or
///         leaves an SVG or PNG missing or empty
RenderedFigure RenderFigure(const std::filesystem::path& figures_dir, const FigureSpec& spec,
    const std::string& gnuplot = "gnuplot");

/// A gnuplot single-quoted string literal of `text` ('' for a quote).
std::string GnuplotQuote(const std::string& text);

}  // namespace simauv::report
