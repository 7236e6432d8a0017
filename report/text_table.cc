// A CSV table of text cells with a header row.
#include "report/text_table.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>

#include "missions/input_error.h"

namespace simauv::report {

namespace {

// Splits one CSV line; quoted cells may hold commas and doubled quotes.
std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else if (c != '\r') {
      cells.back() += c;
    }
  }
  return cells;
}

const std::string kEmpty;

}  // namespace

int TextTable::Find(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

int TextTable::Require(const std::string& name) const {
  const int i = Find(name);
  if (i < 0) throw InputError(file, 1, "", "no column '" + name + "'", "a column named " + name);
  return i;
}

double TextTable::Number(std::size_t row, int col) const {
  if (col < 0 || row >= rows.size()) return std::numeric_limits<double>::quiet_NaN();
  const std::string& s = rows[row][static_cast<std::size_t>(col)];
  double x = 0;
  const char* b = s.data();
  if (!s.empty() && s[0] == '+') ++b;
  const auto [end, err] = std::from_chars(b, s.data() + s.size(), x);
  if (s.empty() || err != std::errc() || end != s.data() + s.size())
    return std::numeric_limits<double>::quiet_NaN();
  return x;
}

const std::string& TextTable::Text(std::size_t row, int col) const {
  if (col < 0 || row >= rows.size()) return kEmpty;
  return rows[row][static_cast<std::size_t>(col)];
}

TextTable ReadTextTable(const std::filesystem::path& path) {
  TextTable t;
  t.file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(t.file, 0, "", "cannot open the file", "a readable CSV file");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line == "\r" || line[0] == '#') continue;
    std::vector<std::string> cells = SplitCsv(line);
    if (t.columns.empty()) {
      for (const std::string& c : cells) {
        for (const std::string& seen : t.columns)
          if (seen == c)
            throw InputError(t.file, n, "", "duplicate column '" + c + "'", "each column once");
        t.columns.push_back(c);
      }
      continue;
    }
    if (cells.size() != t.columns.size())
      throw InputError(t.file, n, "", std::to_string(cells.size()) + " cells",
          std::to_string(t.columns.size()) + " cells, as the header has");
    t.rows.push_back(std::move(cells));
    t.row_line.push_back(n);
  }
  if (t.columns.empty())
    throw InputError(t.file, 0, "", "no header row", "a CSV table with a header row");
  return t;
}

}  // namespace simauv::report
