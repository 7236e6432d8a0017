// A report page built block by block, rendered as one self-contained HTML file and Markdown.
#include "report/page.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace simauv::report {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStyle =
    "body{font-family:sans-serif;max-width:1240px;margin:2em auto;padding:0 "
    "1em;color:#222;line-height:1.45}"
    "h1{font-size:1.6em;border-bottom:2px solid "
    "#446}h2{font-size:1.25em;margin-top:1.8em;border-bottom:1px solid #ccc}"
    "div.wide{overflow-x:auto}table{border-collapse:collapse;margin:0.8em 0;font-size:0.9em}"
    "th,td{border:1px solid #ccc;padding:0.2em 0.5em;text-align:right}th{background:#eef}"
    "td:first-child,th:first-child{text-align:left}"
    "figure{margin:1.2em "
    "0}figcaption{font-size:0.9em;color:#444}img{max-width:100%;height:auto;border:1px solid #ddd}"
    "pre{background:#f6f6f6;padding:0.6em;overflow-x:auto;font-size:0.8em}"
    "details{margin:0.8em 0;border:1px solid #ddd;padding:0.3em 0.8em}"
    "summary{cursor:pointer;font-weight:bold;color:#335}"
    "table.summary{font-size:1em}table.summary td,table.summary th{text-align:left}"
    "table.summary td:first-child{font-weight:bold;background:#f4f6fb}";

std::string ReadBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Markdown table cells: pipes escaped, newlines flattened.
std::string MdCell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

}  // namespace

std::string Base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v =
        (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string HtmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void Page::Heading(int level, const std::string& text) {
  Block b;
  b.kind = Kind::kHeading;
  b.level = std::clamp(level, 1, 4);
  b.text = text;
  blocks_.push_back(std::move(b));
}

void Page::Paragraph(const std::string& text) {
  Block b;
  b.kind = Kind::kParagraph;
  b.text = text;
  blocks_.push_back(std::move(b));
}

void Page::Table(
    const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  for (const auto& r : rows)
    if (r.size() != header.size())
      throw std::invalid_argument("Page::Table: a row's cells do not match the header");
  Block b;
  b.kind = Kind::kTable;
  b.header = header;
  b.rows = rows;
  blocks_.push_back(std::move(b));
}

void Page::KeyValues(const std::vector<std::pair<std::string, std::string>>& rows) {
  std::vector<std::vector<std::string>> r;
  for (const auto& [k, v] : rows) r.push_back({k, v});
  Table({"quantity", "value"}, r);
}

void Page::Summary(const std::vector<std::pair<std::string, std::string>>& rows) {
  std::vector<std::vector<std::string>> r;
  for (const auto& [k, v] : rows) r.push_back({k, v});
  Table({"at a glance", "value"}, r);
  blocks_.back().summary = true;
}

void Page::Preformatted(const std::string& text) {
  Block b;
  b.kind = Kind::kPre;
  b.text = text;
  blocks_.push_back(std::move(b));
}

void Page::Figure(const RenderedFigure& figure) {
  Block b;
  b.kind = Kind::kFigure;
  b.figure = figure;
  blocks_.push_back(std::move(b));
}

void Page::BeginDetails(const std::string& summary) {
  Block b;
  b.kind = Kind::kDetailsBegin;
  b.text = summary;
  blocks_.push_back(std::move(b));
  ++open_details_;
}

void Page::EndDetails() {
  if (open_details_ == 0) throw std::logic_error("Page::EndDetails without BeginDetails");
  Block b;
  b.kind = Kind::kDetailsEnd;
  blocks_.push_back(std::move(b));
  --open_details_;
}

std::string Page::Html() const {
  if (open_details_ != 0) throw std::logic_error("Page::Html: a details section is still open");
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\" />\n<title>"
    << HtmlEscape(title_) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n<h1>"
    << HtmlEscape(title_) << "</h1>\n";
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Kind::kHeading:
        o << "<h" << b.level + 1 << ">" << HtmlEscape(b.text) << "</h" << b.level + 1 << ">\n";
        break;
      case Kind::kParagraph:
        o << "<p>" << HtmlEscape(b.text) << "</p>\n";
        break;
      case Kind::kTable:
        // A wide table scrolls in its own box, so the page keeps the window's width.
        o << "<div class=\"wide\">" << (b.summary ? "<table class=\"summary\">" : "<table>")
          << "\n<thead><tr>";
        for (const std::string& h : b.header) o << "<th>" << HtmlEscape(h) << "</th>";
        o << "</tr></thead>\n<tbody>\n";
        for (const auto& r : b.rows) {
          o << "<tr>";
          for (const std::string& c : r) o << "<td>" << HtmlEscape(c) << "</td>";
          o << "</tr>\n";
        }
        o << "</tbody>\n</table></div>\n";
        break;
      case Kind::kPre:
        o << "<pre>" << HtmlEscape(b.text) << "</pre>\n";
        break;
      case Kind::kDetailsBegin:
        o << "<details>\n<summary>" << HtmlEscape(b.text) << "</summary>\n";
        break;
      case Kind::kDetailsEnd:
        o << "</details>\n";
        break;
      case Kind::kFigure: {
        const FigureSpec& s = b.figure.spec;
        o << "<figure id=\"" << HtmlEscape(s.name) << "\">\n<img src=\"data:image/png;base64,"
          << Base64(ReadBytes(b.figure.png)) << "\" alt=\"" << HtmlEscape(s.alt) << "\" width=\""
          << s.width_px << "\" height=\"" << s.height_px << "\" />\n<figcaption><b>"
          << HtmlEscape(s.title) << ".</b> " << HtmlEscape(s.caption) << " (figures/"
          << HtmlEscape(s.name) << ".svg, .png, .gp)</figcaption>\n</figure>\n";
        break;
      }
    }
  }
  o << "</body>\n</html>\n";
  return o.str();
}

std::string Page::Markdown(const fs::path& markdown_dir) const {
  std::ostringstream o;
  o << "# " << title_ << "\n\n";
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Kind::kHeading:
        o << std::string(b.level + 1, '#') << " " << b.text << "\n\n";
        break;
      case Kind::kParagraph:
        o << b.text << "\n\n";
        break;
      case Kind::kTable: {
        o << "|";
        for (const std::string& h : b.header) o << " " << MdCell(h) << " |";
        o << "\n|";
        for (std::size_t i = 0; i < b.header.size(); ++i) o << (i == 0 ? " --- |" : " ---: |");
        o << "\n";
        for (const auto& r : b.rows) {
          o << "|";
          for (const std::string& c : r) o << " " << MdCell(c) << " |";
          o << "\n";
        }
        o << "\n";
        break;
      }
      case Kind::kPre:
        o << "```\n" << b.text << (b.text.empty() || b.text.back() != '\n' ? "\n" : "") << "```\n\n";
        break;
      case Kind::kDetailsBegin:  // GitHub and most viewers render Markdown inside <details>
        o << "<details>\n<summary>" << HtmlEscape(b.text) << "</summary>\n\n";
        break;
      case Kind::kDetailsEnd:
        o << "</details>\n\n";
        break;
      case Kind::kFigure: {
        const FigureSpec& s = b.figure.spec;
        const std::string png = fs::relative(b.figure.png, markdown_dir).generic_string();
        const std::string svg = fs::relative(b.figure.svg, markdown_dir).generic_string();
        o << "![" << s.alt << "](" << png << ")\n\n*" << s.title << ".* " << s.caption << " ([SVG]("
          << svg << "), " << s.width_px << " x " << s.height_px << " px PNG)\n\n";
        break;
      }
    }
  }
  return o.str();
}

}  // namespace simauv::report
