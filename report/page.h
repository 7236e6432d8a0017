// A report page built block by block, rendered as one self-contained HTML file and Markdown.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "report/gnuplot.h"

namespace simauv::report {

/// Headings, paragraphs, tables, preformatted text and figures, in order.  Text is plain
/// (escaped on output).  Figures are embedded in the HTML as base64 PNG data URIs with their
/// alt text and pixel size, and linked (PNG shown, SVG beside it) from the Markdown.
class Page {
 public:
  explicit Page(std::string title) : title_(std::move(title)) {}

  void Heading(int level, const std::string& text);
  void Paragraph(const std::string& text);
  /// A table; every row must have as many cells as `header`.
  void Table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
  /// Two-column key / value table.
  void KeyValues(const std::vector<std::pair<std::string, std::string>>& rows);
  /// The page's curated summary: a key / value table drawn larger (`<table class="summary">`),
  /// what a trials engineer reads first.
  void Summary(const std::vector<std::pair<std::string, std::string>>& rows);
  void Preformatted(const std::string& text);
  void Figure(const RenderedFigure& figure);
  /// Opens a collapsed section (HTML `<details>` with `summary` as its visible line): the blocks
  /// up to the matching EndDetails are shown only when the reader opens it.  Pairs must nest.
  void BeginDetails(const std::string& summary);
  void EndDetails();

  const std::string& title() const { return title_; }

  /// The page as a well-formed XHTML-style HTML5 document, images inline.
  /// @throws std::runtime_error if a figure's PNG cannot be read or a details section is open
  std::string Html() const;
  /// The page as Markdown; figure paths relative to `markdown_dir`.
  std::string Markdown(const std::filesystem::path& markdown_dir) const;

 private:
  enum class Kind { kHeading, kParagraph, kTable, kPre, kFigure, kDetailsBegin, kDetailsEnd };
  struct Block {
    Kind kind = Kind::kParagraph;
    int level = 0;
    bool summary = false;  // tables: the curated summary
    std::string text;
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    RenderedFigure figure;
  };
  std::string title_;
  std::vector<Block> blocks_;
  int open_details_ = 0;
};

/// Standard base64 of `bytes` (RFC 4648, with padding).
std::string Base64(const std::string& bytes);

/// `text` with &, <, >, " and ' escaped for HTML.
std::string HtmlEscape(const std::string& text);

}  // namespace simauv::report
